//! Kick-drift-kick (Störmer–Verlet) with the density drifted like a position.
//!
//! WCSPH couples density and velocity like the position and momentum of an oscillator:
//! `d(rho)/dt = D(x, u)` (continuity), `d(u)/dt = F(x, rho)` (pressure). A leapfrog that kicks
//! `rho` and `u` together from the same rates is forward Euler for that oscillator and grows
//! every acoustic mode by `sqrt(1 + (omega dt)^2)` per step — at the CFL limit a free surface
//! blows up within a few hundred steps. Treating `(x, rho)` as positions and `u` as momentum
//! gives the symplectic Störmer–Verlet scheme, stable for `omega dt < 2`:
//!
//! ```text
//! u_{n+1/2}  = u_n + dt/2 F(x_n, rho_n)
//! rho_{n+1}  = rho_n + dt D(x_n, u_{n+1/2})        (density pass, current pair list)
//! x_{n+1}    = x_n + dt u_{n+1/2}
//! u_{n+1}    = u_{n+1/2} + dt/2 F(x_{n+1}, rho_{n+1})   (momentum pass, updated pair list)
//! ```
//!
//! Two pair passes per step (density, then momentum), one neighbour update. `F` at the end of
//! a step is reused at the start of the next. The viscous part of `F` sees `u_{n+1/2}`. The
//! density pass runs at the positions of the momentum pass before it, so it reads the kernel
//! values that pass kept ([`crate::kernel_cache`]) instead of evaluating the kernel again.

use super::Stepper;
use crate::scheme::RateSet;

/// One kick-drift-kick step.
pub fn step<S: Stepper>(s: &mut S, dt: f64) {
    s.kick(0.5 * dt);
    s.evaluate(RateSet::Density);
    s.advance_density(dt);
    s.drift(dt);
    s.evaluate(RateSet::Momentum);
    s.kick(0.5 * dt);
}
