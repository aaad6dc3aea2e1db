//! Structure-of-arrays particle storage.
//!
//! Particles are stored in consecutive ranges: fluid `0..n_fluid`, then walls
//! `n_fluid..n_owned` (`n_owned` is the length). A rank of a run over several processes
//! stores its halo copies inside the same two ranges, each in the storage order below, and knows
//! which are its own from its [`crate::halo::Halo`] (see there why). Each field is one `Vec`,
//! so a pass over the pair list streams only the fields it reads.
//!
//! Built-in fields: position `x`, velocity `u`, ghost velocity `ug` (the velocity a wall
//! particle shows to the viscous term; equal to `u` for fluid particles, see
//! [`crate::boundary`]), density `rho`, pressure `p`, mass `m` and a global `id` that survives
//! re-ordering. The volume is derived: `V_i = m_i / rho_i`. Schemes may keep auxiliary
//! per-particle columns (`aux`) that one pass writes and a later pass reads.
//!
//! **Storage order.** Within each range the particles are stored sorted by the key
//! `(order, id)`: `order` is the cell a fluid particle was in when the particles were last
//! renumbered ([`crate::reorder`]; 0 before that, and always 0 for walls). One process and
//! every rank of a run over several sort by the same key, so a pair loop visits any two
//! particles in the same relative order everywhere: that is what keeps their sums equal bit
//! for bit.

use crate::pair_pass::Execution;
use crate::vector::Vector;
use std::ops::Range;

/// What a particle is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Moves with the flow.
    Fluid,
    /// Fixed boundary particle.
    Wall,
}

/// One particle's initial values, used to build a [`Particles`] set.
#[derive(Clone, Copy, Debug)]
pub struct Particle<const D: usize> {
    pub x: Vector<D>,
    pub u: Vector<D>,
    pub rho: f64,
    pub p: f64,
    pub m: f64,
}

/// Structure-of-arrays storage of fluid, wall and (later) halo particles.
#[derive(Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Particles<const D: usize> {
    pub x: Vec<Vector<D>>,
    pub u: Vec<Vector<D>>,
    pub ug: Vec<Vector<D>>,
    pub rho: Vec<f64>,
    pub p: Vec<f64>,
    pub m: Vec<f64>,
    pub id: Vec<u64>,
    /// The storage order's first key (see the module docs): per particle, or empty while
    /// every key is 0 (a set never renumbered, a state saved before the key existed).
    #[serde(default)]
    pub order: Vec<u64>,
    /// Auxiliary per-particle columns a scheme keeps between passes (a renormalised density
    /// gradient: `D` columns), one `Vec` per component; empty until a scheme asks for them.
    pub aux: Vec<Vec<f64>>,
    n_fluid: usize,
    n_owned: usize,
}

/// `to = from`, into `to`'s buffer; on [`Execution::Parallel`] in blocks of 16 384 entries
/// over the rayon pool.
fn copy_column<T: Copy + Send + Sync>(to: &mut Vec<T>, from: &[T], exec: Execution) {
    use rayon::prelude::*;
    if exec == Execution::Serial {
        to.clear();
        to.extend_from_slice(from);
        return;
    }
    to.truncate(from.len());
    let kept = to.len();
    to.extend_from_slice(&from[kept..]);
    to[..kept]
        .par_chunks_mut(1 << 14)
        .zip(from[..kept].par_chunks(1 << 14))
        .for_each(|(t, f)| t.copy_from_slice(f));
}

/// `clone_from` copies into the columns' existing buffers (the monitor keeps the last good
/// state this way every step; the derived `clone_from` allocated every column afresh, and at
/// a few thousand particles each is large enough to be mapped and unmapped by the allocator).
impl<const D: usize> Clone for Particles<D> {
    fn clone(&self) -> Self {
        let mut copy = Self::default();
        copy.clone_from(self);
        copy
    }

    fn clone_from(&mut self, source: &Self) {
        self.copy_from(source, Execution::Serial);
    }
}

