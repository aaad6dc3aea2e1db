//! Fresh pair list every step: bin sort, then a `3^D` stencil search per particle.
//!
//! Rows are found in parallel in fixed-size chunks ([`super::row_chunks`]), each row sorted by
//! column, and the chunks concatenated in order, so the list is identical for any thread count.

use super::filter::push_within;
use super::row_chunks::RowChunks;
use super::{CellGrid, NeighbourSearch, PairList};
use crate::domain::Domain;
use crate::pair_pass::Execution;
use crate::vector::Vector;

/// Rebuilds the pair list from scratch at every update.
#[derive(Clone, Debug)]
pub struct CellListRebuild<const D: usize> {
    radius: f64,
    grid: Option<CellGrid<D>>,
    chunks: RowChunks,
}

impl<const D: usize> CellListRebuild<D> {
    /// A search for interaction radius `radius`.
    pub fn new(radius: f64) -> Self {
        Self {
            radius,
            grid: None,
            chunks: RowChunks::default(),
        }
    }

    /// The same search with its rows found on `exec` (parallel unless told otherwise); the
    /// list is the same either way.
    pub fn with_execution(mut self, exec: Execution) -> Self {
        self.chunks.exec = exec;
        self
    }
}

/// Fills `pairs` with all pairs within `radius` of the particles binned in `grid`, through
/// the buffers `chunks`.
pub(crate) fn search_binned<const D: usize>(
    grid: &CellGrid<D>,
    x: &[Vector<D>],
    domain: &Domain<D>,
    radius: f64,
    chunks: &mut RowChunks,
    pairs: &mut PairList,
) {
    let r2 = radius * radius;
    chunks.fill(x.len(), pairs, |i, cols| {
        let start = cols.len();
        let xi = &x[i];
        grid.for_each_stencil_cell(&grid.coords(xi), |cell| {
            push_within(cols, grid.particles_in(cell), |j| {
                j as usize != i && domain.delta(xi, &x[j as usize]).norm_squared() < r2
            });
        });
        cols[start..].sort_unstable();
    });
}

impl<const D: usize> NeighbourSearch<D> for CellListRebuild<D> {
    fn update(&mut self, x: &[Vector<D>], domain: &Domain<D>, pairs: &mut PairList) {
        let grid = match &mut self.grid {
            Some(g) if g.matches(domain, self.radius) => g,
            slot => slot.insert(CellGrid::new(domain, self.radius)),
        };
        grid.bin(x);
        search_binned(grid, x, domain, self.radius, &mut self.chunks, pairs);
    }
    fn radius(&self) -> f64 {
        self.radius
    }
    fn name(&self) -> &'static str {
        "cell-list rebuild"
    }
    fn memory_parts(&self, m: &mut crate::memory_use::MemoryUse) {
        use crate::memory_use::HeapBytes;
        let grid = self.grid.as_ref().map_or(0, HeapBytes::heap_bytes);
        m.push("search grid", grid, false);
        m.push("search row buffers", self.chunks.heap_bytes(), true);
    }
}
