//! δ-SPH: density diffusion with the renormalised density gradient, Antuono, Colagrossi,
//! Marrone & Molteni (2010), "Free-surface flows solved by means of SPH schemes with numerical
//! diffusive terms", Comput. Phys. Commun. 181:532–549 (and Antuono et al. 2012, CPC
//! 183:2570, §2, for the renormalised gradient).
//!
//! Molteni–Colagrossi's diffusion `2 (rho_j - rho_i) dx.gradW / r^2` is a Laplacian only where
//! the density is uniform: under gravity it also diffuses the hydrostatic gradient, and near
//! a free surface the truncated kernel makes it one-sided. Antuono et al. subtract the linear
//! part of the density field, estimated with the renormalised gradient:
//!
//! ```text
//! L_i = [ sum_j gradW_ij (x_j - x_i)^T V_j ]^-1                 (D x D, inverted per particle)
//! <grad rho>_i = L_i sum_j (rho_j - rho_i) gradW_ij V_j          (first pass, stored per particle)
//! drho_i/dt += delta h c0 sum_j psi_ij . gradW_ij V_j,
//! psi_ij = 2 [(rho_j - rho_i) - (<grad rho>_i + <grad rho>_j) . dx_ij / 2] dx_ij / (r^2 + eta^2)
//!          (<grad rho>_j = <grad rho>_i for a wall particle j)
//! ```
//!
//! `L_i` falls back to the identity where the matrix is singular (too few neighbours, see
//! [`sph_runtime::linalg::inverse_or_identity`]). The gradient is an auxiliary field computed
//! in a field pass after each pair-list update; the diffusion in the density pass reads it at
//! both ends of a fluid pair. For a wall neighbour it takes the fluid particle's own gradient
//! at both ends (`fluid_j` selects): a wall particle's gradient comes from wall densities the
//! wall model extrapolated, truncated in the deep layers, and using it let the density at the
//! floor of the hydrostatic tank creep up (p RMS 4.6% at t sqrt(g/H) = 20 against 0.70% with
//! the fluid's gradient, `sph run hydrostatic_tank --scheme antuono2010`). Everything else is
//! [`super::Mueller2024`]'s paper scheme.

use sph_macros::sph_scheme;

sph_scheme! {
    /// The paper's scheme with Antuono et al.'s δ-SPH diffusion (renormalised gradient).
    pub scheme Antuono2010 extends mueller2024 {
        remove: diffusion_fluid;
        field grad_rho: vec kg/m^4;
        grad_rho = inverse(sum_j(outer(gradW_ij, dx_ij) * V_j)) * sum_j((rho_j - rho_i) * gradW_ij * V_j);
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i - 0.5 * dot(grad_rho_i + fluid_j * grad_rho_j + (1 - fluid_j) * grad_rho_i, dx_ij)) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        // What the renormalised correction is for: no diffusion of a linear (hydrostatic) density.
        reproduces: linear(rho) in diffusion;
    }
}

library_scheme! {
    name: "antuono2010",
    summary: "δ-SPH (Antuono et al. 2010): diffusion with the renormalised density gradient",
}
