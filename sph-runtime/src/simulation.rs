//! A running simulation: particles, pair list, scheme, wall model, integrator and monitor.
//!
//! Each step:
//! 1. `dt` from the stability limits ([`crate::timestep`]) at the current state (a fixed `dt`
//!    above them is noted for the monitor's CFL check);
//! 2. the integrator's kicks, drifts and evaluations (pair list when particles moved, fields
//!    defined by pair sums, equation of state, wall model, rates);
//! 3. optional particle shifting (fluid only) with the current pair list, then the scheme's
//!    own position updates (`after_step` items); when either moved the particles, the pair
//!    list is brought up to date at once (with the Verlet search, the default, that is its
//!    displacement test and distance filter, not a search), so every evaluation sums the
//!    pairs of the positions it reads and between steps the list is that of the current
//!    positions ([`Simulation::pairs`]);
//! 4. every `monitor.every` steps, the run-time monitor ([`crate::monitor`]). A breach that
//!    stops the run is the step's error; the last state that passed is kept in
//!    [`Simulation::last_good`].

use crate::body_force::BodyForce;
use crate::boundary::{self, BoundaryContext, WallModel};
use crate::domain::Domain;
use crate::error::Error;
use crate::force_field::ForceField;
use crate::halo::{Copies, Field, Halo, Local};
use crate::integrator::{Integrator, Stepper};
use crate::kernel::{Kernel, SmoothingKernel};
use crate::monitor::{
    self, CflViolation, CheckInput, LimitInputs, Monitor, MonitorConfig, MonitorReport,
};
use crate::neighbours::{make_search, CellGrid, NeighbourSearch, PairList, SearchKind};
use crate::pair_pass::{for_each_particle, Execution};
use crate::particles::Particles;
use crate::profile::{StepProfile, Stopwatch};
use crate::reorder;
use crate::scheme::{AfterStepContext, FieldContext, RateContext, RateSet, Rates, Scheme};
use crate::shifting::{ShiftExchange, Shifting};
use crate::simulation_state::SimulationState;
use crate::timestep::{DtLimits, TimestepConfig};
use crate::wall_motion::MovingWalls;
use std::sync::Arc;

/// How a simulation runs (everything but the particles, domain and scheme).
#[derive(Clone, Debug)]
pub struct SimulationConfig<const D: usize> {
    pub integrator: Integrator,
    pub timestep: TimestepConfig,
    pub walls: WallModel,
    pub body_force: BodyForce<D>,
    pub shifting: Option<Shifting>,
    /// Initial particle spacing `dp` (used by shifting).
    pub spacing: f64,
    /// The run-time monitor's checks.
    pub monitor: MonitorConfig<D>,
    pub exec: Execution,
    pub search: SearchKind,
    /// Walls that move with a prescribed velocity (default none; see [`crate::wall_motion`]).
    pub moving_walls: MovingWalls<D>,
    /// Per wall particle: free-slip for the viscous terms (Adami's model; empty: all
    /// no-slip).
    pub free_slip: Vec<bool>,
    /// A force per unit mass that depends on position and time, added to the fluid's
    /// momentum rates (default none; see [`crate::force_field`]).
    pub force_field: Option<Arc<dyn ForceField<D>>>,
    /// The fluid particles are renumbered in cell order before every step whose number is a
    /// multiple of this (0: never; default 100; see [`crate::reorder`]).
    pub reorder_every: u64,
}

impl<const D: usize> SimulationConfig<D> {
    /// Defaults for particle spacing `spacing`: kick-drift-kick, Adami walls, no body force,
    /// no shifting, parallel passes, cell-list rebuild.
    pub fn new(spacing: f64) -> Self {
        Self {
            integrator: Integrator::default(),
            timestep: TimestepConfig::default(),
            walls: WallModel::default(),
            body_force: BodyForce::none(),
            shifting: None,
            spacing,
            monitor: MonitorConfig::default(),
            exec: Execution::default(),
            search: SearchKind::Rebuild,
            moving_walls: MovingWalls::none(),
            free_slip: Vec::new(),
            force_field: None,
            reorder_every: 100,
        }
    }
}

/// What one step did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepInfo {
    pub step: u64,
    pub time: f64,
    pub dt: f64,
    pub limits: DtLimits,
    pub pairs: usize,
}

/// A simulation in progress.
pub struct Simulation<const D: usize> {
    pub particles: Particles<D>,
    pub domain: Domain<D>,
    pub pairs: PairList,
    pub rates: Rates<D>,
    pub config: SimulationConfig<D>,
    scheme: Box<dyn Scheme<D>>,
    kernel: Kernel,
    search: Box<dyn NeighbourSearch<D>>,
    time: f64,
    step: u64,
    last_good: Particles<D>,
    last_good_step: u64,
    monitor: Monitor<D>,
    /// Particles moved since the pair list was last updated.
    pairs_stale: bool,
    /// The length of the step in progress (moving walls take their end-of-step velocity
    /// from it when they drift).
    pending_dt: f64,
    /// The step in progress has drifted the particles: rates evaluated now belong to its end,
    /// `time + pending_dt` (the body force and the force field are taken there).
    drifted: bool,
    /// The fluid particles' free-surface classes at the last shift (surface-aware
    /// shifting reads its neighbours' from here; empty before the first shift).
    surface_classes: Vec<crate::free_surface::SurfaceClass>,
    /// Where the steps' time went since the last [`Self::reset_profile`].
    profile: StepProfile,
    /// The pair passes of each rate set: what [`StepProfile::pair_evaluations`] counts.
    rate_passes: RatePasses,
    /// The other ranks, when this simulation is one rank of a run over several processes
    /// ([`Self::distribute`]).
    halo: Option<Box<dyn Halo<D>>>,
    /// The walls as one process numbers them, for a distributed simulation to give its local
    /// walls their slip condition and motion after each redistribution.
    global_walls: Option<GlobalWalls>,
    /// Over several ranks: every rank has its fluid's surface classes (after the first
    /// surface-aware shift, or from the state it was distributed with).
    classified: bool,
}

