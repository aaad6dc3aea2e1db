//! Everything a [`crate::Simulation`] needs to go on exactly as if it had never stopped: what
//! a checkpoint holds.
//!
//! A simulation's future depends on its particles (all columns, auxiliary ones included), the
//! rates of its last evaluation (kick-drift-kick opens each step with the momentum rates the
//! previous step closed with, and the after-step shift moves the particles after that
//! evaluation, so the rates cannot be recomputed from the positions), the time and step, the
//! wall accelerations of the moving walls, the surface classes the last shift saw, and the
//! monitor (its energy reference, open episodes, recorded reports and pending CFL note), with
//! the last good state it would fall back to. The time step has no memory (it is taken from
//! the limits at the current state), nor has the default cell-list search: the pair list is
//! rebuilt from the positions at the first evaluation after a restore, which is what an
//! uninterrupted run does there too (every step's first evaluation follows a drift or a
//! shift). With a Verlet list the rebuilt list holds the same pairs within the kernel's
//! support, and the pairs of its skin contribute exact zeros.
//!
//! The configuration (scheme, walls, forces, integrator) is not part of the state: a restore
//! goes into a simulation built from the same scene, and [`crate::Simulation::restore`]
//! refuses a state whose particles are not that scene's (count and ids).

use crate::free_surface::SurfaceClass;
use crate::monitor::Monitor;
use crate::particles::Particles;
use crate::scheme::Rates;
use crate::vector::Vector;
use serde::{Deserialize, Serialize};

/// The state of a simulation between two steps (see the module docs).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SimulationState<const D: usize> {
    pub particles: Particles<D>,
    pub rates: Rates<D>,
    pub time: f64,
    pub step: u64,
    pub last_good: Particles<D>,
    pub last_good_step: u64,
    pub wall_acceleration: Vec<Vector<D>>,
    pub surface_classes: Vec<SurfaceClass>,
    pub monitor: Monitor<D>,
}
