//! The computational box, its periodic axes and the minimum-image convention.
//!
//! For a periodic axis `a` of length `L_a`, the separation of two particles is wrapped into
//! `[-L_a/2, L_a/2)`: `dx_ij = x_j - x_i - L_a round((x_j - x_i)/L_a)`. This is exact as long as
//! the interaction radius is below `L_a / 2`, which [`Domain::check_radius`] enforces.

use crate::vector::Vector;

/// An axis-aligned box with, per axis, an optional periodic wrap.
#[derive(Clone, Debug, PartialEq)]
pub struct Domain<const D: usize> {
    /// Lower corner of the box.
    pub min: Vector<D>,
    /// Upper corner of the box.
    pub max: Vector<D>,
    /// `periodic[a]` is true when axis `a` wraps around.
    pub periodic: [bool; D],
}

impl<const D: usize> Domain<D> {
    /// A box without periodic axes.
    pub fn new(min: Vector<D>, max: Vector<D>) -> Self {
        Self {
            min,
            max,
            periodic: [false; D],
        }
    }

    /// The same box with the given axes made periodic.
    pub fn with_periodic(mut self, periodic: [bool; D]) -> Self {
        self.periodic = periodic;
        self
    }

    /// Edge lengths of the box.
    pub fn lengths(&self) -> Vector<D> {
        self.max - self.min
    }

    /// `x_j - x_i` under the minimum-image convention on periodic axes.
    ///
    /// Positions on periodic axes are expected inside the box (the simulation wraps them after
    /// every move), so `|x_j - x_i| < L` and one compare-and-subtract suffices; it is exact and
    /// avoids the libm `round` call that a baseline x86-64 build makes (measured at 12% of a
    /// pair pass).
    #[inline(always)]
    pub fn delta(&self, xi: &Vector<D>, xj: &Vector<D>) -> Vector<D> {
        let mut d = xj - xi;
        for a in 0..D {
            if self.periodic[a] {
                let l = self.max[a] - self.min[a];
                if d[a] > 0.5 * l {
                    d[a] -= l;
                } else if d[a] < -0.5 * l {
                    d[a] += l;
                }
            }
        }
        d
    }

    /// Maps a position back into the box along periodic axes (no-op on closed axes).
    #[inline]
    pub fn wrap(&self, x: &mut Vector<D>) {
        for a in 0..D {
            if self.periodic[a] && !(self.min[a]..self.max[a]).contains(&x[a]) {
                let l = self.max[a] - self.min[a];
                x[a] = self.min[a] + (x[a] - self.min[a]).rem_euclid(l);
                if x[a] >= self.max[a] {
                    x[a] = self.min[a]; // rem_euclid can round up to exactly l
                }
            }
        }
    }

    /// Refuses an interaction radius that the minimum image cannot represent.
    pub fn check_radius(&self, radius: f64) -> Result<(), crate::Error> {
        for a in 0..D {
            let l = self.max[a] - self.min[a];
            if self.periodic[a] && 2.0 * radius > l {
                return Err(crate::Error::PeriodicAxisTooShort {
                    axis: a,
                    length: l,
                    radius,
                });
            }
        }
        Ok(())
    }
}