/// A shift's exchanges between its passes over a rank's halo.
struct HaloShiftExchange<'a, const D: usize>(&'a mut (dyn Halo<D> + 'static));

impl<const D: usize> ShiftExchange<D> for HaloShiftExchange<'_, D> {
    fn positions(&mut self, p: &mut Particles<D>) {
        self.0.copy_fields(p, &[Field::Position], Copies::Fluid);
    }

    fn fluid_values(&mut self, values: &mut [f64], width: usize) {
        self.0.copy_fluid_values(values, width);
    }
}

/// Per-wall settings in one process's numbering: the wall of id `first_id + k` is wall `k`.
struct GlobalWalls {
    first_id: u64,
    /// Per wall: free-slip (empty when every wall is no-slip).
    free_slip: Vec<bool>,
    /// Each moving group's range of walls.
    groups: Vec<std::ops::Range<usize>>,
}

impl<const D: usize> Simulation<D> {
    /// Sets up a simulation and evaluates the initial rates.
    pub fn new(
        particles: Particles<D>,
        domain: Domain<D>,
        scheme: Box<dyn Scheme<D>>,
        config: SimulationConfig<D>,
    ) -> Result<Self, Error> {
        let kernel = scheme.kernel();
        domain.check_radius(kernel.support())?;
        config.moving_walls.check(&particles)?;
        if let (Some(field), Some(_), Some(i)) = (
            &config.force_field,
            config.monitor.max_energy_growth,
            particles.fluid().next(),
        ) {
            if field.potential(&particles.x[i], 0.0).is_none() {
                return Err(Error::NoPotential);
            }
        }
        let mut particles = particles;
        let mut config = config;
        config.moving_walls.set_velocity(&mut particles, 0.0);
        let search = make_search(config.search, kernel.support(), config.exec);
        let rate_passes = RatePasses::of(scheme.as_ref());
        let mut sim = Self {
            profile: StepProfile::default(),
            rate_passes,
            last_good: particles.clone(),
            surface_classes: Vec::new(),
            last_good_step: 0,
            monitor: Monitor::new(),
            particles,
            domain,
            pairs: PairList::default(),
            rates: Rates::default(),
            config,
            scheme,
            kernel,
            search,
            time: 0.0,
            step: 0,
            pairs_stale: true,
            pending_dt: 0.0,
            drifted: false,
            halo: None,
            global_walls: None,
            classified: false,
        };
        sim.evaluate(RateSet::All);
        sim.monitor.maybe_set_energy_reference(
            &sim.config.monitor,
            &sim.particles,
            sim.scheme.as_ref(),
            &sim.config.body_force,
            &crate::energy::Potential {
                g: sim.config.body_force.g,
                field: sim.config.force_field.as_deref(),
                t: 0.0,
            },
            0,
            None,
            None,
        );
        Ok(sim)
    }

    /// Makes this simulation, as set up in one process with every particle, one rank of a
    /// run over several: it keeps the particles `halo` says this rank owns and the copies of
    /// its neighbours' it needs (see [`crate::halo`]), and from then on steps with the other
    /// ranks, each step equal bit for bit to the single-process run's (the module docs say
    /// why). Every rank calls it on the same state.
    ///
    /// Moving walls and per-wall slip conditions follow their particles from rank to rank
    /// (by global id); the energy-growth check sums the ranks' energies (see
    /// [`crate::monitor::energy_growth`]). Every setting is carried today: the `Result` is for one
    /// a halo cannot carry.
    pub fn distribute(mut self, halo: Box<dyn Halo<D>>) -> Result<Self, Error> {
        self.distribute_here(halo)?;
        Ok(self)
    }

    /// [`Self::distribute`] in place; `Err` leaves the simulation as it was.
    pub fn distribute_here(&mut self, halo: Box<dyn Halo<D>>) -> Result<(), Error> {
        let walls = self.particles.walls();
        self.global_walls = Some(GlobalWalls {
            first_id: self.particles.id.get(walls.start).copied().unwrap_or(0),
            free_slip: self.config.free_slip.clone(),
            groups: (self.config.moving_walls.groups.iter())
                .map(|g| g.walls.clone())
                .collect(),
        });
        self.halo = Some(halo);
        self.redistribute(true);
        Ok(())
    }

    /// The other ranks, when this simulation is one rank of several.
    pub fn halo(&self) -> Option<&dyn Halo<D>> {
        self.halo.as_deref()
    }

    /// Per stored particle: true for those this process owns (all but halo copies).
    pub fn owned(&self) -> Vec<bool> {
        match &self.halo {
            Some(h) => h.owned().to_vec(),
            None => vec![true; self.particles.len()],
        }
    }