impl<const D: usize> Particles<D> {
    /// [`Clone::clone_from`] with the columns copied over the rayon pool on
    /// [`Execution::Parallel`] (the monitor's copy of the last good state every step was a
    /// serial part of a parallel step: 2 ms of 24 at 10^5 particles on 2 threads).
    pub fn copy_from(&mut self, source: &Self, exec: Execution) {
        // Every field named (no `..`): a new column fails to compile here until it is copied.
        let Self {
            x,
            u,
            ug,
            rho,
            p,
            m,
            id,
            order,
            aux,
            n_fluid,
            n_owned,
        } = source;
        copy_column(&mut self.x, x, exec);
        copy_column(&mut self.u, u, exec);
        copy_column(&mut self.ug, ug, exec);
        copy_column(&mut self.rho, rho, exec);
        copy_column(&mut self.p, p, exec);
        copy_column(&mut self.m, m, exec);
        copy_column(&mut self.id, id, exec);
        copy_column(&mut self.order, order, exec);
        self.aux.truncate(aux.len());
        self.aux.resize_with(aux.len(), Vec::new);
        for (to, from) in self.aux.iter_mut().zip(aux) {
            copy_column(to, from, exec);
        }
        self.n_fluid = *n_fluid;
        self.n_owned = *n_owned;
    }

    /// Builds storage from fluid and wall particles; ids are assigned in order.
    pub fn new(fluid: &[Particle<D>], walls: &[Particle<D>]) -> Self {
        let mut s = Self {
            n_fluid: fluid.len(),
            n_owned: fluid.len() + walls.len(),
            ..Self::default()
        };
        for q in fluid.iter().chain(walls) {
            s.x.push(q.x);
            s.u.push(q.u);
            s.ug.push(q.u);
            s.rho.push(q.rho);
            s.p.push(q.p);
            s.m.push(q.m);
            s.id.push(s.id.len() as u64);
        }
        s
    }

    /// Declares the first `n_fluid` stored particles fluid and the rest walls, all owned
    /// (after a halo exchange has filled the columns: [`crate::halo_exchange`]).
    pub(crate) fn set_fluid_count(&mut self, n_fluid: usize) {
        self.n_fluid = n_fluid;
        self.n_owned = self.len();
    }

    /// The particles at `rows` of `sources`, `(source, index)` pairs with the fluid rows
    /// first, all owned: a rank's owned particles, or the ranks' particles merged.
    pub fn take_rows(sources: &[&Particles<D>], rows: &[(usize, usize)]) -> Particles<D> {
        let mut out = Particles::<D>::default();
        let n_aux = sources.first().map_or(0, |p| p.aux.len());
        out.aux = vec![Vec::with_capacity(rows.len()); n_aux];
        let keyed = sources.iter().any(|p| !p.order.is_empty());
        let mut n_fluid = 0;
        for &(k, i) in rows {
            let p = sources[k];
            n_fluid += usize::from(i < p.n_fluid());
            out.x.push(p.x[i]);
            out.u.push(p.u[i]);
            out.ug.push(p.ug[i]);
            out.rho.push(p.rho[i]);
            out.p.push(p.p[i]);
            out.m.push(p.m[i]);
            out.id.push(p.id[i]);
            if keyed {
                out.order.push(p.order_key(i));
            }
            for (c, column) in out.aux.iter_mut().enumerate() {
                column.push(p.aux[c][i]);
            }
        }
        out.set_fluid_count(n_fluid);
        out
    }

    /// Particle `i`'s storage-order key `(order, id)` (see the module docs).
    #[inline]
    pub fn sort_key(&self, i: usize) -> (u64, u64) {
        (self.order_key(i), self.id[i])
    }

    /// Particle `i`'s `order` (0 when the column is empty).
    #[inline]
    pub fn order_key(&self, i: usize) -> u64 {
        self.order.get(i).copied().unwrap_or(0)
    }

    /// Renumbers the fluid particles: the new fluid particle `k` is the old `perm[k]`, with
    /// the key `order[k]` (`perm` a permutation of `0..n_fluid`). Every column moves;
    /// walls and halo copies beyond the fluid range stay where they are.
    pub fn permute_fluid(&mut self, perm: &[usize], order: &[u64]) {
        let nf = self.n_fluid;
        assert_eq!(perm.len(), nf, "a permutation of the fluid particles");
        assert_eq!(order.len(), nf, "one key per fluid particle");
        use crate::reorder::permute;
        permute(&mut self.x, perm);
        permute(&mut self.u, perm);
        permute(&mut self.ug, perm);
        permute(&mut self.rho, perm);
        permute(&mut self.p, perm);
        permute(&mut self.m, perm);
        for column in &mut self.aux {
            permute(column, perm);
        }
        permute(&mut self.id, perm);
        self.order.resize(self.len(), 0);
        self.order[..nf].copy_from_slice(order);
    }

