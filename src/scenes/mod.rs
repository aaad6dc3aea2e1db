//! Scenes: a TOML file (see [`spec`]) turned into a ready-to-run simulation and the scene's
//! own measure (surge front, pressure error, ...).
//!
//! | scene | file | effects (besides continuity and pressure) | measure |
//! | --- | --- | --- | --- |
//! | dam break (square column) | bodies (`scenes/dam_break.toml`) | diffusion, viscosity, gravity; walls | [`surge_front`]: surge front vs Martin & Moyce (1952) |
//! | hydrostatic tank | bodies (`scenes/hydrostatic_tank.toml`) | diffusion, viscosity, gravity (ramped); walls | [`centre_line_pressure`]: centre-line pressure vs `rho g (H - y)` |
//! | Taylor–Green vortex | bodies (`scenes/taylor_green.toml`) | diffusion, viscosity; periodic box, shifting | [`taylor_green`]: velocity vs the analytic decay |
//! | Poiseuille channel | bodies (`scenes/poiseuille.toml`) | viscosity_morris, gravity (the driving force); walls, periodic x | [`poiseuille_profile`]: profile vs the series solution |
//!
//! Every scene is built from bodies ([`bodies`]) and names its measures in `[[measures]]`
//! ([`measures`]).
//! Which effects a scene switches on, and the checks on them, are in [`effects`].

pub mod bodies;
pub mod builtin;
pub mod centre_line_pressure;
pub mod components;
pub mod effects;
pub mod error_norms;
pub mod force_field;
pub mod load;
pub mod measures;
pub mod particle_files;
pub mod poiseuille_profile;
pub mod probes;
pub mod shapes;
pub mod size_limit;
pub mod source_map;
pub mod spec;
pub mod surge_front;
pub mod taylor_green;
pub mod variant;

use crate::reference::{LoopReference, MatrixReference, PaperWcsph};
use crate::schemes::find_scheme;
use effects::Physics;
use spec::*;
use sph_runtime::body_force::BodyForce;
use sph_runtime::boundary::WallModel;
use sph_runtime::integrator::Integrator;
use sph_runtime::kernel::{Kernel, KernelChoice, SmoothingKernel};
use sph_runtime::monitor::{Action, DomainCheck, MonitorConfig};
use sph_runtime::neighbours::SearchKind;
use sph_runtime::pair_pass::Execution;
use sph_runtime::shifting::Shifting;
use sph_runtime::timestep::TimestepConfig;
use sph_runtime::{Domain, Particles, Scheme, Simulation, SimulationConfig};

/// A problem with a scene's values, naming the key (dotted path, e.g. `fluid.c0`);
/// [`load::locate_scene_error`] finds the key's line and column in the file.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("key `{key}`: {message}")]
pub struct SceneError {
    pub key: String,
    pub message: String,
    /// For a string value (an expression): the byte offset of the problem inside it.
    pub offset: Option<usize>,
}

impl SceneError {
    pub fn new(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            message: message.into(),
            offset: None,
        }
    }

    /// The same error, pointing `offset` bytes into the key's string value.
    pub fn at_offset(mut self, offset: usize) -> Self {
        self.offset = Some(offset);
        self
    }
}

/// A scene's own measurements, written as extra columns of `diagnostics.csv`.
pub trait SceneMeasure<const D: usize = 2>: Send {
    /// The measure as `Any`, so callers can reach its concrete type (see [`Scene::measure_as`]).
    fn as_any(&self) -> &dyn std::any::Any;
    /// Column names.
    fn names(&self) -> Vec<String>;
    /// Values at the simulation's current state, one per name.
    fn values(&self, sim: &Simulation<D>) -> Vec<f64>;
    /// The panels of `diagnostics.png`: which columns of `diagnostics.csv` to draw against
    /// which, and what they should follow.
    fn panels(&self) -> Vec<Panel> {
        Vec::new()
    }
}

/// One panel of `diagnostics.png`: the column `y` of `diagnostics.csv` against the column
/// `x`, each with its axis label, beside the reference the scene compares it with.
pub struct Panel {
    pub title: String,
    /// `(column, axis label)`.
    pub x: (String, String),
    pub y: (String, String),
    pub reference: Option<Reference>,
    /// Draw `y` on a log axis.
    pub log_y: bool,
}