    /// This rank's number and the number of ranks (`(0, 1)` in one process).
    pub fn rank(&self) -> (usize, usize) {
        self.halo.as_ref().map_or((0, 1), |h| (h.rank(), h.ranks()))
    }

    /// True on every rank when `flag` is true on any: a decision the ranks must take
    /// together (a checkpoint due by one rank's clock). Every rank must call it.
    pub fn any_rank(&mut self, flag: bool) -> bool {
        self.global_max(f64::from(u8::from(flag))) > 0.0
    }

    /// Rank 0's `value` on every rank (what the others pass is not used): a decision rank 0
    /// takes for all (an output due by its files' cursors). Every rank must call it.
    pub fn rank_zero_value(&mut self, value: f64) -> f64 {
        let mine = if self.rank().0 == 0 {
            value
        } else {
            f64::NEG_INFINITY
        };
        self.global_max(mine)
    }

    /// Every rank's `bytes` at rank 0, in rank order, and `None` on the other ranks (`[bytes]`
    /// in one process). Every rank must call it.
    pub fn gather_bytes(&mut self, bytes: &[u8]) -> Option<Vec<Vec<u8>>> {
        match self.halo.as_mut() {
            Some(halo) => halo.gather_bytes(bytes),
            None => Some(vec![bytes.to_vec()]),
        }
    }

    /// The state of the particles this rank owns (the whole [`Self::state`] in one process):
    /// what one rank's checkpoint holds, and what [`SimulationState::merge`] makes the
    /// single-process state of.
    pub fn owned_state(&self) -> SimulationState<D> {
        match &self.halo {
            Some(halo) => self.state().owned_rows(halo.owned()),
            None => self.state(),
        }
    }

    /// Brings the pair list up to date with the positions, if it is not (after a restore it
    /// is found at the next evaluation; a measure that reads it before that calls this).
    pub fn refresh_pairs(&mut self) {
        if self.pairs_stale {
            self.update_pairs();
        }
    }

    /// Migration and a new halo when the halo says they are due (or `force`); the pair list
    /// is then found afresh.
    fn redistribute(&mut self, force: bool) {
        let Some(halo) = self.halo.as_mut() else {
            return;
        };
        let changed = halo.redistribute(
            Local {
                particles: &mut self.particles,
                rates: &mut self.rates,
                surface: &mut self.surface_classes,
            },
            force,
        );
        if changed {
            self.localise_walls();
            self.search = make_search(self.config.search, self.kernel.support(), self.config.exec);
            self.pairs = PairList::default();
            self.update_pairs();
            if self.last_good_step == self.step {
                self.last_good.clone_from(&self.particles);
            }
        }
    }

    /// Gives the walls this rank holds (owned and copies, sorted by id) their slip condition
    /// and their moving group, and the moving ones their velocity and acceleration now
    /// (those of the end of the last step, from the same position and time).
    fn localise_walls(&mut self) {
        let Some(global) = &self.global_walls else {
            return;
        };
        let ids = &self.particles.id[self.particles.walls()];
        let local = |k: usize| ids.partition_point(|&id| id < global.first_id + k as u64);
        if !global.free_slip.is_empty() {
            self.config.free_slip = (ids.iter())
                .map(|&id| global.free_slip[(id - global.first_id) as usize])
                .collect();
        }
        let groups = self.config.moving_walls.groups.iter_mut();
        for (group, range) in groups.zip(&global.groups) {
            group.walls = local(range.start)..local(range.end);
        }
        if !self.config.moving_walls.is_empty() {
            self.config.moving_walls.acceleration.clear();
            let t = self.time;
            self.config
                .moving_walls
                .set_velocity(&mut self.particles, t);
        }
    }

    /// Copies the owners' `fields` over the halo copies (nothing in one process).
    fn copy_halo(&mut self, fields: &[Field], copies: Copies) {
        if let Some(halo) = self.halo.as_mut() {
            halo.copy_fields(&mut self.particles, fields, copies);
        }
    }

    /// The largest `value` over all ranks (`value` in one process).
    fn global_max(&mut self, value: f64) -> f64 {
        match self.halo.as_mut() {
            Some(halo) => halo.max(value),
            None => value,
        }
    }

