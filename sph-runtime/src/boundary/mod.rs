//! Wall boundary models for fixed wall particles laid in layers.
//!
//! | model | file | wall density | wall pressure | velocity seen by the viscous term |
//! | --- | --- | --- | --- | --- |
//! | DBC (DualSPHysics' dynamic boundary) | [`dbc`] | continuity equation | equation of state | 0 |
//! | Adami, Hu & Adams (2012) | [`adami2012`] | inverse EOS of the extrapolated pressure | extrapolated from fluid | minus the kernel-averaged fluid velocity |
//!
//! Wall particles are at rest (`u = 0`) unless they are moving walls
//! ([`crate::wall_motion`]), whose velocity `u_w` and acceleration `a_w` both models take in.
//! The field `ug` holds the velocity a neighbour sees in the viscous term; both models write
//! it for walls and copy `u` into it for fluid particles, unless the scheme does not read it
//! ([`Scheme::reads_ghost_velocity`]).

pub mod adami2012;
pub mod dbc;

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::PairList;
use crate::pair_pass::Execution;
use crate::particles::Particles;
use crate::scheme::Scheme;
use crate::vector::Vector;

/// Which wall model a simulation uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum WallModel {
    /// Density by continuity, velocity zero (Crespo et al. 2007, DualSPHysics' DBC).
    Dbc,
    /// Extrapolated pressure and no-slip ghost velocity (Adami et al. 2012).
    #[default]
    Adami2012,
}

impl WallModel {
    /// True when wall particles evolve density by the continuity equation.
    pub fn walls_evolve_density(self) -> bool {
        matches!(self, WallModel::Dbc)
    }
}

/// What a boundary model needs to update the wall particles.
pub struct BoundaryContext<'a, const D: usize> {
    pub pairs: &'a PairList,
    pub domain: &'a Domain<D>,
    pub kernel: &'a Kernel,
    pub scheme: &'a dyn Scheme<D>,
    pub body_force: Vector<D>,
    /// `a_w` per wall particle (indexed from the first wall); empty when no wall moves.
    pub wall_acceleration: &'a [Vector<D>],
    /// Per wall particle (indexed from the first wall): true where the wall is free-slip for
    /// the viscous terms (Adami's model only); empty when every wall is no-slip.
    pub free_slip: &'a [bool],
    pub exec: Execution,
}

/// Updates wall pressure, density and ghost velocity for `model`.
pub fn apply<const D: usize>(
    model: WallModel,
    particles: &mut Particles<D>,
    ctx: &BoundaryContext<'_, D>,
) {
    let nf = particles.n_fluid();
    if ctx.scheme.reads_ghost_velocity() {
        let (uf, ug) = (&particles.u[..nf], &mut particles.ug[..nf]);
        ug.copy_from_slice(uf);
    }
    match model {
        WallModel::Dbc => dbc::apply(particles, ctx),
        WallModel::Adami2012 => adami2012::apply(particles, ctx),
    }
}