/// What a panel's measured curve is compared with.
pub enum Reference {
    /// Measured points (drawn as markers), e.g. an experiment's.
    Points {
        label: String,
        points: Vec<(f64, f64)>,
    },
    /// An exact solution `y(x)` (drawn as a line).
    Curve {
        label: String,
        y: Box<dyn Fn(f64) -> f64>,
    },
}

/// Particles and box made by a geometry.
pub struct Layout<const D: usize = 2> {
    pub particles: Particles<D>,
    pub domain: Domain<D>,
}

/// A scene ready to run, in `D` dimensions (the scene's `dimension`).
pub struct Scene<const D: usize = 2> {
    pub spec: SceneSpec,
    /// Particle spacing.
    pub dx: f64,
    pub sim: Simulation<D>,
    pub measure: Box<dyn SceneMeasure<D>>,
    /// The scene's `[[probes]]`, written to `probes.csv`.
    pub probes: probes::Probes<D>,
    /// Each body's particle count.
    pub bodies: Vec<bodies::BodyCount>,
    /// What the scene's checks found that does not stop it (an unused parameter, ...).
    pub warnings: Vec<SceneError>,
}

impl<const D: usize> Scene<D> {
    /// The scene's measure as its concrete type, e.g. `scene.measure_as::<CentreLinePressure>()`.
    pub fn measure_as<T: 'static>(&self) -> Option<&T> {
        self.measure.as_any().downcast_ref()
    }
}

fn positive(key: &str, v: f64) -> Result<f64, SceneError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(SceneError::new(
            key,
            format!("must be a positive number, got {v}"),
        ))
    }
}

impl SceneSpec {
    /// The built-in scene `name` (see [`builtin::builtin_names`]), parsed.
    pub fn builtin(name: &str) -> Result<SceneSpec, SceneError> {
        let text = builtin::builtin(name).ok_or_else(|| {
            SceneError::new(
                "scene",
                format!(
                    "no built-in scene `{name}` (built-in: {})",
                    builtin::builtin_names().join(", ")
                ),
            )
        })?;
        load::parse_scene(text, &format!("builtin:{name}"))
            .map_err(|e| SceneError::new("scene", e.to_string()))
    }

    /// The scene's reference length: what `discretisation.resolution` particles span.
    pub fn reference_length(&self) -> f64 {
        self.geometry.reference_length
    }

    /// Whether the scene can have a free surface: its domain is not periodic both ways.
    pub fn has_free_surface(&self) -> bool {
        (self.geometry.domain.as_ref()).is_none_or(|d| {
            (d.periodic.as_ref()).is_none_or(|periodic| periodic.iter().any(|&p| !p))
        })
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        self.reference_length() / self.discretisation.resolution as f64
    }

    /// The scene's dimension, checked: 2 or 3.
    pub fn dimension(&self) -> Result<usize, SceneError> {
        match self.dimension {
            2 | 3 => Ok(self.dimension),
            d => Err(SceneError::new(
                "dimension",
                format!("must be 2 or 3, got {d}"),
            )),
        }
    }

    /// The kernel the scene asks for, at `h = h_over_dx dx`, normalised in the scene's
    /// dimension (each value it is made of checked: a kernel needs a positive, finite `h`).
    pub fn kernel(&self) -> Result<Kernel, SceneError> {
        let dim = self.dimension()?;
        positive("geometry.reference_length", self.geometry.reference_length)?;
        let d = &self.discretisation;
        if d.resolution == 0 {
            return Err(SceneError::new(
                "discretisation.resolution",
                "must be at least 1",
            ));
        }
        let h = positive("discretisation.h_over_dx", d.h_over_dx)? * self.dx();
        let def = crate::kernels::by_name(&d.kernel).ok_or_else(|| {
            SceneError::new(
                "discretisation.kernel",
                format!(
                    "unknown kernel `{}`; the library has {}",
                    d.kernel,
                    crate::kernels::names().join(", ")
                ),
            )
        })?;
        let choice = match (def.support_param, d.cutoff) {
            (_, None) => KernelChoice::of(def),
            (Some(_), Some(c)) => {
                KernelChoice::with_support(def, positive("discretisation.cutoff", c)?)
                    .map_err(|e| SceneError::new("discretisation.cutoff", e.to_string()))?
            }
            (None, Some(_)) => {
                return Err(SceneError::new(
                    "discretisation.cutoff",
                    format!(
                        "`{}` has a fixed support ({} h) and takes no cut-off",
                        def.name, def.support
                    ),
                ))
            }
        };
        if def.sigma[dim - 1] <= 0.0 {
            return Err(SceneError::new(
                "discretisation.kernel",
                format!("the kernel `{}` is not normalised in {dim}D", def.name),
            ));
        }
        // A pair is kept while |dx_ij| < R = support h: with R <= dx, no particle of the
        // lattice has a neighbour and every sum is empty.
        if choice.support * d.h_over_dx <= 1.0 {
            return Err(SceneError::new(
                "discretisation.h_over_dx",
                format!(
                    "gives no neighbours: `{}` reaches {} h = {} dx, not beyond the particle spacing (h_over_dx must be more than {})",
                    choice.label(),
                    choice.support,
                    choice.support * d.h_over_dx,
                    1.0 / choice.support
                ),
            ));
        }
        Ok(Kernel::new(choice, h, dim))
    }

