//! The source paper's scheme exactly as printed in §1 of Müller (2024), "Matrix Based SPH
//! Formulation": Gaussian kernel, and the density diffusion term
//!
//! ```text
//! drho_i/dt += c0 sum_j (rho_j - rho_i) dx_ij.gradW_ij / |dx_ij|^2 V_j
//! ```
//!
//! which has units of density / (length · time): a length is missing (see the README's errata). The
//! printed formula is only meaningful in the unit of length it was written in, so this block
//! states that length as a parameter `ell` (metres) and writes `c0 ell sum_j ...`: `ell = 1 m`
//! is the formula in SI units, `ell = dx` the formula with lengths measured in particle
//! spacings. It equals Molteni & Colagrossi's term (the corrected form in
//! [`super::Mueller2024`]) with `delta = ell / (2 h)`: with `ell = dx` and `h = 1.3 dx`,
//! `delta = 0.38` (the corrected scheme uses 0.1); with `ell = 1 m` and the dam break's
//! `h = 0.0016 m`, `delta = 310` and the run is stopped within a few steps
//! (the test suite's `stability_guard`).
//!
//! Everything else is [`super::Mueller2024`]'s (the block `extends mueller2024`), which is
//! what the paper prints: `p = c0^2 (rho - rho0)`, the `(p_i + p_j)` pressure
//! term, the paper's viscous term `nu rho0 / rho_i sum_j pi_ij gradW_ij V_j` with
//! `pi_ij = 8 (u_j - u_i).dx_ij / |dx_ij|^2`. Both denominators carry the regulariser
//! `eta^2 = 0.01 h^2` (the printed ones divide by zero for coincident particles); the kernel is
//! the paper's Gaussian cut off at 2h, the radius its bins of size 2h imply.

use sph_macros::sph_scheme;

sph_scheme! {
    /// The paper's §1 scheme as printed (Gaussian kernel, printed diffusion in the unit of
    /// length `ell`).
    pub scheme Mueller2024AsPrinted extends mueller2024 {
        kernel: gaussian(2);
        remove: diffusion_fluid, viscosity_morris, delta;
        param ell: m;
        effect diffusion: d(rho)/dt += c0 * ell * sum_j((rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
    }
}

library_scheme! {
    name: "mueller2024_printed",
    summary: "Müller (2024) §1 as printed: Gaussian kernel, the printed diffusion term in a unit of length `ell`",
}
