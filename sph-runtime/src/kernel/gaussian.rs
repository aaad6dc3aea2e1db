//! The paper's Gaussian kernel, truncated at a stated radius.
//!
//! ```text
//! W(r) = exp(-r^2/h^2) / (pi^{d/2} h^d),          r < kappa h   (0 beyond)
//! F(r) = -(1/r) dW/dr = (2/h^2) W(r)              (2D: 2/(pi h^4) exp(-r^2/h^2), the paper's gradW_size)
//! ```
//!
//! The Gaussian has no compact support, so the result of a truncated sum depends on the cut-off
//! `kappa`. The paper's bins of size `2h` imply `kappa = 2`, which drops `exp(-4) = 1.8%` of the
//! kernel's mass in 2D; `kappa = 3` drops `exp(-9) = 0.012%`. The kernel is not renormalised,
//! so `integral W = 1 - exp(-kappa^2)` in 2D.

use super::SmoothingKernel;
use std::f64::consts::PI;

/// Gaussian kernel cut at `cutoff * h`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gaussian {
    h: f64,
    cutoff: f64,
    inv_h2: f64,
    sigma: f64,
    support2: f64,
}

impl Gaussian {
    /// Gaussian with smoothing length `h`, cut at `cutoff * h`, in `dim` dimensions.
    pub fn new(h: f64, cutoff: f64, dim: usize) -> Self {
        assert!(
            h > 0.0 && cutoff > 0.0,
            "smoothing length and cut-off must be positive"
        );
        let sigma = 1.0 / (PI.powf(dim as f64 / 2.0) * h.powi(dim as i32));
        Self {
            h,
            cutoff,
            inv_h2: 1.0 / (h * h),
            sigma,
            support2: (cutoff * h).powi(2),
        }
    }

    /// The cut-off radius in units of `h`.
    pub fn cutoff(&self) -> f64 {
        self.cutoff
    }
}

impl SmoothingKernel for Gaussian {
    fn h(&self) -> f64 {
        self.h
    }
    fn support(&self) -> f64 {
        self.cutoff * self.h
    }
    #[inline(always)]
    fn w_f(&self, r2: f64) -> (f64, f64) {
        if r2 >= self.support2 {
            return (0.0, 0.0);
        }
        let w = self.sigma * (-r2 * self.inv_h2).exp();
        (w, 2.0 * self.inv_h2 * w)
    }
}
