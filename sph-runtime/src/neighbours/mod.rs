//! Neighbour search: which pairs `(i, j)` lie within the interaction radius `R`.
//!
//! The result is a [`PairList`]: the non-zeros of the paper's interaction matrix `I` in COO
//! form (`rows`, `cols`), holding both `i -> j` and `j -> i`, never `i -> i`, sorted by row and
//! then by column, with CSR row offsets. Sorting makes the list independent of how it was
//! found (and of the thread count), which is what makes results deterministic.
//!
//! Three ways to keep the list current, all producing the same set:
//! - [`CellListRebuild`]: bin sort into cells of edge `>= R`, search the `3^D` stencil, every step;
//! - [`IncrementalBins`]: the paper's §5 update: only particles that changed bin have their
//!   rows and columns removed and re-inserted;
//! - [`VerletList`]: candidates within `R + skin`, rebuilt when a particle has moved `skin / 2`.
//!
//! [`brute_force`] is the `O(N^2)` definition the others are tested against.

pub mod brute_force;
pub mod cell_grid;
pub mod pair_list;
pub mod rebuild;

pub use brute_force::brute_force;
pub use cell_grid::CellGrid;
pub use pair_list::PairList;
pub use rebuild::CellListRebuild;

use crate::domain::Domain;
use crate::vector::Vector;

/// Something that keeps a [`PairList`] current as particles move.
pub trait NeighbourSearch<const D: usize>: Send {
    /// Brings `pairs` up to date for positions `x` (pairs with `|dx_ij| < radius`).
    fn update(&mut self, x: &[Vector<D>], domain: &Domain<D>, pairs: &mut PairList);
    /// The interaction radius `R`.
    fn radius(&self) -> f64;
    /// A short name for reports.
    fn name(&self) -> &'static str;
}
