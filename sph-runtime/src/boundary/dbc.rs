//! Dynamic boundary condition (Crespo, Gómez-Gesteira & Dalrymple 2007), as in DualSPHysics.
//!
//! Wall particles obey the same continuity equation and equation of state as the fluid but do
//! not move with the fluid: `d(rho_w)/dt` comes from the scheme's rates, `p_w = p(rho_w)`,
//! and the viscous term sees the wall's own velocity, `ug_w = u_w` (0 unless the wall is a
//! moving one, [`crate::wall_motion`]).
//! The pressure that builds up as fluid approaches repels it.

use super::BoundaryContext;
use crate::pair_pass::for_each_particle;
use crate::particles::Particles;

/// Sets wall pressure from the equation of state and the wall's own velocity as its ghost
/// velocity.
pub fn apply<const D: usize>(particles: &mut Particles<D>, ctx: &BoundaryContext<'_, D>) {
    let walls = particles.walls();
    let (rho, u) = (&particles.rho, &particles.u);
    for_each_particle(
        ctx.exec,
        walls.clone(),
        &mut particles.p[walls.clone()],
        |w, p| {
            *p = ctx.scheme.pressure(rho[w]);
        },
    );
    particles.ug[walls.clone()].copy_from_slice(&u[walls]);
}