    /// Simulated time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.step
    }

    /// The scheme.
    pub fn scheme(&self) -> &dyn Scheme<D> {
        self.scheme.as_ref()
    }

    /// The kernel.
    pub fn kernel(&self) -> &Kernel {
        &self.kernel
    }

    /// The free-surface field of the current state over the current pair list (see
    /// [`crate::free_surface`]), with the shifting's thresholds when it has them. Over several
    /// ranks every rank must call it (the classes are exchanged between its passes); the
    /// halo copies' values are not their owners'.
    pub fn free_surface(&mut self) -> crate::free_surface::SurfaceField<D> {
        let fs = (self.config.shifting)
            .and_then(|s| s.free_surface)
            .unwrap_or_default();
        let around = crate::pair_pass::Neighbourhood {
            pairs: &self.pairs,
            domain: &self.domain,
            kernel: &self.kernel,
            exec: self.config.exec,
        };
        let halo = &mut self.halo;
        fs.detect_exchanging(&self.particles, &around, &mut |classes| {
            if let Some(h) = halo.as_mut() {
                h.copy_classes(classes);
            }
        })
    }

    /// The last state that passed the monitor's checks (with `every = 1`, the state before
    /// the last step once a step fails; a state that only warned counts as passed).
    pub fn last_good(&self) -> &Particles<D> {
        &self.last_good
    }

    /// The step [`Self::last_good`] was taken at.
    pub fn last_good_step(&self) -> u64 {
        self.last_good_step
    }

    /// The state a checkpoint holds: with [`Self::restore`] into a simulation built from the
    /// same scene, the run goes on bit for bit as if it had not stopped (see
    /// [`crate::simulation_state`]).
    pub fn state(&self) -> SimulationState<D> {
        SimulationState {
            particles: self.particles.clone(),
            rates: self.rates.without_kernel_cache(),
            time: self.time,
            step: self.step,
            last_good: self.last_good.clone(),
            last_good_step: self.last_good_step,
            wall_acceleration: self.config.moving_walls.acceleration.clone(),
            surface_classes: self.surface_classes.clone(),
            monitor: self.monitor.clone(),
        }
    }

    /// Continues from `state` (taken by [`Self::state`] from a simulation of the same scene);
    /// `Err` says why the state is not this simulation's (particle count or ids), and leaves
    /// the simulation as it was.
    pub fn restore(&mut self, state: SimulationState<D>) -> Result<(), Error> {
        let (now, then) = (&self.particles, &state.particles);
        if then.len() != now.len() || then.n_fluid() != now.n_fluid() {
            return Err(Error::StateMismatch(format!(
                "the state holds {} particles ({} fluid) and the scene builds {} ({} fluid)",
                then.len(),
                then.n_fluid(),
                now.len(),
                now.n_fluid()
            )));
        }
        // The same particles, in any order within each range (a renumbered run's state).
        for (kind, range) in [("fluid", now.fluid()), ("wall", now.walls())] {
            let ids = |p: &Particles<D>| {
                let mut ids = p.id[range.clone()].to_vec();
                ids.sort_unstable();
                ids
            };
            let (a, b) = (ids(then), ids(now));
            if let Some(k) = (0..a.len()).find(|&k| a[k] != b[k]) {
                return Err(Error::StateMismatch(format!(
                    "the state's {kind} particles are not the scene's: the state has id {} \
                     where the scene has {} (ids in increasing order, entry {k})",
                    a[k], b[k]
                )));
            }
        }
        if state.wall_acceleration.len() != self.config.moving_walls.acceleration.len() {
            return Err(Error::StateMismatch(format!(
                "the state has {} moving wall particles and the scene {}",
                state.wall_acceleration.len(),
                self.config.moving_walls.acceleration.len()
            )));
        }
        self.particles = state.particles;
        self.rates = state.rates;
        self.time = state.time;
        self.step = state.step;
        self.last_good = state.last_good;
        self.last_good_step = state.last_good_step;
        self.config.moving_walls.acceleration = state.wall_acceleration;
        self.surface_classes = state.surface_classes;
        self.monitor = state.monitor;
        self.search = make_search(self.config.search, self.kernel.support(), self.config.exec);
        // The pair list the positions give (rows sorted, so the same for every search) is
        // the one the run had.
        self.pairs_stale = true;
        self.pairs = PairList::default();
        self.pending_dt = 0.0;
        self.drifted = false;
        Ok(())
    }

    /// The pair list of the last evaluation: between steps, the pairs within the kernel's
    /// support at the current positions (rows sorted, the same for every search).
    pub fn pairs(&self) -> &PairList {
        &self.pairs
    }

    /// The monitor's state: its reports (warnings, and the report that stopped the run).
    pub fn monitor(&self) -> &Monitor<D> {
        &self.monitor
    }

    /// What set the current limits: their inputs and the fastest and most accelerated fluid
    /// particles.
    pub fn limit_inputs(&self) -> LimitInputs {
        let p = &self.particles;
        let argmax = |f: &dyn Fn(usize) -> f64| {
            p.fluid()
                .map(|i| (i, f(i)))
                .fold(None, |best: Option<(usize, f64)>, (i, v)| match best {
                    Some((_, b)) if v <= b || v.is_nan() => best,
                    _ => Some((i, v)),
                })
        };
        let fastest = argmax(&|i| p.u[i].norm());
        let accel = argmax(&|i| self.rates.du.get(i).map_or(0.0, |a| a.norm()));
        LimitInputs {
            h: self.kernel.h(),
            c0: self.scheme.sound_speed(),
            nu: self.scheme.kinematic_viscosity(),
            max_speed: fastest.map_or(0.0, |f| f.1),
            max_accel: accel.map_or(0.0, |a| a.1),
            fastest: fastest.map(|f| f.0),
            most_accelerated: accel.map(|a| a.0),
        }
    }

    /// The fixed time step's violation of the current stability limit, if it has one (what a
    /// scene checks before it runs).
    pub fn fixed_dt_violation(&self) -> Option<CflViolation> {
        let dt = self.config.timestep.fixed?;
        let limits = self.dt_limits();
        monitor::cfl::exceeds(dt, &limits).then(|| self.cfl_violation(dt, limits))
    }

    fn cfl_violation(&self, dt: f64, limits: DtLimits) -> CflViolation {
        CflViolation {
            dt,
            limits,
            config: self.config.timestep,
            inputs: self.limit_inputs(),
            time: self.time,
            step: self.step + 1,
        }
    }

    /// The stability limits at the current state.
    pub fn dt_limits(&self) -> DtLimits {
        let (speed, accel) = self.top_speed_and_acceleration();
        self.limits_at(speed, accel)
    }

    /// The fluid's largest speed and acceleration (of this rank's particles).
    fn top_speed_and_acceleration(&self) -> (f64, f64) {
        let p = &self.particles;
        // The root of the largest square (the same bits as the largest root).
        let accel = self.rates.du[p.fluid()]
            .iter()
            .map(|a| a.norm_squared())
            .fold(0.0, f64::max)
            .sqrt();
        (p.max_speed(), accel)
    }

    /// The stability limits for a top speed and acceleration.
    fn limits_at(&self, max_speed: f64, max_accel: f64) -> DtLimits {
        self.config.timestep.limits(
            self.kernel.h(),
            self.scheme.sound_speed(),
            self.scheme.kinematic_viscosity(),
            max_speed,
            max_accel,
        )
    }

    /// [`Self::dt_limits`] with the top speed and acceleration of every rank.
    fn step_limits(&mut self) -> DtLimits {
        let (speed, accel) = self.top_speed_and_acceleration();
        let (speed, accel) = (self.global_max(speed), self.global_max(accel));
        self.limits_at(speed, accel)
    }

    /// Where the steps' wall time went since the simulation was set up or the profile last
    /// reset (`sph bench` prints it).
    pub fn profile(&self) -> &StepProfile {
        &self.profile
    }

    /// Starts the profile afresh.
    pub fn reset_profile(&mut self) {
        self.profile = StepProfile::default();
    }

    /// Takes one step; `Err` is the monitor's report when it stops the run.
    pub fn step(&mut self) -> Result<StepInfo, Box<MonitorReport>> {
        let whole = Stopwatch::start();
        let result = self.step_untimed();
        self.profile.steps += 1;
        whole.stop(&mut self.profile.total);
        result
    }

    fn step_untimed(&mut self) -> Result<StepInfo, Box<MonitorReport>> {
        self.redistribute(false);
        let every = self.config.reorder_every;
        #[allow(clippy::manual_is_multiple_of)] // `is_multiple_of` is newer than the MSRV (1.83)
        let due = every > 0 && self.step > 0 && self.step % every == 0;
        if due {
            let search = Stopwatch::start();
            self.reorder();
            search.stop(&mut self.profile.neighbours);
        }
        let limits = self.step_limits();
        let dt = self.config.timestep.dt(&limits);
        if self.config.monitor.cfl && monitor::cfl::exceeds(dt, &limits) {
            let v = self.cfl_violation(dt, limits);
            self.monitor.note_cfl(v);
        }
        let time = self.time;
        self.config
            .moving_walls
            .set_midpoint_velocity(&mut self.particles, time, dt);
        self.pending_dt = dt;
        self.config.integrator.advance(self, dt);
        let after = Stopwatch::start();
        if let Some(mut shifting) = self.config.shifting {
            if self.halo.is_some() && shifting.velocity_scale.is_none() {
                // The velocity scale is the fluid's top speed, that of every rank.
                let top = self.particles.max_speed();
                shifting.velocity_scale = Some(self.global_max(top));
            }
            // Whether this is the first surface-aware shift: a decision of all ranks (one
            // without fluid has its classes, none, from the start).
            let first =
                self.halo.is_some() && shifting.free_surface.is_some() && !self.classified && {
                    let mine = self.surface_classes.len() != self.particles.n_fluid();
                    self.any_rank(mine)
                };
            self.classified = self.halo.is_some() && shifting.free_surface.is_some();
            if let (Some(halo), true) = (self.halo.as_mut(), first) {
                // The classes a first shift starts from, the owners' on the halo copies.
                self.surface_classes = shifting.classify(
                    &self.particles,
                    &self.pairs,
                    &self.domain,
                    &self.kernel,
                    self.config.exec,
                );
                halo.copy_classes(&mut self.surface_classes);
            }
            let mut none = ();
            let mut over_ranks = self.halo.as_deref_mut().map(HaloShiftExchange);
            let exchange: &mut dyn ShiftExchange<D> = match over_ranks.as_mut() {
                Some(h) => h,
                None => &mut none,
            };
            shifting.apply(
                &mut self.particles,
                &self.pairs,
                &self.domain,
                &self.kernel,
                self.config.spacing,
                dt,
                self.config.exec,
                &mut self.surface_classes,
                exchange,
            );
            if let Some(halo) = self.halo.as_mut() {
                let moved: &[Field] = if shifting.correct_density {
                    &[Field::Position, Field::Density]
                } else {
                    &[Field::Position]
                };
                halo.copy_fields(&mut self.particles, moved, Copies::Fluid);
                halo.copy_classes(&mut self.surface_classes);
            }
        }
        let max_speed = if self.scheme.moves_after_step() {
            let local = self.particles.max_speed();
            self.global_max(local)
        } else {
            0.0
        };
        let surface = if self.scheme.reads_free_surface() {
            self.free_surface()
        } else {
            crate::free_surface::SurfaceField::empty()
        };
        self.scheme.after_step(&mut AfterStepContext {
            particles: &mut self.particles,
            pairs: &self.pairs,
            domain: &self.domain,
            exec: self.config.exec,
            dt,
            spacing: self.config.spacing,
            max_speed,
            surface: &surface,
        });
        if self.scheme.moves_after_step() {
            self.copy_halo(&[Field::Position], Copies::Fluid);
        }
        after.stop(&mut self.profile.after_step);
        // The corrections moved the particles after the pair list was made for them: bring
        // it up to date now, so that the next step's first evaluation (kick-drift-kick's
        // density rate, before its drift) sums the pairs of the positions it reads, and
        // between steps the list is always that of the current positions. With the Verlet
        // search (the default) this is the displacement test and the distance filter of its
        // candidates, not a new search.
        if self.config.shifting.is_some() || self.scheme.moves_after_step() {
            self.update_pairs();
        }
        self.time += dt;
        self.step += 1;
        self.pending_dt = 0.0;
        self.drifted = false;
        if self.config.monitor.due(self.step) {
            let monitor = Stopwatch::start();
            let checked = self.check();
            monitor.stop(&mut self.profile.monitor);
            checked?;
        }
        Ok(StepInfo {
            step: self.step,
            time: self.time,
            dt,
            limits,
            pairs: self.pairs.len(),
        })
    }

    /// Steps until `t_end` (the last step may overshoot by less than one `dt`), calling
    /// `on_step` after each.
    pub fn run_until(
        &mut self,
        t_end: f64,
        mut on_step: impl FnMut(&Self, &StepInfo),
    ) -> Result<(), Box<MonitorReport>> {
        while self.time < t_end {
            let info = self.step()?;
            on_step(self, &info);
        }
        Ok(())
    }

    /// Steps until `t_end`.
    pub fn run_to(&mut self, t_end: f64) -> Result<(), Box<MonitorReport>> {
        self.run_until(t_end, |_, _| {})
    }

    /// The fluid's mechanical energy now ([`crate::energy`]: kinetic, potential in the body
    /// force and the force field, elastic); `None` when the force field has no potential.
    pub fn energy(&self) -> Option<crate::energy::Energy> {
        let potential = crate::energy::Potential {
            g: self.config.body_force.at(self.time),
            field: self.config.force_field.as_deref(),
            t: self.time,
        };
        let known = self
            .particles
            .fluid()
            .next()
            .is_none_or(|i| potential.is_known(&self.particles.x[i]));
        known.then(|| {
            crate::energy::mechanical_energy(&self.particles, self.scheme.as_ref(), &potential)
        })
    }

    /// Runs the monitor's checks on the current state now; a state that passes becomes
    /// [`Self::last_good`].
    pub fn check(&mut self) -> Result<(), Box<MonitorReport>> {
        // Over several ranks the energy check sums the ranks' shares of the fluid's energy.
        let owned = self.halo.as_ref().map(|h| h.owned().to_vec());
        let energy = match (self.halo.as_mut(), &owned) {
            (Some(halo), Some(owned)) if self.config.monitor.max_energy_growth.is_some() => {
                let potential = crate::energy::Potential {
                    g: self.config.body_force.g,
                    field: self.config.force_field.as_deref(),
                    t: self.time,
                };
                let mine = crate::energy::mechanical_energy_of(
                    &self.particles,
                    self.scheme.as_ref(),
                    &potential,
                    Some(owned),
                );
                let all = halo.sum(&[mine.kinetic, mine.potential, mine.elastic]);
                Some(crate::energy::Energy {
                    kinetic: all[0],
                    potential: all[1],
                    elastic: all[2],
                })
            }
            _ => None,
        };
        let input = CheckInput {
            owned: owned.as_deref(),
            energy,
            ctx: RateContext {
                particles: &self.particles,
                pairs: &self.pairs,
                domain: &self.domain,
                body_force: self.config.body_force.at(self.time),
                wall_density_rates: self.config.walls.walls_evolve_density(),
                set: RateSet::All,
                exec: self.config.exec,
                spacing: self.config.spacing,
            },
            scheme: self.scheme.as_ref(),
            body_force: &self.config.body_force,
            force_field: self.config.force_field.as_deref(),
            spacing: self.config.spacing,
            step: self.step,
            time: self.time,
            last_good_step: self.last_good_step,
            closest_r2: (self.rates.min_r2.len() == self.particles.len())
                .then_some(self.rates.min_r2.as_slice()),
        };
        let checked = self.monitor.check(&self.config.monitor, &input);
        if let Some(halo) = self.halo.as_mut() {
            // Every rank stops when one does.
            let code = checked.as_ref().err().map(|r| r.check.index());
            if let (Some((rank, code)), Ok(())) = (halo.first(code), &checked) {
                let check = monitor::Check::ALL[code as usize];
                return Err(Box::new(MonitorReport::on_another_rank(
                    check,
                    rank,
                    self.step,
                    self.time,
                    self.last_good_step,
                )));
            }
        }
        checked?;
        self.last_good.copy_from(&self.particles, self.config.exec);
        self.last_good_step = self.step;
        Ok(())
    }

    /// `p = p(rho)` for fluid particles (nothing for a scheme that evolves `p`).
    fn equation_of_state(&mut self) {
        let scheme = self.scheme.as_ref();
        if scheme.evolves_pressure() {
            return;
        }
        let p = &mut self.particles;
        let (rho, nf) = (&p.rho, p.n_fluid());
        for_each_particle(self.config.exec, 0..nf, &mut p.p[..nf], |i, p_i| {
            *p_i = scheme.pressure(rho[i]);
        });
    }

    /// What this simulation holds in memory, by part ([`crate::memory_use`]).
    pub fn memory_use(&self) -> crate::memory_use::MemoryUse {
        use crate::memory_use::HeapBytes;
        let mut m = crate::memory_use::MemoryUse::default();
        m.push("particles", self.particles.heap_bytes(), false);
        m.push("last good copy", self.last_good.heap_bytes(), false);
        m.push("rates", self.rates.heap_bytes(), false);
        m.push("pair list", self.pairs.heap_bytes(), true);
        m.push(
            "kept kernel values",
            self.rates.kernel_cache.heap_bytes(),
            true,
        );
        self.search.memory_parts(&mut m);
        m
    }

    /// Renumbers the fluid particles in cell order ([`crate::reorder`]), with everything
    /// stored per particle; the pair list is then found afresh. Over several ranks every
    /// rank keys its particles and the forced redistribution sorts them.
    fn reorder(&mut self) {
        let grid = CellGrid::new(&self.domain, self.kernel.support());
        if self.halo.is_some() {
            let keys = reorder::cell_keys(&self.particles, &grid);
            let p = &mut self.particles;
            p.order.resize(p.len(), 0);
            p.order[..keys.len()].copy_from_slice(&keys);
            self.redistribute(true);
            return;
        }
        let (perm, keys) = reorder::cell_order(&self.particles, &grid);
        self.renumber_fluid(&perm, &keys);
    }

    /// Renumbers the fluid particles of this process: the new fluid particle `k` is the old
    /// `perm[k]`, with the storage-order key `keys[k]` ([`crate::particles`]: `keys` must not
    /// decrease, ties in increasing id), moving everything stored per particle with it; the
    /// pair list is found afresh at the next evaluation. The run renumbers in cell order on
    /// its own ([`SimulationConfig::reorder_every`]); `sph bench --shuffle` calls this to
    /// measure a state whose order a long run has scattered.
    ///
    /// # Panics
    /// On one rank of several (their order is the halo's to keep), and when `perm` is not
    /// a permutation of the fluid particles or `keys` is not sorted.
    pub fn renumber_fluid(&mut self, perm: &[usize], keys: &[u64]) {
        assert!(
            self.halo.is_none(),
            "one rank of several cannot renumber its own"
        );
        let p = &mut self.particles;
        let mut seen = vec![false; p.n_fluid()];
        assert!(
            perm.len() == p.n_fluid()
                && perm.iter().all(|&i| !std::mem::replace(&mut seen[i], true)),
            "not a permutation of the fluid particles"
        );
        assert!(
            (1..perm.len()).all(|k| (keys[k - 1], p.id[perm[k - 1]]) < (keys[k], p.id[perm[k]])),
            "keys out of order"
        );
        if reorder::is_identity(perm) {
            p.order.resize(p.len(), 0);
            p.order[..keys.len()].copy_from_slice(keys);
            if self.last_good.id == p.id {
                self.last_good.order.clone_from(&p.order);
            }
            return;
        }
        let last_good_too = self.last_good.id == p.id && self.last_good.n_fluid() == p.n_fluid();
        p.permute_fluid(perm, keys);
        if last_good_too {
            self.last_good.permute_fluid(perm, keys);
        }
        let r = &mut self.rates;
        reorder::permute(&mut r.drho, perm);
        reorder::permute(&mut r.du, perm);
        reorder::permute(&mut r.dp, perm);
        reorder::permute(&mut r.min_r2, perm);
        reorder::permute(&mut self.surface_classes, perm);
        self.monitor.renumber(&self.particles.index_of_ids());
        self.search.renumbered();
        self.pairs_stale = true;
        self.rates.kernel_cache.invalidate();
    }

    /// Brings the pair list up to date with the current positions.
    fn update_pairs(&mut self) {
        let search = Stopwatch::start();
        self.search
            .update(&self.particles.x, &self.domain, &mut self.pairs);
        // A halo copy's row would be cut at the halo's edge, and the owner's result is
        // copied over it after every pass anyway: it sums nothing.
        if let Some(halo) = &self.halo {
            self.pairs.keep_rows(halo.owned());
        }
        self.pairs_stale = false;
        // Kernel values kept from a momentum pass belong to the list before this one.
        self.rates.kernel_cache.invalidate();
        search.stop(&mut self.profile.neighbours);
        self.profile.searches += 1;
    }
}