    /// The scene's effects and parameters, checked (see [`effects`]).
    pub fn physics(&self) -> Result<Physics, SceneError> {
        let kernel = self.kernel()?;
        positive("fluid.rho0", self.fluid.rho0)?;
        positive("fluid.c0", self.fluid.c0)?;
        effects::resolve(self, kernel.h())
    }

    /// The paper's scheme with the scene's terms, as the hand-written references take it.
    pub fn scheme_params(&self) -> Result<PaperWcsph, SceneError> {
        self.params_for(&self.physics()?)
    }

    fn params_for(&self, physics: &Physics) -> Result<PaperWcsph, SceneError> {
        let kernel = self.kernel()?;
        Ok(PaperWcsph::from_effects(
            kernel,
            self.fluid.rho0,
            self.fluid.c0,
            &|name| physics.is_on(name),
            physics.value("delta"),
            // A scheme with an artificial viscosity `alpha` (and no `nu`) has the kinematic
            // viscosity alpha h c0 / (2 (d + 2)) (Monaghan 2005), which the scenes' measures use.
            match (physics.values.get("nu"), physics.values.get("alpha")) {
                (None, Some(alpha)) => sph_runtime::viscosity_alpha::nu_from_alpha(
                    *alpha,
                    kernel.h(),
                    self.fluid.c0,
                    self.dimension,
                ),
                _ => physics.value("nu"),
            },
        ))
    }

    /// The simulation settings in `D` dimensions.
    pub fn config<const D: usize>(&self) -> Result<SimulationConfig<D>, SceneError> {
        self.config_for(&self.physics()?)
    }

