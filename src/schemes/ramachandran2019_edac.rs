//! Entropically damped artificial compressibility (EDAC): Ramachandran & Puri (2019),
//! "Entropically damped artificial compressibility for SPH", Computers & Fluids 179:579–594,
//! the scheme for flows with a free surface (§3; the pressure equation is Clausen's (2013)).
//!
//! The pressure is evolved by its own equation instead of an equation of state:
//!
//! ```text
//! dp_i/dt = -rho c0^2 div u + nu_e lap p
//!         = rho_i c0^2 sum_j m_j / rho_j (u_i - u_j).gradW_ij
//!           + nu_e sum_j (V_i^2 + V_j^2) / m_i  rho~_ij (p_j - p_i) dx_ij.gradW_ij / (r^2 + eta^2)
//! ```
//!
//! with `nu_e = edac_alpha h c0 / (2 (d + 2))`, the paper's `alpha h c / 8` in 2D (Monaghan's
//! relation between an artificial-viscosity `alpha` and a kinematic viscosity, written for
//! `d` dimensions; `edac_alpha = 0.5` in the paper for every Reynolds number tried), `rho~_ij = 2 rho_i rho_j / (rho_i + rho_j)` (the harmonic mean of
//! `eta_i = rho_i nu_e`) and `eta^2 = 0.01 h^2`. The pressure force is the inter-particle
//! averaged form of Adami et al. (2013), which conserves momentum pairwise:
//!
//! ```text
//! du_i/dt = -1/m_i sum_j (V_i^2 + V_j^2) p~_ij gradW_ij,   p~_ij = (rho_j p_i + rho_i p_j) / (rho_i + rho_j)
//! ```
//!
//! The density only gives the volumes `V = m / rho`; it follows the continuity equation of
//! [`super::Mueller2024`] (the paper also allows summation). Viscosity: the paper's or
//! Morris's operator, as in `mueller2024`. The block has no equation of state: the compiler
//! uses the acoustic relation `p = c0^2 (rho - rho0)` only for initial and wall states.

use sph_macros::sph_scheme;

sph_scheme! {
    /// EDAC (Ramachandran & Puri 2019): the paper's block with the pressure evolved with
    /// entropic damping instead of an equation of state (`remove: p` drops the field with its
    /// equation; it comes back evolved), and EDAC's pressure gradient. Continuity, viscosity
    /// and gravity are the paper's.
    pub scheme Ramachandran2019 extends mueller2024 {
        remove: p, delta, diffusion, diffusion_fluid;
        param edac_alpha: 1;
        field p: Pa;
        effect compressibility: d(p)/dt += rho_i * c0 * c0 * sum_j(m_j / rho_j * dot(u_i - u_j, gradW_ij));
        effect damping: d(p)/dt += edac_alpha * h * c0 / (2 * (d + 2)) * sum_j((V_i * V_i + V_j * V_j) / m_i * 2 * rho_i * rho_j / (rho_i + rho_j) * (p_j - p_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h));
        effect pressure: d(u)/dt += -1 / m_i * sum_j((V_i * V_i + V_j * V_j) * (rho_j * p_i + rho_i * p_j) / (rho_i + rho_j) * gradW_ij);
        always: compressibility;
        reproduces: constant(u) in continuity, compressibility, viscosity, viscosity_morris;
        reproduces: constant(p) in damping;
    }
}

library_scheme! {
    name: "edac",
    summary: "EDAC (Ramachandran & Puri 2019): pressure evolved with entropic damping, no equation of state",
}
