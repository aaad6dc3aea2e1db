//! Time integrators, written as sequences of the simulation's primitive operations:
//!
//! - `kick(dt)`: `u += dt a` with the current acceleration (fluid);
//! - `advance_density(dt)`: `rho += dt d(rho)/dt` with the current density rate (fluid;
//!   walls too under DBC);
//! - `drift(dt)`: `x += dt u` (fluid), wrapped into periodic axes;
//! - `evaluate(set)`: bring the pair list up to date if particles moved, apply the equation of
//!   state and wall model, and compute the rates of `set`.
//!
//! | integrator | file | order | pair passes per step |
//! | --- | --- | --- | --- |
//! | explicit Euler | [`euler`] | 1 | 1 (fused) |
//! | kick-drift-kick with staggered density (symplectic) | [`kick_drift_kick`] | 2 | 2 (density, momentum) |

pub mod euler;
pub mod kick_drift_kick;

use crate::scheme::RateSet;

/// Which time integrator to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Integrator {
    /// `x += dt u_n; u += dt a_n; rho += dt drho_n`.
    Euler,
    /// Störmer–Verlet with `(x, rho)` as positions and `u` as momentum.
    #[default]
    KickDriftKick,
}

/// The operations an integrator composes (implemented by [`crate::simulation::Simulation`]).
pub trait Stepper {
    fn kick(&mut self, dt: f64);
    fn advance_density(&mut self, dt: f64);
    fn drift(&mut self, dt: f64);
    fn evaluate(&mut self, set: RateSet);
}

impl Integrator {
    /// Advances `s` by `dt`. On entry the rates of the current state are known (`All` for
    /// Euler, at least `Momentum` for kick-drift-kick); on exit likewise for the new state.
    pub fn advance<S: Stepper>(self, s: &mut S, dt: f64) {
        match self {
            Integrator::Euler => euler::step(s, dt),
            Integrator::KickDriftKick => kick_drift_kick::step(s, dt),
        }
    }
}
