//! Cubic B-spline kernel (Monaghan & Lattanzio 1985), support `2h`.
//!
//! With `q = r/h`:
//!
//! ```text
//! W(q) = sigma_d (1 - 3/2 q^2 + 3/4 q^3)   0 <= q < 1
//!        sigma_d (2 - q)^3 / 4              1 <= q < 2
//! sigma_1 = 2/(3h),  sigma_2 = 10/(7 pi h^2),  sigma_3 = 1/(pi h^3)
//! F(r) = -(1/r) dW/dr = sigma_d (3 - 9/4 q) / h^2         q < 1
//!                       sigma_d 3 (2 - q)^2 / (4 q h^2)    1 <= q < 2
//! ```

use super::SmoothingKernel;
use std::f64::consts::PI;

/// Cubic B-spline in 1, 2 or 3 dimensions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicSpline {
    h: f64,
    inv_h: f64,
    sigma: f64,
}

impl CubicSpline {
    /// Cubic spline with smoothing length `h` in `dim` dimensions.
    pub fn new(h: f64, dim: usize) -> Self {
        assert!(h > 0.0, "smoothing length must be positive");
        let sigma = match dim {
            1 => 2.0 / (3.0 * h),
            2 => 10.0 / (7.0 * PI * h * h),
            3 => 1.0 / (PI * h * h * h),
            _ => panic!("the cubic spline is defined for 1 to 3 dimensions, not {dim}"),
        };
        Self {
            h,
            inv_h: 1.0 / h,
            sigma,
        }
    }
}

impl SmoothingKernel for CubicSpline {
    fn h(&self) -> f64 {
        self.h
    }
    fn support(&self) -> f64 {
        2.0 * self.h
    }
    #[inline(always)]
    fn w_f(&self, r2: f64) -> (f64, f64) {
        let q = r2.sqrt() * self.inv_h;
        let ih2 = self.inv_h * self.inv_h;
        if q < 1.0 {
            let w = self.sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
            (w, self.sigma * (3.0 - 2.25 * q) * ih2)
        } else if q < 2.0 {
            let t = 2.0 - q;
            (
                self.sigma * 0.25 * t * t * t,
                self.sigma * 0.75 * t * t / q * ih2,
            )
        } else {
            (0.0, 0.0)
        }
    }
}