impl<const D: usize> Stepper for Simulation<D> {
    // The particle-wise updates below run on the pair passes' execution: each particle's
    // value depends on its own alone, so the result is the same for any thread count.

    fn kick(&mut self, dt: f64) {
        let (p, exec, du) = (&mut self.particles, self.config.exec, &self.rates.du);
        let nf = p.n_fluid();
        for_each_particle(exec, 0..nf, &mut p.u[..nf], |i, u| *u += du[i] * dt);
    }

    fn advance_density(&mut self, dt: f64) {
        let (p, exec, rates) = (&mut self.particles, self.config.exec, &self.rates);
        let nf = p.n_fluid();
        let step = |field: &mut [f64], rate: &[f64], rows: std::ops::Range<usize>| {
            for_each_particle(exec, rows, field, |i, f| *f += rate[i] * dt);
        };
        step(&mut p.rho[..nf], &rates.drho, 0..nf);
        if self.scheme.evolves_pressure() {
            step(&mut p.p[..nf], &rates.dp, 0..nf);
        }
        if self.config.walls.walls_evolve_density() {
            let walls = p.walls();
            step(&mut p.rho[walls.clone()], &rates.drho, walls);
        }
    }

    fn drift(&mut self, dt: f64) {
        let (p, exec, domain) = (&mut self.particles, self.config.exec, &self.domain);
        let nf = p.n_fluid();
        let u = &p.u;
        for_each_particle(exec, 0..nf, &mut p.x[..nf], |i, x| {
            *x += u[i] * dt;
            domain.wrap(x);
        });
        if !self.config.moving_walls.is_empty() {
            self.config.moving_walls.drift(p, &self.domain, dt);
            // A drift ends the step (kick-drift-kick and Euler drift once): the walls take
            // their velocity and acceleration at the step's end.
            let end = self.time + self.pending_dt;
            self.config.moving_walls.set_velocity(p, end);
        }
        self.pairs_stale = true;
        self.drifted = true;
    }

