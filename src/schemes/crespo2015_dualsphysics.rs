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
    /// DualSPHysics-style WCSPH: Tait EOS, Monaghan artificial viscosity on approaching pairs,
    /// Molteni–Colagrossi diffusion.
    pub scheme Crespo2015 {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, alpha: 1, delta: 1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair mu_ij = h * dot(u_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
        p = c0 * c0 * rho0 / 7 * (pow(rho / rho0, 7) - 1);
        effect continuity: d(rho)/dt += sum_j(m_j * dot(u_i - u_j, gradW_ij));
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        effect pressure: d(u)/dt += -sum_j(m_j * (p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j)) * gradW_ij);
        effect viscosity: d(u)/dt += alpha * c0 * sum_j(m_j * select(mu_ij < 0, mu_ij, 0) * 2 / (rho_i + rho_j) * gradW_ij);
        effect gravity: d(u)/dt += body_force;
        d(x)/dt = u;
        // Monaghan's (2005) equivalent kinematic viscosity of the artificial viscosity.
        limit viscous: alpha * h * c0 / (2 * (dim + 2));
        conserves: momentum;
        reproduces: constant(u) in continuity, viscosity;
        reproduces: constant(rho) in diffusion;
        always: continuity, pressure;
    }
}
