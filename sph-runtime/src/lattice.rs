//! Particles on a square (cubic) lattice: fluid blocks and wall layers for building scenes,
//! in 2D ([`block`], [`walls`]) and in any dimension ([`block_nd`], [`walls_nd`]).
//!
//! A block `[x0, x0 + nx dp] x [y0, y0 + ny dp]` is filled with particles at the cell centres
//! `x0 + (k + 1/2) dp`, so the block's edges lie half a spacing outside the outermost
//! particles. Walls are built the same way from layers of cells outside the fluid's box, so
//! the geometric wall surface is the box edge.

use crate::vector::{Vector, Vector2};

/// Cell-centred lattice points of the box `[min, min + n dp]` in `D` dimensions, the first
/// axis fastest.
///
/// ```
/// use sph_runtime::lattice::block_nd;
/// use sph_runtime::Vector;
/// let pts = block_nd(Vector::<3>::zeros(), [2, 3, 4], 0.5);
/// assert_eq!(pts.len(), 24);
/// assert_eq!(pts[1], Vector::<3>::new(0.75, 0.25, 0.25));
/// ```
pub fn block_nd<const D: usize>(min: Vector<D>, n: [usize; D], dp: f64) -> Vec<Vector<D>> {
    let count: usize = n.iter().product();
    (0..count)
        .map(|k| {
            let c = cell(k, n);
            Vector::<D>::from_fn(|a, _| min[a] + (c[a] as f64 + 0.5) * dp)
        })
        .collect()
}

/// The indices of the `k`-th cell of a box of `n[a]` cells along each axis `a`, the first
/// axis fastest: the order of [`block_nd`] and [`walls_nd`].
///
/// ```
/// use sph_runtime::lattice::cell;
/// assert_eq!(cell(7, [2, 3, 4]), [1, 0, 1]);
/// ```
pub fn cell<const D: usize>(k: usize, n: [usize; D]) -> [usize; D] {
    let mut rest = k;
    std::array::from_fn(|a| {
        let c = rest % n[a];
        rest /= n[a];
        c
    })
}

/// Wall particles in `layers` layers around the box `[min, min + n dp]` in `D` dimensions,
/// on the sides `walled[a] = (low, high)` of each axis `a` (edges and corners filled where
/// walled sides meet), the first axis fastest.
///
/// ```
/// use sph_runtime::lattice::walls_nd;
/// use sph_runtime::Vector;
/// // An open-topped 2 x 2 x 2 box with one layer: 4 x 4 x 3 cells less the 2 x 2 x 2 inside.
/// let pts = walls_nd(Vector::<3>::zeros(), [2, 2, 2], 1.0, 1, [(true, true), (true, true), (true, false)]);
/// assert_eq!(pts.len(), 4 * 4 * 3 - 8);
/// ```
pub fn walls_nd<const D: usize>(
    min: Vector<D>,
    n: [usize; D],
    dp: f64,
    layers: usize,
    walled: [(bool, bool); D],
) -> Vec<Vector<D>> {
    let l = layers as i64;
    let lo: [i64; D] = std::array::from_fn(|a| if walled[a].0 { -l } else { 0 });
    let hi: [i64; D] = std::array::from_fn(|a| n[a] as i64 + if walled[a].1 { l } else { 0 });
    let span: [usize; D] = std::array::from_fn(|a| (hi[a] - lo[a]) as usize);
    let count: usize = span.iter().product();
    let mut pts = Vec::new();
    for k in 0..count {
        let c = cell(k, span);
        let idx: [i64; D] = std::array::from_fn(|a| c[a] as i64 + lo[a]);
        if (0..D).all(|a| (0..n[a] as i64).contains(&idx[a])) {
            continue; // inside the fluid box
        }
        pts.push(Vector::<D>::from_fn(|a, _| {
            min[a] + (idx[a] as f64 + 0.5) * dp
        }));
    }
    pts
}

/// Cell-centred lattice points of the box `[min, min + n dp]` (2D): [`block_nd`].
pub fn block(min: Vector2, nx: usize, ny: usize, dp: f64) -> Vec<Vector2> {
    block_nd(min, [nx, ny], dp)
}

/// Which sides of a rectangular container have walls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sides {
    pub left: bool,
    pub right: bool,
    pub bottom: bool,
    pub top: bool,
}

/// Wall particles in `layers` layers around the box `[min, min + (nx, ny) dp]` on the given
/// sides (corners filled where two walled sides meet).
pub fn walls(
    min: Vector2,
    nx: usize,
    ny: usize,
    dp: f64,
    layers: usize,
    sides: Sides,
) -> Vec<Vector2> {
    walls_nd(
        min,
        [nx, ny],
        dp,
        layers,
        [(sides.left, sides.right), (sides.bottom, sides.top)],
    )
}

/// Number of wall layers needed to cover an interaction radius `radius` at spacing `dp`.
pub fn layers_for(radius: f64, dp: f64) -> usize {
    (radius / dp - 1e-9).ceil().max(1.0) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walls_surround_the_box_without_overlap() {
        let dp = 0.1;
        let fluid = block(Vector2::zeros(), 4, 3, dp);
        let sides = Sides {
            left: true,
            right: true,
            bottom: true,
            top: false,
        };
        let w = walls(Vector2::zeros(), 4, 3, dp, 2, sides);
        // (4 + 2*2) * (3 + 2) - 4*3 cells
        assert_eq!(w.len(), 8 * 5 - 12);
        for p in &w {
            assert!(fluid.iter().all(|f| (f - p).norm() > 0.5 * dp));
            assert!(p.y < 0.3, "no top wall requested");
        }
        assert_eq!(layers_for(0.26, 0.1), 3);
        assert_eq!(layers_for(0.3, 0.1), 3);
    }
}
