//! Particles on a square lattice: fluid blocks and wall layers for building scenes.
//!
//! A block `[x0, x0 + nx dp] x [y0, y0 + ny dp]` is filled with particles at the cell centres
//! `x0 + (k + 1/2) dp`, so the block's edges lie half a spacing outside the outermost
//! particles. Walls are built the same way from layers of cells outside the fluid's box, so
//! the geometric wall surface is the box edge.

use crate::vector::Vector2;

/// Cell-centred lattice points of the box `[min, min + n dp]` (2D).
pub fn block(min: Vector2, nx: usize, ny: usize, dp: f64) -> Vec<Vector2> {
    let mut pts = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            pts.push(Vector2::new(
                min.x + (i as f64 + 0.5) * dp,
                min.y + (j as f64 + 0.5) * dp,
            ));
        }
    }
    pts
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
    let l = layers as i64;
    let (nx, ny) = (nx as i64, ny as i64);
    let i_range = (if sides.left { -l } else { 0 })..(if sides.right { nx + l } else { nx });
    let j_range = (if sides.bottom { -l } else { 0 })..(if sides.top { ny + l } else { ny });
    let mut pts = Vec::new();
    for j in j_range {
        for i in i_range.clone() {
            if (0..nx).contains(&i) && (0..ny).contains(&j) {
                continue; // inside the fluid box
            }
            pts.push(Vector2::new(
                min.x + (i as f64 + 0.5) * dp,
                min.y + (j as f64 + 0.5) * dp,
            ));
        }
    }
    pts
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
