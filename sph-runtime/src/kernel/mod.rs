//! Smoothing kernels `W(r, h)` and their gradients.
//!
//! Every kernel here is radial, `W(x_i - x_j) = W(r)`, `r = |x_i - x_j|`. Its gradient with
//! respect to `x_i` is written through the non-negative scalar
//!
//! ```text
//! F(r) = -(1/r) dW/dr,        gradW_ij = grad_i W(x_i - x_j) = F(r) * dx_ij,   dx_ij = x_j - x_i
//! ```
//!
//! which is the paper's `gradW_size` for the Gaussian. `F` is finite at `r = 0` for all
//! kernels here, so no division by `r` is ever needed and coincident particles give a zero
//! gradient instead of NaN. Kernels are evaluated from `r^2` so the Gaussian never takes a
//! square root.
//!
//! | kernel | file | support | source |
//! | --- | --- | --- | --- |
//! | Gaussian, truncated at `kappa h` | [`gaussian`] | `kappa h` (`kappa` = 2 or 3) | the paper, §1 |
//! | Wendland C2 | [`wendland_c2`] | `2h` | Wendland (1995); Dehnen & Aly (2012) |
//! | cubic B-spline | [`cubic_spline`] | `2h` | Monaghan & Lattanzio (1985) |

pub mod cubic_spline;
pub mod gaussian;
pub mod wendland_c2;

pub use cubic_spline::CubicSpline;
pub use gaussian::Gaussian;
pub use wendland_c2::WendlandC2;

/// A radial smoothing kernel with compact (or truncated) support.
pub trait SmoothingKernel: Send + Sync {
    /// Smoothing length `h`.
    fn h(&self) -> f64;
    /// Radius beyond which the kernel is zero.
    fn support(&self) -> f64;
    /// `W(r)` and `F(r) = -(1/r) dW/dr` from `r^2`; both are zero for `r >= support`.
    fn w_f(&self, r2: f64) -> (f64, f64);
    /// `W(r)` from `r^2`.
    fn w(&self, r2: f64) -> f64 {
        self.w_f(r2).0
    }
}

/// Which kernel a scene or scheme asks for, by name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KernelKind {
    /// The paper's Gaussian, cut at `cutoff * h`.
    Gaussian {
        cutoff: f64,
    },
    WendlandC2,
    CubicSpline,
}

impl KernelKind {
    /// Floating-point operations of one evaluation reading `W`, `F` or both, counted from
    /// this module's code (a comparison, `sqrt` and `exp` count as one each); for the cost
    /// estimate `sph plan` prints.
    pub fn flops(self, w: bool, f: bool) -> u32 {
        match (self, w, f) {
            (_, false, false) => 0,
            // sqrt, q = r / h, q >= 2, t = 1 - q / 2, t^3; W: sigma t^3 t (2q + 1); F: 5 sigma t^3 / h^2
            (KernelKind::WendlandC2, true, false) => 7 + 5,
            (KernelKind::WendlandC2, false, true) => 7 + 4,
            (KernelKind::WendlandC2, true, true) => 7 + 9,
            // r^2 >= cut^2; W: sigma exp(-r^2 / h^2); F: 2 W / h^2
            (KernelKind::Gaussian { .. }, true, false) => 5,
            (KernelKind::Gaussian { .. }, _, true) => 7,
            // sqrt, q, two comparisons, the inner branch's polynomial
            (KernelKind::CubicSpline, true, false) => 4 + 8,
            (KernelKind::CubicSpline, false, true) => 4 + 4,
            (KernelKind::CubicSpline, true, true) => 4 + 12,
        }
    }
}

/// A kernel chosen at run time (enum dispatch over the kernels of this module).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kernel {
    Gaussian(Gaussian),
    WendlandC2(WendlandC2),
    CubicSpline(CubicSpline),
}

impl Kernel {
    /// Builds the kernel `kind` with smoothing length `h` in `dim` dimensions.
    pub fn new(kind: KernelKind, h: f64, dim: usize) -> Self {
        match kind {
            KernelKind::Gaussian { cutoff } => Kernel::Gaussian(Gaussian::new(h, cutoff, dim)),
            KernelKind::WendlandC2 => Kernel::WendlandC2(WendlandC2::new(h, dim)),
            KernelKind::CubicSpline => Kernel::CubicSpline(CubicSpline::new(h, dim)),
        }
    }

