//! What a simulation holds in memory, by part: the figures behind "bytes per particle".
//!
//! A resident-set measurement (`sph bench`'s "memory" line) says how much a run takes, not
//! where it goes. [`HeapBytes`] counts the heap a value uses, from each vector's *length*
//! (a vector's capacity beyond it, left by its growth, is address space whose pages are
//! never touched, so not resident), and [`crate::Simulation::memory_use`] lists
//! the parts of a simulation with it: the particles' columns, the monitor's last good copy,
//! the rates, the kernel values kept for the density pass, the pair list and the neighbour
//! search's own lists. Per particle or per stored pair, these are the terms of
//!
//! ```text
//! bytes ≈ a · N + b · P        (N particles, P stored pairs)
//! ```
//!
//! with `b` the pair list's 4 B column, the kept kernel values' 8 B per value and the Verlet
//! candidates' 4 B per candidate (a candidate list holds `((R + s) / R)^D` times the pairs
//! for a skin `s`). What the parts leave of the resident set is the program, the allocator's
//! slack and what is small enough not to be listed (the monitor's records, the cell grid's
//! heads).
//!
//! ```
//! use sph_runtime::memory_use::HeapBytes;
//! let v: Vec<f64> = vec![0.0; 10];
//! assert_eq!(v.heap_bytes(), 80);
//! ```

/// The heap a value uses, in bytes, counted from lengths.
pub trait HeapBytes {
    /// Bytes of heap used by `self` (not counting `size_of::<Self>()`).
    fn heap_bytes(&self) -> usize;
}

impl<T: Copy> HeapBytes for Vec<T> {
    fn heap_bytes(&self) -> usize {
        std::mem::size_of_val(self.as_slice())
    }
}

/// The heap of a vector of vectors: its own and each inner vector's.
pub fn nested_bytes<T: Copy>(v: &[Vec<T>]) -> usize {
    std::mem::size_of_val(v) + v.iter().map(HeapBytes::heap_bytes).sum::<usize>()
}

impl HeapBytes for crate::neighbours::PairList {
    fn heap_bytes(&self) -> usize {
        self.cols.heap_bytes() + self.offsets.heap_bytes()
    }
}

impl<const D: usize> HeapBytes for crate::neighbours::CellGrid<D> {
    fn heap_bytes(&self) -> usize {
        self.cell_start.heap_bytes() + self.sorted.heap_bytes() + self.cell_of.heap_bytes()
    }
}

impl<const D: usize> HeapBytes for crate::particles::Particles<D> {
    fn heap_bytes(&self) -> usize {
        self.x.heap_bytes()
            + self.u.heap_bytes()
            + self.ug.heap_bytes()
            + self.rho.heap_bytes()
            + self.p.heap_bytes()
            + self.m.heap_bytes()
            + self.id.heap_bytes()
            + self.order.heap_bytes()
            + nested_bytes(&self.aux)
    }
}

impl<const D: usize> HeapBytes for crate::scheme::Rates<D> {
    /// The rate columns, without the kept kernel values (a part of their own).
    fn heap_bytes(&self) -> usize {
        self.drho.heap_bytes()
            + self.du.heap_bytes()
            + self.dp.heap_bytes()
            + self.min_r2.heap_bytes()
    }
}

impl HeapBytes for crate::kernel_cache::KernelCache {
    fn heap_bytes(&self) -> usize {
        self.f.heap_bytes() + self.w.heap_bytes() + self.wf.heap_bytes()
    }
}

/// One part of a simulation's memory.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// What it is, for a report.
    pub name: &'static str,
    /// Heap bytes in use, from lengths.
    pub bytes: usize,
    /// True when it grows with the stored pairs (reported per pair), false when with the
    /// particles (per particle).
    pub per_pair: bool,
}

/// The parts of a simulation's memory ([`crate::Simulation::memory_use`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MemoryUse {
    /// The parts, in the order they are listed.
    pub parts: Vec<Part>,
}

impl MemoryUse {
    /// Adds a part.
    pub fn push(&mut self, name: &'static str, bytes: usize, per_pair: bool) {
        self.parts.push(Part {
            name,
            bytes,
            per_pair,
        });
    }

    /// All parts' bytes.
    pub fn total(&self) -> usize {
        self.parts.iter().map(|p| p.bytes).sum()
    }

    /// The bytes of the parts that grow with the particles, or with the pairs.
    pub fn total_of(&self, per_pair: bool) -> usize {
        self.parts
            .iter()
            .filter(|p| p.per_pair == per_pair)
            .map(|p| p.bytes)
            .sum()
    }

    /// One line: each part per particle (`B/particle`) or per stored pair (`B/pair`), and the
    /// two totals.
    pub fn summary(&self, particles: usize, pairs: usize) -> String {
        let per = |bytes: usize, n: usize| bytes as f64 / n.max(1) as f64;
        let parts: Vec<String> = self
            .parts
            .iter()
            .map(|p| {
                if p.per_pair {
                    format!("{} {:.1} B/pair", p.name, per(p.bytes, pairs))
                } else {
                    format!("{} {:.0} B/particle", p.name, per(p.bytes, particles))
                }
            })
            .collect();
        format!(
            "{}; in all {:.0} B per particle + {:.1} B per stored pair = {:.0} B per particle",
            parts.join(", "),
            per(self.total_of(false), particles),
            per(self.total_of(true), pairs),
            per(self.total(), particles)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_are_split_into_per_particle_and_per_pair_totals() {
        let mut m = MemoryUse::default();
        m.push("columns", 800, false);
        m.push("pair list", 400, true);
        m.push("copy", 200, false);
        assert_eq!(
            (m.total(), m.total_of(false), m.total_of(true)),
            (1400, 1000, 400)
        );
        let line = m.summary(10, 100);
        assert!(
            line.starts_with("columns 80 B/particle, pair list 4.0 B/pair, copy 20 B/particle"),
            "{line}"
        );
        assert!(
            line.ends_with(
                "in all 100 B per particle + 4.0 B per stored pair = 140 B per particle"
            ),
            "{line}"
        );
    }

    #[test]
    fn nested_vectors_count_their_headers_and_contents() {
        let mut v: Vec<Vec<u32>> = Vec::with_capacity(2);
        v.push(vec![1, 2, 3]);
        assert_eq!(nested_bytes(&v), std::mem::size_of::<Vec<u32>>() + 12);
    }
}
