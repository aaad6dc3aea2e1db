//! Neighbour search: which pairs `(i, j)` lie within the interaction radius `R`.
//!
//! The result is a [`PairList`]: the non-zeros of the paper's interaction matrix `I` in CSR
//! form (row offsets and columns), holding both `i -> j` and `j -> i`, never `i -> i`, sorted
//! by row and then by column ([`row_chunks`] writes it in parallel, in order). Sorting makes
//! the list independent of how it was found (and of the thread count), which is what makes
//! results deterministic.
//!
//! Three ways to keep the list current, all producing the same set:
//! - [`CellListRebuild`]: bin sort into cells of edge `>= R`, search the `3^D` stencil, every step;
//! - [`IncrementalBins`]: the paper's §5 update: only particles that changed bin have their
//!   rows and columns removed and re-inserted;
//! - [`VerletList`]: candidates within `R + skin`, rebuilt when a particle has moved `skin / 2`.
//!
//! [`brute_force()`] is the `O(N^2)` definition the others are tested against.

pub mod brute_force;
pub mod cell_grid;
mod filter;
pub mod incremental;
pub mod pair_list;
pub mod rebuild;
pub mod row_chunks;
pub mod verlet;

pub use brute_force::brute_force;
pub use cell_grid::CellGrid;
pub use incremental::IncrementalBins;
pub use pair_list::PairList;
pub use rebuild::CellListRebuild;
pub use verlet::VerletList;

use crate::domain::Domain;
use crate::pair_pass::Execution;
use crate::vector::Vector;

/// Something that keeps a [`PairList`] current as particles move.
pub trait NeighbourSearch<const D: usize>: Send {
    /// Brings `pairs` up to date for positions `x` (pairs with `|dx_ij| < radius`).
    fn update(&mut self, x: &[Vector<D>], domain: &Domain<D>, pairs: &mut PairList);
    /// The interaction radius `R`.
    fn radius(&self) -> f64;
    /// A short name for reports.
    fn name(&self) -> &'static str;
    /// The particles have been renumbered ([`crate::reorder`]): whatever the search keeps
    /// by storage index is forgotten, so the next [`Self::update`] builds afresh (its
    /// allocations kept). A search that keeps nothing between updates does nothing.
    fn renumbered(&mut self) {}
    /// Adds the heap the search keeps between updates to `m`, as named parts
    /// ([`crate::memory_use`]): its own lists and buffers, not the pair list it fills.
    fn memory_parts(&self, m: &mut crate::memory_use::MemoryUse) {
        let _ = m;
    }
}

/// Which neighbour search to use, by name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SearchKind {
    /// [`CellListRebuild`]: a fresh cell-list search every step.
    Rebuild,
    /// [`IncrementalBins`]: the paper's §5 update of the particles that changed bin.
    Incremental,
    /// [`VerletList`] with the given skin.
    Verlet {
        /// Extra radius of the candidate list; rebuilt after a move of `skin / 2`.
        skin: f64,
    },
}

/// Builds the neighbour search `kind` for interaction radius `radius`, its rows found on
/// `exec` (the list is the same for either).
pub fn make_search<const D: usize>(
    kind: SearchKind,
    radius: f64,
    exec: Execution,
) -> Box<dyn NeighbourSearch<D>> {
    match kind {
        SearchKind::Rebuild => Box::new(CellListRebuild::new(radius).with_execution(exec)),
        SearchKind::Incremental => Box::new(IncrementalBins::new(radius).with_execution(exec)),
        SearchKind::Verlet { skin } => Box::new(VerletList::new(radius, skin).with_execution(exec)),
    }
}
