//! The paper's scheme with Monaghan's (2000) artificial stress against the tensile
//! instability: J. J. Monaghan, "SPH without a tensile instability", J. Comput. Phys.
//! 159:290–311 (and Gray, Monaghan & Swift 2001 for fluids).
//!
//! Under tension (`p < 0`) the pressure term pulls neighbours together and pairs them into
//! clumps. The artificial stress adds a repulsion that is negligible at one particle
//! spacing and grows as a pair closes in:
//!
//! ```text
//! du_i/dt += -1/rho_i sum_j eps (R_i + R_j) (W_ij / W(dp))^n gradW_ij V_j,
//! R_i = max(-p_i, 0),     eps = 0.2,  n = 4
//! ```
//!
//! written in the paper's pressure form (`(p_i + p_j)/rho_i`), so `R` has the unit of a
//! pressure; with `R_i = 0` wherever the pressure is positive the term is off in compression.
//! `eps` and `n` are Monaghan's values. The rest is [`super::Mueller2024`]'s paper scheme
//! (without the fluid-only diffusion variant, to keep the effect sets at twelve).

use sph_macros::sph_scheme;

sph_scheme! {
    /// The paper's scheme with Monaghan's (2000) artificial stress as the effect `artificial_stress`.
    pub scheme Monaghan2000 extends mueller2024 {
        remove: diffusion_fluid;
        effect artificial_stress: d(u)/dt += -0.2 / rho_i * sum_j((max(-p_i, 0) + max(-p_j, 0)) * pow(W_ij / W_dp, 4) * gradW_ij * V_j);
    }
}

library_scheme! {
    name: "monaghan2000",
    summary: "the paper's scheme with Monaghan's (2000) artificial stress against the tensile instability (effect artificial_stress)",
}
