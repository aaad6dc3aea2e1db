//! Runtime for SPH schemes: what generated and hand-written schemes run on.
//!
//! - [`particles`]: structure-of-arrays storage of fluid, wall and (later) halo particles;
//! - [`kernel`]: smoothing kernels `W` and `F = -(1/r) dW/dr`; [`kernel_cache`]: their values
//!   kept from a momentum pass for the density pass at the same positions;
//! - [`neighbours`]: pair lists (cell-list rebuild, the paper's incremental update, Verlet);
//!   [`reorder`]: the fluid particles renumbered in cell order every few steps;
//! - [`pair_pass`]: the executor that traverses the pair list;
//! - [`scheme`]: the trait every scheme implements;
//! - [`effects`]: the named effects of a scheme and the set a run switches on;
//! - [`plan_info`]: what a compiled scheme reports about the passes it runs;
//! - [`boundary`]: DBC and Adami et al. (2012) walls;
//! - [`integrator`], [`timestep`], [`body_force`]: time stepping;
//! - [`shifting`]: δ⁺-SPH particle shifting;
//! - [`monitor`]: run-time checks (NaN, density, domain, pair distance, energy, CFL) with
//!   reports naming step, particles and the rate term that drove them; [`energy`]: the
//!   fluid's mechanical energy;
//! - [`simulation`]: all of the above, one step at a time;
//! - [`output`]: ParaView (`.vtu`/`.pvd`) files;
//! - [`lattice`]: particle blocks and wall layers for building scenes;
//! - [`decomposition`]: ranks owning Morton ranges of cells, balanced by particle count, and
//!   each rank's halo (for runs over several processes); [`halo_traffic`]: what a halo
//!   exchange sends per step, from the plan's gathers; [`halo`]: what a simulation that is
//!   one rank asks of the others, [`halo_exchange`]: migration, halo copies and rebalancing
//!   over a [`transport`] (MPI, or threads of one process).

pub mod body_force;
pub mod boundary;
pub mod connectivity;
pub mod decomposition;
pub mod domain;
pub mod effects;
pub mod energy;
pub mod error;
pub mod force_field;
pub mod free_surface;
pub mod halo;
pub mod halo_exchange;
pub mod halo_traffic;
pub mod integrator;
pub mod kernel;
pub mod kernel_cache;
pub mod lattice;
pub mod linalg;
pub mod memory_use;
pub mod monitor;
pub mod neighbours;
pub mod output;
pub mod pair_pass;
pub mod particles;
pub mod plan_info;
pub mod profile;
pub mod reorder;
pub mod scheme;
pub mod shifting;
pub mod simulation;
pub mod simulation_state;
pub mod timestep;
pub mod transport;
pub mod vector;
pub mod viscosity_alpha;
pub mod wall_motion;

pub use domain::Domain;
pub use error::Error;
pub use particles::{Kind, Particle, Particles};
pub use profile::StepProfile;
pub use scheme::{
    AfterStepContext, Consistency, Contribution, FieldContext, FieldOrder, RateContext, RateSet,
    Rates, Scheme,
};
pub use simulation::{Simulation, SimulationConfig};
pub use simulation_state::SimulationState;
pub use vector::{Dim, Vector, Vector2};
