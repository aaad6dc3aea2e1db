//! The source paper's WCSPH scheme (Müller 2024, "Matrix Based SPH Formulation", §1) as one
//! `sph_scheme!` block, with the errata of the README applied: the equation of state
//! `p = c0^2 (rho - rho0)`, the diffusion term in Molteni & Colagrossi's dimensionally
//! correct form `delta h c0 sum_j 2 (rho_j - rho_i) dx.gradW / |r|^2 V_j`, and both pair
//! denominators regularised by `eta^2 = 0.01 h^2`.
//!
//! Its effects, switched on per scene:
//!
//! | effect | term | parameter |
//! | --- | --- | --- |
//! | `continuity` (always) | `-rho_i sum_j (u_j - u_i).gradW_ij V_j` | |
//! | `diffusion` | Molteni–Colagrossi over all neighbours, walls included | `delta` |
//! | `diffusion_fluid` | the same over fluid neighbours only (alternative to `diffusion`) | `delta` |
//! | `pressure` (always) | `-1/rho_i sum_j (p_i + p_j) gradW_ij V_j` | (`c0`, `rho0` in the EOS) |
//! | `viscosity` | the paper's `nu rho0 / rho_i sum_j pi_ij gradW_ij V_j` | `nu` |
//! | `viscosity_morris` | Morris et al. (1997) (alternative to `viscosity`) | `nu` |
//! | `gravity` | the scene's body force | |
//!
//! This is the block checked against the hand-written references in [`crate::reference`]
//! (see the test suite's `generated_vs_reference` and `sph check`), one effect set at a time.

use sph_macros::sph_scheme;

sph_scheme! {
    /// The paper's scheme: continuity with optional Molteni–Colagrossi diffusion, pressure in
    /// the `(p_i + p_j)` form, the paper's or Morris's viscous term, and the body force.
    pub scheme Mueller2024 {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s, delta: 1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair pi_ij = 2 * (d + 2) * dot(ug_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        effect diffusion_fluid: d(rho)/dt += delta * h * c0 * sum_j(2 * fluid_j * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        effect viscosity: d(u)/dt += nu * rho0 / rho_i * sum_j(pi_ij * gradW_ij * V_j);
        effect viscosity_morris: d(u)/dt += nu / rho_i * sum_j((rho_i + rho_j) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * (ug_j - u_i) * V_j);
        effect gravity: d(u)/dt += body_force;
        d(x)/dt = u;
        limit viscous: nu;
        conserves: momentum;
        reproduces: constant(u) in continuity, viscosity, viscosity_morris;
        reproduces: constant(rho) in diffusion, diffusion_fluid;
        always: continuity, pressure;
        exclusive: diffusion, diffusion_fluid;
        exclusive: viscosity, viscosity_morris;
    }
}

library_scheme! {
    name: "mueller2024",
    summary: "Müller (2024) §1 with the errata fixed: Molteni–Colagrossi diffusion, the paper's or Morris's viscosity",
}
