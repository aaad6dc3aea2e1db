//! Verlet list: candidates within `R + s` (the skin `s`), reused until a particle has moved
//! more than `s / 2`.
//!
//! # Why `s / 2` is safe
//!
//! At a build, at positions `x^0`, the candidates are all pairs with `|dx_ij^0| < R + s`. Let
//! `u_i = x_i - x_i^0` be the displacement since then and suppose `|u_i| <= s / 2` for every
//! particle. For a pair that is *not* a candidate, `|dx_ij^0| >= R + s`, and the triangle
//! inequality gives
//!
//! ```text
//! |dx_ij| = |dx_ij^0 + u_j - u_i| >= |dx_ij^0| - |u_i| - |u_j| >= R + s - s/2 - s/2 = R,
//! ```
//!
//! so it is not within `R` (the pair list keeps `|dx_ij| < R`, strictly) and is not missed. The
//! list is therefore rebuilt as soon as some `|u_i| > s / 2`; until then each update only
//! filters the candidates by `|dx_ij|^2 < R^2`.
//!
//! On periodic axes every distance above is the minimum-image distance, which is the metric of
//! the flat torus, so the triangle inequality still holds; the displacement is measured the
//! same way, `u_i = domain.delta(x_i^0, x_i)`. A particle that crosses a periodic edge and is
//! wrapped back into the box has therefore moved by its small true step, not by `L`.
//!
//! The list is also rebuilt when the particle count or the domain changes. The test against
//! `s / 2` is made on squares with a relative margin of `1e-12`, so rounding can only cause an
//! early rebuild, never a late one.
//!
//! # Cost
//!
//! A build is a bin sort into cells of edge `>= R + s` and a stencil search (as
//! [`CellListRebuild`](super::CellListRebuild), with the larger radius). Every update costs
//! `O(N)` for the displacement test plus `O(N k_s)` to filter the `k_s` candidates per particle,
//! where `k_s / k_R ≈ ((R + s) / R)^D` is the price of the skin.

use super::incremental::emit_within;
use super::rebuild::search_binned;
use super::row_chunks::RowChunks;
use super::{CellGrid, NeighbourSearch, PairList};
use crate::domain::Domain;
use crate::pair_pass::{any_zipped, Execution};
use crate::vector::Vector;

/// A Verlet (skin) neighbour list.
#[derive(Clone, Debug)]
pub struct VerletList<const D: usize> {
    radius: f64,
    skin: f64,
    /// The domain of the last build; `None` before the first update.
    domain: Option<Domain<D>>,
    grid: Option<CellGrid<D>>,
    /// Positions at the last build.
    x_ref: Vec<Vector<D>>,
    /// Pairs within `radius + skin` at the last build.
    candidates: PairList,
    /// The buffers the candidates and the pair list are written through.
    chunks: RowChunks,
    rebuilds: usize,
    updates: usize,
}

impl<const D: usize> VerletList<D> {
    /// A Verlet list for interaction radius `radius` with skin `skin >= 0`.
    pub fn new(radius: f64, skin: f64) -> Self {
        assert!(radius > 0.0, "interaction radius must be positive");
        assert!(
            skin >= 0.0 && skin.is_finite(),
            "skin must be finite and non-negative"
        );
        Self {
            radius,
            skin,
            domain: None,
            grid: None,
            x_ref: Vec::new(),
            candidates: PairList::default(),
            chunks: RowChunks::default(),
            rebuilds: 0,
            updates: 0,
        }
    }

    /// The same search with its rows found on `exec` (parallel unless told otherwise); the
    /// list is the same either way.
    pub fn with_execution(mut self, exec: Execution) -> Self {
        self.chunks.exec = exec;
        self
    }

    /// The skin `s`.
    pub fn skin(&self) -> f64 {
        self.skin
    }

    /// Number of builds of the candidate list so far (the first one included).
    pub fn rebuilds(&self) -> usize {
        self.rebuilds
    }

    /// Number of updates so far.
    pub fn updates(&self) -> usize {
        self.updates
    }

    /// Number of candidate pairs (within `R + s` at the last build, both directions).
    pub fn n_candidates(&self) -> usize {
        self.candidates.len()
    }

    /// True when the candidates of the last build may miss a pair at positions `x`.
    fn stale(&self, x: &[Vector<D>], domain: &Domain<D>) -> bool {
        if self.domain.as_ref() != Some(domain) || self.x_ref.len() != x.len() {
            return true;
        }
        let half = 0.5 * self.skin;
        let limit = half * half * (1.0 - 1e-12);
        any_zipped(self.chunks.exec, x, &self.x_ref, |xi, x0| {
            domain.delta(x0, xi).norm_squared() > limit
        })
    }

    fn build(&mut self, x: &[Vector<D>], domain: &Domain<D>) {
        let outer = self.radius + self.skin;
        let grid = match &mut self.grid {
            Some(g) if self.domain.as_ref() == Some(domain) => g,
            slot => slot.insert(CellGrid::new(domain, outer)),
        };
        grid.bin(x);
        search_binned(
            grid,
            x,
            domain,
            outer,
            &mut self.chunks,
            &mut self.candidates,
        );
        self.domain = Some(domain.clone());
        self.x_ref.clear();
        self.x_ref.extend_from_slice(x);
        self.rebuilds += 1;
    }
}

impl<const D: usize> NeighbourSearch<D> for VerletList<D> {
    fn update(&mut self, x: &[Vector<D>], domain: &Domain<D>, pairs: &mut PairList) {
        if self.stale(x, domain) {
            self.build(x, domain);
        }
        let c = &self.candidates;
        emit_within(
            x.len(),
            |i| c.row(i),
            x,
            domain,
            self.radius,
            &mut self.chunks,
            pairs,
        );
        self.updates += 1;
    }
    fn radius(&self) -> f64 {
        self.radius
    }
    fn name(&self) -> &'static str {
        "verlet list"
    }
    fn renumbered(&mut self) {
        // A reference set of another length is stale: the next update rebuilds.
        self.x_ref.clear();
    }
    fn memory_parts(&self, m: &mut crate::memory_use::MemoryUse) {
        use crate::memory_use::HeapBytes;
        let grid = self.grid.as_ref().map_or(0, HeapBytes::heap_bytes);
        let reference = self.x_ref.heap_bytes() + self.candidates.offsets.heap_bytes();
        m.push("search grid and reference", grid + reference, false);
        m.push("Verlet candidates", self.candidates.cols.heap_bytes(), true);
        m.push("search row buffers", self.chunks.heap_bytes(), true);
    }
}