    fn config_for<const D: usize>(
        &self,
        physics: &Physics,
    ) -> Result<SimulationConfig<D>, SceneError> {
        let dx = self.dx();
        let mut c = SimulationConfig::new(dx);
        let i = &self.integrator;
        c.integrator = match i.kind {
            IntegratorName::Euler => Integrator::Euler,
            IntegratorName::KickDriftKick => Integrator::KickDriftKick,
        };
        c.timestep = TimestepConfig {
            cfl: positive("integrator.cfl", i.cfl)?,
            force: positive("integrator.force", i.force)?,
            viscous: positive("integrator.viscous", i.viscous)?,
            fixed: i
                .fixed_dt
                .map(|dt| positive("integrator.fixed_dt", dt))
                .transpose()?,
            max_dt: None,
        };
        c.walls = match self.walls.as_ref().map(|w| w.model).unwrap_or_default() {
            WallModelName::Adami => WallModel::Adami2012,
            WallModelName::Dbc => WallModel::Dbc,
        };
        if self.fluid.gravity_ramp < 0.0 || !self.fluid.gravity_ramp.is_finite() {
            return Err(SceneError::new(
                "fluid.gravity_ramp",
                "must be zero or positive",
            ));
        }
        let g = match &self.fluid.gravity {
            Some(g) => components::vector::<D>("fluid.gravity", g)?,
            None => sph_runtime::Vector::<D>::zeros(),
        };
        if !g.iter().all(|v| v.is_finite()) {
            return Err(SceneError::new(
                "fluid.gravity",
                format!("must be a vector of finite numbers, got {:?}", g.as_slice()),
            ));
        }
        c.body_force = BodyForce {
            g,
            ramp_time: self.fluid.gravity_ramp,
        };
        let applied = physics
            .table
            .effects
            .iter()
            .enumerate()
            .any(|(k, e)| effects::applies_body_force(e) && physics.set.contains(k));
        if !applied {
            c.body_force = BodyForce::none();
        }
        if let Some(s) = &self.shifting {
            positive("shifting.beta", s.beta)?;
            if let Some(u) = s.velocity_scale {
                positive("shifting.velocity_scale", u)?;
            }
            if !(s.anti_clumping_r.is_finite() && s.anti_clumping_r >= 0.0) {
                return Err(SceneError::new(
                    "shifting.anti_clumping_r",
                    format!(
                        "must be zero or a positive number (Lind's R, default 0.2), got {}",
                        s.anti_clumping_r
                    ),
                ));
            }
            if !(1..=16).contains(&s.anti_clumping_n) {
                return Err(SceneError::new(
                    "shifting.anti_clumping_n",
                    format!(
                        "must be a whole number from 1 to 16 (Lind's n, default 4), got {}",
                        s.anti_clumping_n
                    ),
                ));
            }
            if !(s.wall_reach.is_finite() && s.wall_reach >= 0.0) {
                return Err(SceneError::new(
                    "shifting.wall_reach",
                    format!(
                        "must be zero (off) or a positive number of particle spacings, got {}",
                        s.wall_reach
                    ),
                ));
            }
        }
        c.shifting = self.shifting.as_ref().map(|s| Shifting {
            beta: s.beta,
            anti_clumping: s.anti_clumping,
            anti_clumping_r: s.anti_clumping_r,
            anti_clumping_n: s.anti_clumping_n,
            velocity_scale: s.velocity_scale,
            free_surface: s
                .free_surface
                .unwrap_or(self.has_free_surface())
                .then(Default::default),
            wall_reach: s.wall_reach,
            correct_density: s.correct_density,
            ..Shifting::default()
        });
        c.monitor = self.monitor_config()?;
        if let Some(force) = &self.fluid.force {
            let constants = bodies::scene_constants(self, dx)?;
            let field = force_field::ForceExpr::<D>::parse(
                force,
                self.fluid.force_potential.as_ref(),
                &constants,
            )?;
            c.force_field = Some(std::sync::Arc::new(field));
        } else if self.fluid.force_potential.is_some() {
            return Err(SceneError::new(
                "fluid.force_potential",
                "a potential without a `fluid.force` to belong to",
            ));
        }
        c.exec = match self.run.threads {
            ThreadsSpec::Serial => Execution::Serial,
            ThreadsSpec::Parallel => Execution::Parallel,
        };
        c.search = match (self.discretisation.search, self.discretisation.verlet_skin) {
            (SearchName::Rebuild, None) => SearchKind::Rebuild,
            (SearchName::Incremental, None) => SearchKind::Incremental,
            (SearchName::Verlet, skin) => SearchKind::Verlet {
                skin: positive("discretisation.verlet_skin", skin.unwrap_or(0.5))? * dx,
            },
            (_, Some(_)) => {
                return Err(SceneError::new(
                    "discretisation.verlet_skin",
                    "a skin belongs to the `verlet` search only",
                ))
            }
        };
        if let Some(every) = self.discretisation.reorder_every {
            c.reorder_every = every;
        }
        Ok(c)
    }

    /// The run-time monitor's settings from `[monitor]` (and the older `run.density_band`).
    /// The box fluid must stay in is the domain's (for the tanks, opened at the top when the
    /// scene is assembled).
    pub fn monitor_config<const D: usize>(&self) -> Result<MonitorConfig<D>, SceneError> {
        let m = &self.monitor;
        if m.every == 0 {
            return Err(SceneError::new("monitor.every", "must be at least 1"));
        }
        if m.max_listed == 0 {
            return Err(SceneError::new("monitor.max_listed", "must be at least 1"));
        }
        let density_band = match m.density_band {
            Some(b) => positive("monitor.density_band", b)?,
            None => positive("run.density_band", self.run.density_band)?,
        };
        let domain = if m.domain {
            DomainCheck::Domain
        } else {
            DomainCheck::Off
        };
        Ok(MonitorConfig {
            every: m.every,
            action: match m.action {
                ActionName::Stop => Action::Stop,
                ActionName::Warn => Action::Warn,
            },
            density_band,
            domain,
            min_pair_distance: match m.min_pair_distance {
                0.0 => None,
                f => Some(positive("monitor.min_pair_distance", f)?),
            },
            max_energy_growth: m
                .max_energy_growth
                .map(|g| positive("monitor.max_energy_growth", g))
                .transpose()?,
            cfl: m.cfl,
            max_listed: m.max_listed,
        })
    }

