//! Density diffusion with the hydrostatic density subtracted: Fourtakas et al. (2019), "Local
//! uniform stencil (LUST) boundary condition for arbitrary 3-D boundaries in parallel
//! smoothed particle hydrodynamics (SPH) models", Computers & Fluids 190:346–361, §2.2.
//!
//! Molteni–Colagrossi's term diffuses the density towards uniform, which under gravity pulls
//! it away from the hydrostatic profile: near the bottom the one-sided stencil lets the
//! pressure drift. Fourtakas et al. diffuse only the dynamic part `rho^T = rho - rho^H`:
//!
//! ```text
//! drho_i/dt += delta h c0 sum_j 2 (rho^T_j - rho^T_i) dx_ij.gradW_ij / (r^2 + eta^2) V_j
//! rho^H_j - rho^H_i = rho0 (g . dx_ij) / c0^2
//! ```
//!
//! (the hydrostatic density difference of the linear equation of state, which is also the
//! first-order term of Fourtakas' Tait form). The rest is the paper's scheme
//! ([`super::Mueller2024`]).

use sph_macros::sph_scheme;

sph_scheme! {
    /// The paper's scheme with Fourtakas et al.'s (2019) hydrostatic-corrected diffusion.
    pub scheme Fourtakas2019 extends mueller2024 {
        remove: diffusion_fluid, viscosity_morris;
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i - rho0 * dot(body_force, dx_ij) / (c0 * c0)) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
    }
}

library_scheme! {
    name: "fourtakas2019",
    summary: "the paper's scheme with Fourtakas et al. (2019) diffusion (hydrostatic density subtracted)",
}
