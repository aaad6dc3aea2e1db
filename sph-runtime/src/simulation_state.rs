//! Everything a [`crate::Simulation`] needs to go on exactly as if it had never stopped: what
//! a checkpoint holds.
//!
//! A simulation's future depends on its particles (all columns, auxiliary ones included), the
//! rates of its last evaluation (kick-drift-kick opens each step with the momentum rates the
//! previous step closed with, whose viscous part saw the half-step velocities, so the rates
//! cannot be recomputed from the state), the time and step, the
//! wall accelerations of the moving walls, the surface classes the last shift saw, and the
//! monitor (its energy reference, open episodes, recorded reports and pending CFL note), with
//! the last good state it would fall back to. The time step has no memory (it is taken from
//! the limits at the current state). The pair list is a function of the positions (its rows
//! sorted, the same for every search kind), so it is rebuilt at the first evaluation after a
//! restore. (After shifting or the scheme's position corrections the list is brought up to
//! date at once, so between steps it is always the one of the current positions.)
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
