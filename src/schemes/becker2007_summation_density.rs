//! The paper's scheme with the density by summation instead of the continuity equation, with
//! the free-surface clamp of Becker & Teschner (2007), "Weakly compressible SPH for free
//! surface flows", SCA 2007, §4 (the clamp SPlisHSPlasH's WCSPH also uses):
//!
//! ```text
//! rho_i = max(rho_floor, m_i W(0) + sum_j m_j W_ij)
//! ```
//!
//! A particle at a free surface has half its kernel support empty, so the sum gives it
//! 0.5–0.7 rho0 and the equation of state a large tension that pulls the surface apart.
//! Clamping at `rho_floor = rho0` makes surface pressures zero (never negative); in flows
//! without a free surface (`rho_floor = 0`) the sum is used as it is, negative pressures
//! included. The sum runs over all neighbours, wall particles too (their masses complete the
//! support at a wall). Momentum as in [`super::Mueller2024`]: the `(p_i + p_j)` pressure
//! term, the paper's or Morris's viscous term, the body force; linear equation of state
//! `p = c0^2 (rho - rho0)`. There is no density rate: a step's density pass does nothing.

use sph_macros::sph_scheme;

sph_scheme! {
    /// The paper's scheme with the density summed over neighbours (clamped below at
    /// `rho_floor`, Becker & Teschner 2007).
    pub scheme Becker2007 extends mueller2024 {
        remove: continuity, diffusion, diffusion_fluid, delta;
        param rho_floor: kg/m^3;
        rho = max(rho_floor, m_i * W0 + sum_j(m_j * W_ij));
    }
}

library_scheme! {
    name: "becker2007",
    summary: "the paper's scheme with the density by summation, clamped below at `rho_floor` (Becker & Teschner 2007)",
}
