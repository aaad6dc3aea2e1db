//! Fresh pair list every step: bin sort, then a `3^D` stencil search per particle.
//!
//! Rows are found in parallel in fixed-size chunks, each row sorted by column, and the chunks
//! concatenated in order, so the list is identical for any thread count.

use super::{CellGrid, NeighbourSearch, PairList};
use crate::domain::Domain;
use crate::vector::Vector;
use rayon::prelude::*;

/// Rebuilds the pair list from scratch at every update.
#[derive(Clone, Debug)]
pub struct CellListRebuild<const D: usize> {
    radius: f64,
    grid: Option<CellGrid<D>>,
}

impl<const D: usize> CellListRebuild<D> {
    /// A search for interaction radius `radius`.
    pub fn new(radius: f64) -> Self {
        Self { radius, grid: None }
    }
}

/// Rows per parallel work item.
const CHUNK: usize = 512;

/// Fills `pairs` with all pairs within `radius` of the particles binned in `grid`.
pub(crate) fn search_binned<const D: usize>(
    grid: &CellGrid<D>,
    x: &[Vector<D>],
    domain: &Domain<D>,
    radius: f64,
    pairs: &mut PairList,
) {
    let r2 = radius * radius;
    let n = x.len();
    let chunks: Vec<(Vec<u32>, Vec<u32>)> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut counts = Vec::with_capacity(CHUNK);
            let mut cols = Vec::new();
            for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
                let start = cols.len();
                let xi = &x[i];
                grid.for_each_stencil_cell(&grid.coords(xi), |cell| {
                    for &j in grid.particles_in(cell) {
                        if j as usize != i && domain.delta(xi, &x[j as usize]).norm_squared() < r2 {
                            cols.push(j);
                        }
                    }
                });
                cols[start..].sort_unstable();
                counts.push((cols.len() - start) as u32);
            }
            (counts, cols)
        })
        .collect();
    pairs.cols.clear();
    pairs.offsets.clear();
    pairs.offsets.push(0);
    let mut total = 0u32;
    for (counts, cols) in &chunks {
        pairs.cols.extend_from_slice(cols);
        for &k in counts {
            total += k;
            pairs.offsets.push(total);
        }
    }
    pairs.fill_rows_from_offsets();
}

impl<const D: usize> NeighbourSearch<D> for CellListRebuild<D> {
    fn update(&mut self, x: &[Vector<D>], domain: &Domain<D>, pairs: &mut PairList) {
        let grid = match &mut self.grid {
            Some(g) if g.matches(domain, self.radius) => g,
            slot => slot.insert(CellGrid::new(domain, self.radius)),
        };
        grid.bin(x);
        search_binned(grid, x, domain, self.radius, pairs);
    }
    fn radius(&self) -> f64 {
        self.radius
    }
    fn name(&self) -> &'static str {
        "cell-list rebuild"
    }
}