    fn evaluate(&mut self, set: RateSet) {
        if self.pairs_stale {
            self.update_pairs();
        }
        // Rates taken after the step's drift belong to its end (kick-drift-kick's closing
        // momentum evaluation, Euler's evaluation); before it, to its start.
        let t = if self.drifted {
            self.time + self.pending_dt
        } else {
            self.time
        };
        let body_force = self.config.body_force.at(t);
        if set.momentum() {
            // Fields defined by sums, pressure and wall values only enter the momentum rates;
            // positions have not moved since they were last computed when only the density
            // rate is asked for.
            let fields = Stopwatch::start();
            let mut fctx = FieldContext {
                particles: &mut self.particles,
                pairs: &self.pairs,
                domain: &self.domain,
                exec: self.config.exec,
            };
            self.scheme.update_fields(&mut fctx);
            if self.rate_passes.fields {
                self.copy_halo(&[Field::Density, Field::Aux], Copies::All);
            }
            self.equation_of_state();
            fields.stop(&mut self.profile.fields);
            let walls = Stopwatch::start();
            let ctx = BoundaryContext {
                pairs: &self.pairs,
                domain: &self.domain,
                kernel: &self.kernel,
                scheme: self.scheme.as_ref(),
                body_force,
                wall_acceleration: &self.config.moving_walls.acceleration,
                free_slip: &self.config.free_slip,
                exec: self.config.exec,
            };
            boundary::apply(self.config.walls, &mut self.particles, &ctx);
            self.copy_halo(
                &[Field::Density, Field::Pressure, Field::GhostVelocity],
                Copies::Walls,
            );
            walls.stop(&mut self.profile.walls);
        }
        self.rates.reset(self.particles.len(), set);
        // Kick-drift-kick's momentum pass closes a step at the positions the next step's
        // density pass opens with: it keeps its kernel values for it (`kernel_cache`),
        // unless a shift will move the particles in between.
        self.rates.kernel_cache.keep = set == RateSet::Momentum
            && self.config.integrator == Integrator::KickDriftKick
            && self.config.shifting.is_none()
            && !self.scheme.moves_after_step();
        let ctx = RateContext {
            particles: &self.particles,
            pairs: &self.pairs,
            domain: &self.domain,
            body_force,
            wall_density_rates: self.config.walls.walls_evolve_density(),
            set,
            exec: self.config.exec,
            spacing: self.config.spacing,
        };
        let rates = Stopwatch::start();
        self.scheme.rates(&ctx, &mut self.rates);
        if let Some(halo) = self.halo.as_mut() {
            halo.copy_rates(&mut self.rates, set);
        }
        rates.stop(&mut self.profile.rates);
        self.profile.pair_evaluations += self.rate_passes.of_set(set) * self.pairs.len() as u64;
        if let (Some(field), true) = (&self.config.force_field, set.momentum()) {
            let p = &self.particles;
            for i in p.fluid() {
                self.rates.du[i] += field.force(&p.x[i], t);
            }
        }
    }
}

