//! Wendland C2 kernel (Wendland 1995), support `2h`.
//!
//! With `q = r/h`, for `q < 2`:
//!
//! ```text
//! W(q) = sigma_d (1 - q/2)^4 (2q + 1),     sigma_2 = 7/(4 pi h^2),  sigma_3 = 21/(16 pi h^3)
//! dW/dr = -5 sigma_d q (1 - q/2)^3 / h  =>  F(r) = 5 sigma_d (1 - q/2)^3 / h^2
//! ```

use super::SmoothingKernel;
use std::f64::consts::PI;

/// Wendland C2 kernel in 2D or 3D.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WendlandC2 {
    h: f64,
    inv_h: f64,
    sigma: f64,
}

impl WendlandC2 {
    /// Wendland C2 with smoothing length `h` in `dim` (2 or 3) dimensions.
    pub fn new(h: f64, dim: usize) -> Self {
        assert!(h > 0.0, "smoothing length must be positive");
        let sigma = match dim {
            2 => 7.0 / (4.0 * PI * h * h),
            3 => 21.0 / (16.0 * PI * h * h * h),
            _ => panic!("Wendland C2 is defined here for 2 and 3 dimensions, not {dim}"),
        };
        Self {
            h,
            inv_h: 1.0 / h,
            sigma,
        }
    }
}

impl SmoothingKernel for WendlandC2 {
    fn h(&self) -> f64 {
        self.h
    }
    fn support(&self) -> f64 {
        2.0 * self.h
    }
    #[inline(always)]
    fn w_f(&self, r2: f64) -> (f64, f64) {
        let q = r2.sqrt() * self.inv_h;
        if q >= 2.0 {
            return (0.0, 0.0);
        }
        let t = 1.0 - 0.5 * q;
        let t3 = t * t * t;
        (
            self.sigma * t3 * t * (2.0 * q + 1.0),
            5.0 * self.sigma * t3 * self.inv_h * self.inv_h,
        )
    }
}