    /// Checks every value and builds a 2D scene with the scheme `[scheme]` names. Nothing is
    /// written anywhere. Warnings (see [`effects`]) are in [`Scene::warnings`]. A 3D scene
    /// is built by [`SceneSpec::build_3d`]; code generic in the dimension calls
    /// [`SceneSpec::build_in`].
    pub fn build(&self) -> Result<Scene, SceneError> {
        self.build_in::<2>()
    }

    /// [`SceneSpec::build`] for a 3D scene (`dimension = 3`).
    pub fn build_3d(&self) -> Result<Scene<3>, SceneError> {
        self.build_in::<3>()
    }

    /// Checks every value and builds the scene in `D` dimensions, for code generic in the
    /// dimension: an error at `dimension` when the scene is not `D`-dimensional. The scheme
    /// is the library's generated one or, with `implementation = "loop"` / `"matrix"`, a
    /// hand-written reference (both are written for any `D`).
    pub fn build_in<const D: usize>(&self) -> Result<Scene<D>, SceneError> {
        self.expect_dimension(D)?;
        let physics = self.physics()?;
        let params = self.params_for(&physics)?;
        let scheme: Box<dyn Scheme<D>> = match self.scheme.implementation {
            Implementation::Loop => Box::new(LoopReference::new(params)),
            Implementation::Matrix => Box::new(MatrixReference::new(params)),
            Implementation::Generated => self.library_scheme(params.kernel, &physics)?,
        };
        self.assemble(scheme, physics)
    }

    /// The library scheme `[scheme] name` names, built by its constructor for `D` dimensions
    /// with `kernel`, the scene's parameter values and effect set.
    fn library_scheme<const D: usize>(
        &self,
        kernel: Kernel,
        physics: &Physics,
    ) -> Result<Box<dyn Scheme<D>>, SceneError> {
        let entry = find_scheme(&self.scheme.name)
            .ok_or_else(|| SceneError::new("scheme.name", "not a library scheme"))?;
        let build = entry
            .constructor::<D>()
            .ok_or_else(|| SceneError::new("dimension", format!("must be 2 or 3, not {D}")))?;
        build(kernel, &|n| physics.values.get(n).copied(), physics.set)
            .map_err(|e| SceneError::new("scheme", e))
    }

    /// An error at `dimension` unless the scene is `want`-dimensional.
    fn expect_dimension(&self, want: usize) -> Result<(), SceneError> {
        let dim = self.dimension()?;
        if dim == want {
            return Ok(());
        }
        Err(SceneError::new(
            "dimension",
            format!(
                "the scene is {dim}D; it is built by `{}`",
                if dim == 3 { "build_3d" } else { "build" }
            ),
        ))
    }

    /// Builds the scene's particles and settings around a scheme of the caller's (e.g. one
    /// written with `sph_scheme!`), in the scene's dimension `D`. The scene's `[fluid]`
    /// values still set up the initial state (`rho0`, gravity) and the wall layers (from the
    /// scheme's kernel radius).
    pub fn build_with<const D: usize>(
        &self,
        scheme: Box<dyn Scheme<D>>,
    ) -> Result<Scene<D>, SceneError> {
        self.expect_dimension(D)?;
        self.assemble(scheme, self.physics()?)
    }

    /// Values that are allowed but outside what WCSPH is usually run with.
    fn range_warnings(&self) -> Vec<SceneError> {
        let mut out = Vec::new();
        let h_over_dx = self.discretisation.h_over_dx;
        if h_over_dx > 3.0 {
            out.push(SceneError::new(
                "discretisation.h_over_dx",
                format!("{h_over_dx} is unusually large (1 to 2 is usual): every particle has hundreds of neighbours and a step costs that many pair evaluations"),
            ));
        }
        let cfl = self.integrator.cfl;
        if cfl > 0.5 {
            out.push(SceneError::new(
                "integrator.cfl",
                format!("{cfl} is above 0.5: explicit WCSPH steps are stable for CFL numbers up to about 0.25-0.4 (the default is 0.25)"),
            ));
        }
        out
    }