/// The pair passes one [`Scheme::rates`] call runs for each rate set, from the scheme's plan:
/// its density passes for [`RateSet::Density`], its momentum passes for
/// [`RateSet::Momentum`], both for [`RateSet::All`]. The passes of fields defined by sums run
/// in `update_fields` (timed as fields) and the after-step passes after the step, so neither
/// is counted here. A scheme without a plan counts one pass per call.
#[derive(Clone, Copy, Debug)]
struct RatePasses {
    density: u64,
    momentum: u64,
    /// `update_fields` may define fields by sums (a plan with field passes, or no plan).
    fields: bool,
}

impl RatePasses {
    fn of<const D: usize>(scheme: &dyn Scheme<D>) -> Self {
        let Some(plan) = scheme.plan() else {
            return RatePasses {
                density: 1,
                momentum: 1,
                fields: true,
            };
        };
        let count = |kind: &str| plan.passes.iter().filter(|p| p.kind == kind).count() as u64;
        RatePasses {
            density: count("density"),
            momentum: count("momentum"),
            fields: plan.passes.iter().any(|p| p.kind.starts_with("field")),
        }
    }

    fn of_set(self, set: RateSet) -> u64 {
        match set {
            RateSet::All => self.density + self.momentum,
            RateSet::Density => self.density,
            RateSet::Momentum => self.momentum,
        }
    }
}
