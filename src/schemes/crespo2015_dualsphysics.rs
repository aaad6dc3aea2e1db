//! DualSPHysics' default weakly-compressible scheme: Crespo et al. (2015), "DualSPHysics:
//! Open-source parallel CFD solver based on Smoothed Particle Hydrodynamics (SPH)", Comput.
//! Phys. Commun. 187:204–216, §2.
//!
//! - Wendland C2 kernel; Tait equation of state `p = B ((rho/rho0)^7 - 1)`, `B = c0^2 rho0 / 7`;
//! - continuity `drho_i/dt = sum_j m_j (u_i - u_j).gradW_ij`;
//! - pressure `-sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) gradW_ij` (momentum-conserving form);
//! - Monaghan (1992) artificial viscosity on approaching pairs only:
//!   `-sum_j m_j Pi_ij gradW_ij`, `Pi_ij = -alpha c0 mu_ij / rho_ij` when
//!   `(u_j - u_i).dx_ij < 0` (else 0), `mu_ij = h (u_j - u_i).dx_ij / (r^2 + eta^2)`,
//!   `rho_ij = (rho_i + rho_j)/2`, `eta^2 = 0.01 h^2`;
//! - Molteni & Colagrossi (2009) density diffusion `delta h c0 sum_j psi_ij.gradW_ij V_j`,
//!   `psi_ij = 2 (rho_j - rho_i) dx_ij / (r^2 + eta^2)` (DualSPHysics' "delta-SPH" option).

use sph_macros::sph_scheme;

sph_scheme! {
    /// DualSPHysics' default scheme (Crespo et al. 2015): the paper's block with the Tait
    /// equation of state, the `m_j` continuity, the `p/rho^2` pressure form and Monaghan's
    /// artificial viscosity on approaching pairs (diffusion and gravity are the paper's).
    pub scheme Crespo2015 extends mueller2024 {
        remove: nu, pi_ij, viscosity_morris, diffusion_fluid;
        param alpha: 1;
        pair mu_ij = h * dot(u_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
        p = c0 * c0 * rho0 / 7 * (pow(rho / rho0, 7) - 1);
        effect continuity: d(rho)/dt += sum_j(m_j * dot(u_i - u_j, gradW_ij));
        effect pressure: d(u)/dt += -sum_j(m_j * (p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j)) * gradW_ij);
        effect viscosity: d(u)/dt += alpha * c0 * sum_j(m_j * select(mu_ij < 0, mu_ij, 0) * 2 / (rho_i + rho_j) * gradW_ij);
        // Monaghan's (2005) equivalent kinematic viscosity of the artificial viscosity.
        limit viscous: alpha * h * c0 / (2 * (d + 2));
    }
}

library_scheme! {
    name: "crespo2015",
    summary: "DualSPHysics (Crespo et al. 2015): Tait EOS, Monaghan artificial viscosity, Molteni–Colagrossi diffusion",
}
