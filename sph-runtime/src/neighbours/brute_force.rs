//! The `O(N^2)` definition of the pair list, used to test the fast searches.

use super::PairList;
use crate::domain::Domain;
use crate::vector::Vector;

/// All pairs `i != j` with `|dx_ij| < radius` (minimum image on periodic axes).
pub fn brute_force<const D: usize>(x: &[Vector<D>], domain: &Domain<D>, radius: f64) -> PairList {
    let r2 = radius * radius;
    let rows: Vec<Vec<u32>> = (0..x.len())
        .map(|i| {
            (0..x.len())
                .filter(|&j| j != i && domain.delta(&x[i], &x[j]).norm_squared() < r2)
                .map(|j| j as u32)
                .collect()
        })
        .collect();
    PairList::from_rows(&rows)
}