    /// The kind this kernel was built from.
    pub fn kind(&self) -> KernelKind {
        match self {
            Kernel::Gaussian(g) => KernelKind::Gaussian { cutoff: g.cutoff() },
            Kernel::WendlandC2(_) => KernelKind::WendlandC2,
            Kernel::CubicSpline(_) => KernelKind::CubicSpline,
        }
    }
}

impl SmoothingKernel for Kernel {
    #[inline(always)]
    fn h(&self) -> f64 {
        match self {
            Kernel::Gaussian(k) => k.h(),
            Kernel::WendlandC2(k) => k.h(),
            Kernel::CubicSpline(k) => k.h(),
        }
    }
    #[inline(always)]
    fn support(&self) -> f64 {
        match self {
            Kernel::Gaussian(k) => k.support(),
            Kernel::WendlandC2(k) => k.support(),
            Kernel::CubicSpline(k) => k.support(),
        }
    }
    #[inline(always)]
    fn w_f(&self, r2: f64) -> (f64, f64) {
        match self {
            Kernel::Gaussian(k) => k.w_f(r2),
            Kernel::WendlandC2(k) => k.w_f(r2),
            Kernel::CubicSpline(k) => k.w_f(r2),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn kernels(h: f64) -> Vec<(Kernel, f64)> {
        // (kernel, expected integral of W over its support in 2D)
        vec![
            (
                Kernel::new(KernelKind::Gaussian { cutoff: 2.0 }, h, 2),
                1.0 - (-4.0f64).exp(),
            ),
            (
                Kernel::new(KernelKind::Gaussian { cutoff: 3.0 }, h, 2),
                1.0 - (-9.0f64).exp(),
            ),
            (Kernel::new(KernelKind::WendlandC2, h, 2), 1.0),
            (Kernel::new(KernelKind::CubicSpline, h, 2), 1.0),
        ]
    }

    /// Integral of W over the plane, in polar coordinates (Simpson's rule, 20k intervals).
    #[test]
    fn integral_of_w_is_one_up_to_truncation() {
        let h = 0.37;
        for (k, expected) in kernels(h) {
            let n = 20_000;
            let rmax = k.support();
            let dr = rmax / n as f64;
            // stop just short of the support: a truncated kernel jumps to zero there
            let f = |r: f64| 2.0 * PI * r * k.w((r * (1.0 - 1e-13)).powi(2));
            let mut s = f(0.0) + f(rmax);
            for i in 1..n {
                s += f(i as f64 * dr) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            let integral = s * dr / 3.0;
            assert!(
                (integral - expected).abs() < 1e-10,
                "{k:?}: integral {integral}, expected {expected}"
            );
        }
    }

    /// Kernel sum over a square lattice: sum_j W_ij V_j with V_j = dx^2 (self term included).
    #[test]
    fn lattice_sum_is_close_to_one() {
        let dx = 0.1;
        for ratio in [1.3, 1.5] {
            for (k, expected) in kernels(ratio * dx) {
                let m = (k.support() / dx).ceil() as i64 + 1;
                let mut s = 0.0;
                for a in -m..=m {
                    for b in -m..=m {
                        let r2 = ((a * a + b * b) as f64) * dx * dx;
                        s += k.w(r2) * dx * dx;
                    }
                }
                eprintln!("{k:?} h/dx={ratio}: lattice sum {s}");
                // Compact kernels carry a known lattice-sum error of about 1% at h/dx = 1.3.
                assert!(
                    (s - expected).abs() < 1.5e-2,
                    "{k:?} h/dx={ratio}: sum {s}, expected {expected}"
                );
            }
        }
    }

    /// F(r) = -(1/r) dW/dr, checked against a central difference of W.
    #[test]
    fn gradient_is_the_derivative_of_w() {
        let h = 0.5;
        for (k, _) in kernels(h) {
            let n = 200;
            for i in 1..n {
                let r = k.support() * i as f64 / n as f64;
                let e = 1e-6 * h;
                let dwdr = (k.w((r + e) * (r + e)) - k.w((r - e) * (r - e))) / (2.0 * e);
                let f = k.w_f(r * r).1;
                let scale = k.w_f(0.0).1 * h;
                assert!(
                    (f * r + dwdr).abs() < 1e-6 * scale,
                    "{k:?} at r={r}: F r = {}, -dW/dr = {}",
                    f * r,
                    -dwdr
                );
            }
            assert!(k.w_f(0.0).1.is_finite() && k.w_f(0.0).1 > 0.0);
            assert_eq!(k.w_f(k.support().powi(2)), (0.0, 0.0));
        }
    }
}