    /// Each particle's storage index by its global id.
    pub fn index_of_ids(&self) -> std::collections::HashMap<u64, usize> {
        self.id.iter().enumerate().map(|(i, &id)| (id, i)).collect()
    }

    /// The particles `keep` marks (a rank's owned ones, without its halo copies).
    pub fn select(&self, keep: &[bool]) -> Particles<D> {
        let rows: Vec<(usize, usize)> = (0..self.len())
            .filter(|&i| keep[i])
            .map(|i| (0, i))
            .collect();
        Self::take_rows(&[self], &rows)
    }

    /// Makes sure there are `columns` auxiliary columns, each as long as the particle set
    /// (new entries are 0).
    pub fn ensure_aux(&mut self, columns: usize) {
        let n = self.len();
        if self.aux.len() < columns {
            self.aux.resize(columns, Vec::new());
        }
        for c in &mut self.aux {
            c.resize(n, 0.0);
        }
    }

    /// Number of particles stored (fluid, wall and halo).
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True when no particle is stored.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Number of fluid particles.
    pub fn n_fluid(&self) -> usize {
        self.n_fluid
    }

    /// Indices of fluid particles.
    pub fn fluid(&self) -> Range<usize> {
        0..self.n_fluid
    }

    /// Indices of wall particles.
    pub fn walls(&self) -> Range<usize> {
        self.n_fluid..self.n_owned
    }

    /// Indices of particles this process owns (fluid and wall, no halo).
    pub fn owned(&self) -> Range<usize> {
        0..self.n_owned
    }

    /// What particle `i` is.
    pub fn kind(&self, i: usize) -> Kind {
        if i < self.n_fluid {
            Kind::Fluid
        } else {
            Kind::Wall
        }
    }

    /// Volume `V_i = m_i / rho_i`.
    #[inline(always)]
    pub fn volume(&self, i: usize) -> f64 {
        self.m[i] / self.rho[i]
    }

    /// Kinetic energy of the fluid, `sum_i m_i |u_i|^2 / 2`.
    pub fn kinetic_energy(&self) -> f64 {
        self.fluid()
            .map(|i| 0.5 * self.m[i] * self.u[i].norm_squared())
            .sum()
    }

    /// Largest fluid speed: the root of the largest `|u|^2` (one square root, not one per
    /// particle; the same bits, the square root being monotone and correctly rounded).
    pub fn max_speed(&self) -> f64 {
        self.u[self.fluid()]
            .iter()
            .map(|u| u.norm_squared())
            .fold(0.0, f64::max)
            .sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vector::Vector2;

    fn particles(n_fluid: usize, n_walls: usize, aux: usize) -> Particles<2> {
        let make = |k: usize| Particle {
            x: Vector2::new(k as f64, 0.5 * k as f64),
            u: Vector2::new(-(k as f64), 1.0),
            rho: 1000.0 + k as f64,
            p: k as f64,
            m: 2.0,
        };
        let fluid: Vec<_> = (0..n_fluid).map(make).collect();
        let walls: Vec<_> = (n_fluid..n_fluid + n_walls).map(make).collect();
        let mut p = Particles::new(&fluid, &walls);
        p.aux = (0..aux)
            .map(|a| (0..p.len()).map(|k| (a * k) as f64).collect())
            .collect();
        p
    }

    /// The parallel copy gives what `clone_from` gives, into buffers longer or shorter than
    /// the source, with more or fewer auxiliary columns.
    #[test]
    fn a_parallel_copy_equals_the_clone_whatever_the_buffers_held() {
        for (from, into) in [((40_000, 300, 2), (10, 3, 0)), ((7, 2, 1), (50_000, 10, 3))] {
            let source = particles(from.0, from.1, from.2);
            let mut copy = particles(into.0, into.1, into.2);
            copy.copy_from(&source, Execution::Parallel);
            assert_eq!(copy, source);
            let mut serial = particles(into.0, into.1, into.2);
            serial.copy_from(&source, Execution::Serial);
            assert_eq!(serial, source);
        }
    }
}
