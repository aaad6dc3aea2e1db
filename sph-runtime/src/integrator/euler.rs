//! Explicit (forward) Euler: every field advances with the rates of the start of the step.
//!
//! ```text
//! x_{n+1} = x_n + dt u_n,   u_{n+1} = u_n + dt a_n,   rho_{n+1} = rho_n + dt drho_n
//! ```
//! First order and not symplectic: for the acoustic coupling of `rho` and `u` its
//! amplification factor is `sqrt(1 + (omega dt)^2) > 1`, so it relies on viscosity and density
//! diffusion to stay stable. Kept as the simplest reference.

use super::Stepper;
use crate::scheme::RateSet;

/// One explicit Euler step.
pub fn step<S: Stepper>(s: &mut S, dt: f64) {
    s.drift(dt); // uses u_n
    s.kick(dt); // uses a_n
    s.advance_density(dt); // uses drho_n
    s.evaluate(RateSet::All);
}
