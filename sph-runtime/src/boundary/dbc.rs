//! Dynamic boundary condition (Crespo, Gómez-Gesteira & Dalrymple 2007), as in DualSPHysics.
//!
//! Wall particles obey the same continuity equation and equation of state as the fluid but do
//! not move with the fluid: `d(rho_w)/dt` comes from the scheme's rates, `p_w = p(rho_w)`,
//! and the viscous term sees the wall's own velocity, `ug_w = u_w` (0 unless the wall is a
//! moving one, [`crate::wall_motion`]).
//! The pressure that builds up as fluid approaches repels it.

use super::BoundaryContext;
use crate::particles::Particles;

/// Sets wall pressure from the equation of state and a zero ghost velocity.
pub fn apply<const D: usize>(particles: &mut Particles<D>, ctx: &BoundaryContext<'_, D>) {
    for w in particles.walls() {
        particles.p[w] = ctx.scheme.pressure(particles.rho[w]);
        particles.ug[w] = particles.u[w];
    }
}
