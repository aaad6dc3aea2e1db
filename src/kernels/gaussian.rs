//! The paper's Gaussian, cut at `cutoff * h`.
//!
//! ```text
//! W(r) = exp(-r^2/h^2) / (pi^{d/2} h^d),          r < cutoff h   (0 beyond)
//! F(r) = -(1/r) dW/dr = (2/h^2) W(r)              (2D: 2/(pi h^4) exp(-r^2/h^2), the paper's gradW_size)
//! ```
//!
//! The Gaussian has no compact support, so a truncated sum depends on the cut-off. The
//! paper's bins of size `2h` imply a cut-off of 2, which drops `exp(-4) = 1.8%` of the
//! kernel's mass in 2D; 3 drops `exp(-9) = 0.012%`. The kernel is not renormalised, so
//! `int W dV = 1 - exp(-cutoff^2)` in 2D.

use sph_macros::sph_kernel;

sph_kernel! {
    /// The paper's Gaussian, truncated at cutoff h (not renormalised).
    pub kernel gaussian(cutoff = 3) {
        support: cutoff;
        truncated;
        sigma_1: 1 / sqrt(pi);
        sigma_2: 1 / pi;
        sigma_3: 1 / pow(pi, 1.5);
        w(q) = exp(-q * q);
    }
}
