//! The kinematic viscosity an artificial-viscosity coefficient stands for.
//!
//! Monaghan's artificial viscosity with coefficient `alpha`, or the paper's viscous operator
//! with its factor `2 (d + 2)`, models a Laplacian with kinematic viscosity
//!
//! ```text
//! nu = alpha h c0 / (2 (d + 2))        (Monaghan 2005; 8 in 2D, 10 in 3D)
//! ```
//!
//! in `d` space dimensions. Scenes accept either `nu` or `alpha` for a scheme that takes the
//! other, the viscous time-step limit reads `nu`, and both go through this one relation.

/// `alpha h c0 / (2 (d + 2))`: the kinematic viscosity (m²/s) of coefficient `alpha` at
/// smoothing length `h` and sound speed `c0`, in `dim` dimensions.
///
/// ```
/// use sph_runtime::viscosity_alpha::{alpha_from_nu, nu_from_alpha};
/// assert_eq!(nu_from_alpha(0.02, 0.1, 40.0, 2), 0.02 * 0.1 * 40.0 / 8.0);
/// assert!((alpha_from_nu(nu_from_alpha(0.02, 0.1, 40.0, 3), 0.1, 40.0, 3) - 0.02).abs() < 1e-17);
/// ```
pub fn nu_from_alpha(alpha: f64, h: f64, c0: f64, dim: usize) -> f64 {
    alpha * h * c0 / laplacian_factor(dim)
}

/// The inverse of [`nu_from_alpha`]: `2 (d + 2) nu / (h c0)`.
pub fn alpha_from_nu(nu: f64, h: f64, c0: f64, dim: usize) -> f64 {
    laplacian_factor(dim) * nu / (h * c0)
}

/// `2 (d + 2)`.
fn laplacian_factor(dim: usize) -> f64 {
    2.0 * (dim as f64 + 2.0)
}