    fn assemble<const D: usize>(
        &self,
        scheme: Box<dyn Scheme<D>>,
        physics: Physics,
    ) -> Result<Scene<D>, SceneError> {
        if self.name.trim().is_empty() {
            return Err(SceneError::new(
                "name",
                "a scene needs a name: it names the output folder (`out/<name>`) and the reports",
            ));
        }
        positive("run.end_time", self.run.end_time)?;
        positive("run.output_interval", self.run.output_interval)?;
        if let Some(t) = self.run.probe_interval {
            positive("run.probe_interval", t)?;
        }
        if let Some(seconds) = self.run.checkpoint_seconds {
            positive("run.checkpoint_seconds", seconds)?;
        }
        if self.run.checkpoint_steps == Some(0) {
            return Err(SceneError::new(
                "run.checkpoint_steps",
                "must be at least 1 (steps between checkpoints), got 0",
            ));
        }
        let params = PaperWcsph {
            kernel: scheme.kernel(),
            ..self.params_for(&physics)?
        };
        let config = self.config_for(&physics)?;
        let dx = self.dx();
        let mut warnings = physics.warnings;
        warnings.extend(self.range_warnings());
        let g = &self.geometry;
        let built = bodies::build::<D>(self, g, dx, &params)?;
        warnings.extend(built.warnings);
        let measure = measures::build::<D>(self, &config, &params, dx)?;
        let (layout, wall_bodies) = (built.layout, built.wall_bodies);
        let probes = probes::Probes::new(&self.probes, &layout.domain, dx, &wall_bodies)?;
        let mut particles = layout.particles;
        if let Some(field) = &config.force_field {
            force_field::check_potential(field.as_ref(), &particles, dx)?;
        }
        // The geometry set pressures; the densities follow from the scheme's own equation of
        // state (Tait, linear, ...), so the initial state is at the pressure it was built for.
        // Particles read from a frame keep the density they were written with.
        for i in particles.fluid() {
            if !built.density_given.get(i).copied().unwrap_or(false) {
                particles.rho[i] = scheme.density(particles.p[i]);
            }
            if built.mass_from_density[i] {
                particles.m[i] = particles.rho[i] * dx.powi(D as i32);
            }
        }
        let mut config = config;
        config.moving_walls.groups = built.moving;
        config.free_slip = built.free_slip;
        if let DomainCheck::Domain = config.monitor.domain {
            let d = &layout.domain;
            let (min, max) = bodies::monitor_box(g, d);
            config.monitor.domain = DomainCheck::Box { min, max };
        }
        let sim = Simulation::new(particles, layout.domain, scheme, config)
            .map_err(|e| SceneError::new("discretisation.h_over_dx", e.to_string()))?;
        // A fixed step above the stability limit of the initial state is refused here, so
        // the run does not start only to be stopped at its first step.
        if let Some(v) = sim.fixed_dt_violation() {
            return Err(SceneError::new("integrator.fixed_dt", v.to_string()));
        }
        Ok(Scene {
            spec: self.clone(),
            dx,
            sim,
            measure,
            probes,
            bodies: built.counts,
            warnings,
        })
    }
}

/// The magnitude of a gravity pointing straight down (along `-y` in 2D, `-z` in 3D), or an
/// error naming `fluid.gravity`.
pub(crate) fn downward_gravity(spec: &SceneSpec, scene: &str) -> Result<f64, SceneError> {
    match spec.fluid.gravity.as_deref() {
        Some([rest @ .., down])
            if rest.len() + 1 == spec.dimension
                && rest.iter().all(|&c| c == 0.0)
                && *down < 0.0 =>
        {
            Ok(-down)
        }
        _ => Err(SceneError::new(
            "fluid.gravity",
            format!(
                "the {scene} needs gravity pointing down, e.g. {}",
                if spec.dimension == 3 {
                    "[0.0, 0.0, -9.81]"
                } else {
                    "[0.0, -9.81]"
                }
            ),
        )),
    }
}

/// Number of wall layers the kernel needs.
pub(crate) fn wall_layers(params: &PaperWcsph, dx: f64) -> usize {
    sph_runtime::lattice::layers_for(params.kernel.support(), dx)
}
