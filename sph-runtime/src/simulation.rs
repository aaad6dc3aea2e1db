//! A running simulation: particles, pair list, scheme, wall model, integrator and guard.
//!
//! Each step:
//! 1. `dt` from the stability limits ([`crate::timestep`]) at the current state;
//! 2. the integrator's kicks, drifts and evaluations (pair list when particles moved, fields
//!    defined by pair sums, equation of state, wall model, rates);
//! 3. optional particle shifting (fluid only) with the current pair list, then the scheme's
//!    own position updates (`after_step` items);
//! 4. the guard. On a violation the step is reported and the state before it is kept in
//!    [`Simulation::last_good`].

use crate::body_force::BodyForce;
use crate::boundary::{self, BoundaryContext, WallModel};
use crate::domain::Domain;
use crate::guard::{Guard, GuardReport};
use crate::integrator::{Integrator, Stepper};
use crate::kernel::{Kernel, SmoothingKernel};
use crate::neighbours::{make_search, NeighbourSearch, PairList, SearchKind};
use crate::pair_pass::Execution;
use crate::particles::Particles;
use crate::scheme::{AfterStepContext, FieldContext, RateContext, RateSet, Rates, Scheme};
use crate::shifting::Shifting;
use crate::timestep::{DtLimits, TimestepConfig};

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
    pub guard: Guard,
    pub exec: Execution,
    pub search: SearchKind,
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
            guard: Guard::default(),
            exec: Execution::default(),
            search: SearchKind::Rebuild,
        }
    }
}

/// A simulation that cannot be set up (e.g. a periodic box shorter than two kernel radii).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct SetupError(pub String);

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
    /// Particles moved since the pair list was last updated.
    pairs_stale: bool,
}

impl<const D: usize> Simulation<D> {
    /// Sets up a simulation and evaluates the initial rates.
    pub fn new(
        particles: Particles<D>,
        domain: Domain<D>,
        scheme: Box<dyn Scheme<D>>,
        config: SimulationConfig<D>,
    ) -> Result<Self, SetupError> {
        let kernel = scheme.kernel();
        domain.check_radius(kernel.support()).map_err(SetupError)?;
        let search = make_search(config.search, kernel.support());
        let mut sim = Self {
            last_good: particles.clone(),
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
        };
        sim.evaluate(RateSet::All);
        Ok(sim)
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

    /// The state before the last step (the last state that passed the guard once a step fails).
    pub fn last_good(&self) -> &Particles<D> {
        &self.last_good
    }

    /// The stability limits at the current state.
    pub fn dt_limits(&self) -> DtLimits {
        let p = &self.particles;
        let max_accel = p
            .fluid()
            .map(|i| self.rates.du[i].norm())
            .fold(0.0, f64::max);
        self.config.timestep.limits(
            self.kernel.h(),
            self.scheme.sound_speed(),
            self.scheme.kinematic_viscosity(),
            p.max_speed(),
            max_accel,
        )
    }

    /// Takes one step.
    pub fn step(&mut self) -> Result<StepInfo, Box<GuardReport>> {
        let limits = self.dt_limits();
        let dt = self.config.timestep.dt(&limits);
        self.last_good.clone_from(&self.particles);
        self.config.integrator.advance(self, dt);
        if let Some(shifting) = self.config.shifting {
            shifting.apply(
                &mut self.particles,
                &self.pairs,
                &self.domain,
                &self.kernel,
                self.config.spacing,
                dt,
                self.config.exec,
            );
        }
        let u_max = self.particles.max_speed();
        self.scheme.after_step(&mut AfterStepContext {
            particles: &mut self.particles,
            pairs: &self.pairs,
            domain: &self.domain,
            exec: self.config.exec,
            dt,
            spacing: self.config.spacing,
            u_max,
        });
        self.time += dt;
        self.step += 1;
        self.config
            .guard
            .check(&self.particles, self.scheme.rho0(), self.step, self.time)?;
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
    ) -> Result<(), Box<GuardReport>> {
        while self.time < t_end {
            let info = self.step()?;
            on_step(self, &info);
        }
        Ok(())
    }

    /// Steps until `t_end`.
    pub fn run_to(&mut self, t_end: f64) -> Result<(), Box<GuardReport>> {
        self.run_until(t_end, |_, _| {})
    }

    /// `p = p(rho)` for fluid particles (nothing for a scheme that evolves `p`).
    fn equation_of_state(&mut self) {
        let scheme = self.scheme.as_ref();
        if scheme.evolves_pressure() {
            return;
        }
        let p = &mut self.particles;
        for i in p.fluid() {
            p.p[i] = scheme.pressure(p.rho[i]);
        }
    }
}

impl<const D: usize> Stepper for Simulation<D> {
    fn kick(&mut self, dt: f64) {
        let p = &mut self.particles;
        for i in p.fluid() {
            p.u[i] += self.rates.du[i] * dt;
        }
    }

    fn advance_density(&mut self, dt: f64) {
        let p = &mut self.particles;
        for i in p.fluid() {
            p.rho[i] += self.rates.drho[i] * dt;
        }
        if self.scheme.evolves_pressure() {
            for i in p.fluid() {
                p.p[i] += self.rates.dp[i] * dt;
            }
        }
        if self.config.walls.walls_evolve_density() {
            for w in p.walls() {
                p.rho[w] += self.rates.drho[w] * dt;
            }
        }
    }

    fn drift(&mut self, dt: f64) {
        let p = &mut self.particles;
        for i in p.fluid() {
            let u = p.u[i];
            p.x[i] += u * dt;
            self.domain.wrap(&mut p.x[i]);
        }
        self.pairs_stale = true;
    }

    fn evaluate(&mut self, set: RateSet) {
        if self.pairs_stale {
            self.search
                .update(&self.particles.x, &self.domain, &mut self.pairs);
            self.pairs_stale = false;
        }
        let body_force = self.config.body_force.at(self.time);
        if set.momentum() {
            // Fields defined by sums, pressure and wall values only enter the momentum rates;
            // positions have not moved since they were last computed when only the density
            // rate is asked for.
            let mut fctx = FieldContext {
                particles: &mut self.particles,
                pairs: &self.pairs,
                domain: &self.domain,
                exec: self.config.exec,
            };
            self.scheme.update_fields(&mut fctx);
            self.equation_of_state();
            let ctx = BoundaryContext {
                pairs: &self.pairs,
                domain: &self.domain,
                kernel: &self.kernel,
                scheme: self.scheme.as_ref(),
                body_force,
                exec: self.config.exec,
            };
            boundary::apply(self.config.walls, &mut self.particles, &ctx);
        }
        self.rates.reset(self.particles.len(), set);
        let ctx = RateContext {
            particles: &self.particles,
            pairs: &self.pairs,
            domain: &self.domain,
            body_force,
            wall_density_rates: self.config.walls.walls_evolve_density(),
            set,
            exec: self.config.exec,
        };
        self.scheme.rates(&ctx, &mut self.rates);
    }
}
