//! The paper's scheme with δ⁺-SPH particle shifting written in the language: Sun, Colagrossi,
//! Marrone & Zhang (2017), "The δplus-SPH model: simple procedures for a further improvement
//! of the SPH scheme", Comput. Methods Appl. Mech. Engrg. 315:25–49, with Lind et al.'s (2012)
//! anti-clumping factor.
//!
//! After each step every fluid particle moves by
//!
//! ```text
//! dr_i = -4 h U dt grad C_i,   grad C_i = sum_j [1 + 0.2 (W_ij / W(dp))^4] gradW_ij V_j
//! ```
//!
//! capped at 0.2 dp (`U` is the largest fluid speed after the step, `dp` the particle
//! spacing): the same update as the runtime's `[shifting]` table
//! ([`sph_runtime::shifting`]), here an effect of the block, `after_step x += ...`, planned
//! as a pair pass of its own that runs once after the step.
//!
//! `shifting_surface` (exclusive with `shifting`) is the same shift made to respect a free
//! surface, as Sun et al. 2017 and the runtime's surface-aware `[shifting]` do: with `c_i`
//! the particle's class (`surface_i`: 0 interior, 1 near the surface, 2 on it) and `n_i`
//! its outward normal (`normal_i`), both from the runtime's one detection
//! ([`sph_runtime::free_surface`], run before the pass when the effect is on),
//!
//! ```text
//! dr_i <- 0                        on the surface,
//! dr_i <- dr_i - n_i (n_i . dr_i)  near it,
//! ```
//!
//! then the same cap. The test suite's `after_step` checks that each equals the runtime's
//! shifting it writes (blind, and surface-aware over a first step, where the two classify
//! alike). Everything else is [`super::Mueller2024`]'s paper scheme.

use sph_macros::sph_scheme;

sph_scheme! {
    /// The paper's scheme with δ⁺ shifting as an `after_step` effect.
    pub scheme Sun2017 extends mueller2024 {
        remove: diffusion_fluid;
        effect shifting: after_step x += -4 * h * u_max * dt * sum_j((1 + 0.2 * pow(W_ij / W_dp, 4)) * gradW_ij * V_j) * min(1, 0.2 * dp / (4 * h * u_max * dt * norm(sum_j((1 + 0.2 * pow(W_ij / W_dp, 4)) * gradW_ij * V_j))));
        // The same shift made to respect the free surface: none on it (`surface_i` = 2),
        // only its tangential part near it (1), the full shift inside (0).
        effect shifting_surface: after_step x += select(surface_i > 1.5, 0, 1) * (-4 * h * u_max * dt * sum_j((1 + 0.2 * pow(W_ij / W_dp, 4)) * gradW_ij * V_j) - select(surface_i > 0.5, 1, 0) * normal_i * dot(normal_i, -4 * h * u_max * dt * sum_j((1 + 0.2 * pow(W_ij / W_dp, 4)) * gradW_ij * V_j))) * min(1, 0.2 * dp / norm(-4 * h * u_max * dt * sum_j((1 + 0.2 * pow(W_ij / W_dp, 4)) * gradW_ij * V_j) - select(surface_i > 0.5, 1, 0) * normal_i * dot(normal_i, -4 * h * u_max * dt * sum_j((1 + 0.2 * pow(W_ij / W_dp, 4)) * gradW_ij * V_j))));
        exclusive: shifting, shifting_surface;
    }
}

library_scheme! {
    name: "sun2017",
    summary: "the paper's scheme with δ⁺-SPH shifting (Sun et al. 2017) written as an `after_step` effect",
}
