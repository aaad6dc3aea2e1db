//! The scene file format: what a TOML scene in `scenes/` may say.
//!
//! Every table rejects unknown keys, so a misspelt key is an error naming it. Lengths and
//! times are in the scene's own units (SI for the shipped scenes, unless a scene says
//! otherwise); see each scene's file for its geometry and measure.

use super::components::{components, optional_components};
use serde::Deserialize;
use std::collections::BTreeMap;

/// A whole scene file.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    /// Name used for output folders and reports.
    pub name: String,
    /// 2 or 3 (default 2): every point, vector and shape of the scene has this many
    /// components, and the scheme runs in this dimension.
    #[serde(default = "two_dimensions")]
    pub dimension: usize,
    /// One-line description.
    #[serde(default)]
    pub description: String,
    pub geometry: BodiesGeometry,
    pub discretisation: Discretisation,
    pub fluid: Fluid,
    /// The wall model, for geometries with walls (default Adami).
    #[serde(default)]
    pub walls: Option<Walls>,
    #[serde(default)]
    pub integrator: IntegratorSpec,
    #[serde(default)]
    pub shifting: Option<ShiftingSpec>,
    pub run: Run,
    pub scheme: SchemeSpec,
    /// The run-time monitor's checks (default: every step, stop; density band 0.2, domain
    /// and CFL checked).
    #[serde(default)]
    pub monitor: MonitorSpec,
    /// Point probes written to `probes.csv` (see [`super::probes`]).
    #[serde(default)]
    pub probes: Vec<super::probes::ProbeSpec>,
    /// Named measures (see [`super::measures`]), columns of `diagnostics.csv`.
    #[serde(default)]
    pub measures: Vec<super::measures::MeasureSpec>,
    /// The folder the scene file is in (set by the loader; paths in the scene are relative
    /// to it; the current folder when the scene has no file).
    #[serde(skip)]
    pub base_dir: Option<std::path::PathBuf>,
}

fn two_dimensions() -> usize {
    2
}

/// A case built from bodies: `[[geometry.bodies]]` entries, each a shape filled with fluid or
/// with wall layers, on one lattice of spacing `reference_length / resolution`.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BodiesGeometry {
    /// `type = "bodies"` (optional: the only kind of geometry; kept so that scene files that
    /// state it still read).
    #[serde(rename = "type", default)]
    pub kind: GeometryKind,
    /// The length that `discretisation.resolution` particles span.
    pub reference_length: f64,
    /// Named numbers the bodies' expressions may use.
    #[serde(default)]
    pub constants: BTreeMap<String, f64>,
    /// The box the particles live in (default: the bodies' bounds, nothing periodic).
    #[serde(default)]
    pub domain: Option<DomainSpec>,
    /// Bodies cut from shapes: `[[geometry.bodies]]`.
    #[serde(default)]
    pub bodies: Vec<BodySpec>,
    /// Bodies read from files: `[[geometry.particles]]`.
    #[serde(default)]
    pub particles: Vec<ParticleFileSpec>,
}

/// The kind of `[geometry]`: every scene is built from bodies.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum GeometryKind {
    #[default]
    Bodies,
}

/// A body whose particles are read from a file; the format follows the path's extension
/// (see [`super::particle_files`]):
/// - `.csv`: a header row naming the columns, then one particle per row (e.g. written by
///   another program or by a probe of this one); `columns` says which column holds what;
/// - `.vtu`: a frame written by this program (`sph_runtime::output::vtu`), so that a run can
///   start from another run's frame: the particles whose `kind` is the entry's `role`, with
///   their positions, velocities (fluid), densities and masses; no `columns`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ParticleFileSpec {
    pub name: String,
    pub role: Role,
    /// The `.csv` or `.vtu` file, relative to the scene file's folder.
    pub path: String,
    /// CSV only (and required there): which columns hold what, `x` and `y` (and `z` in 3D;
    /// required), `u`, `v` (and `w` in 3D) and `p` (fluid; default 0). A `.vtu` names its own arrays and refuses it.
    #[serde(default)]
    pub columns: Option<ParticleColumns>,
}

/// Column names of a CSV particle file.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ParticleColumns {
    pub x: String,
    pub y: String,
    #[serde(default)]
    pub z: Option<String>,
    #[serde(default)]
    pub u: Option<String>,
    #[serde(default)]
    pub v: Option<String>,
    #[serde(default)]
    pub w: Option<String>,
    #[serde(default)]
    pub p: Option<String>,
}

/// The domain box.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct DomainSpec {
    #[serde(deserialize_with = "components")]
    pub min: Vec<f64>,
    #[serde(deserialize_with = "components")]
    pub max: Vec<f64>,
    /// Periodic axes, `[x, y]` (`[x, y, z]` in 3D; default none).
    #[serde(default, deserialize_with = "optional_components")]
    pub periodic: Option<Vec<bool>>,
    /// Sides the fluid may leave through without the monitor stopping the run (a tank's
    /// open top: `open = ["top"]`).
    #[serde(default)]
    pub open: Vec<BoxSide>,
}

/// A side of an axis-aligned box: `left`/`right` along x, `bottom`/`top` along the vertical
/// (y in 2D, z in 3D), and in 3D `front`/`back` along y.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BoxSide {
    Left,
    Right,
    Bottom,
    Top,
    Front,
    Back,
}

impl BoxSide {
    /// The side's axis in `dimension` dimensions and whether it is the axis' upper end, or
    /// `None` for `front`/`back` in 2D.
    pub fn axis(self, dimension: usize) -> Option<(usize, bool)> {
        match self {
            BoxSide::Left => Some((0, false)),
            BoxSide::Right => Some((0, true)),
            BoxSide::Bottom => Some((dimension - 1, false)),
            BoxSide::Top => Some((dimension - 1, true)),
            BoxSide::Front => (dimension == 3).then_some((1, false)),
            BoxSide::Back => (dimension == 3).then_some((1, true)),
        }
    }
}

/// What a body is made of.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    Fluid,
    Wall,
}

/// Where a wall body's layers lie.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum WallSide {
    /// Inside the shape's boundary (the shape is the wall).
    #[default]
    Inside,
    /// Outside it (the shape is the container the wall surrounds).
    Outside,
}

/// One body.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    pub name: String,
    pub role: Role,
    pub shape: super::shapes::Shape,
    /// Fluid: initial velocity `[u, v]` (`[u, v, w]` in 3D), expressions of `x`, `y` (and
    /// `z`; default at rest).
    #[serde(default, deserialize_with = "optional_components")]
    pub velocity: Option<Vec<String>>,
    /// Fluid: initial pressure, an expression of `x`, `y` (and `z`; default 0); the density follows
    /// from the scheme's equation of state.
    #[serde(default)]
    pub pressure: Option<String>,
    /// Fluid: each particle's mass, `rho0` (default: `m = rho0 dx^d`) or `density`
    /// (`m = rho dx^d` with the initial density from the scheme's equation of state, so every
    /// particle starts with the volume `dx^d`, as in a periodic box with a pressure field).
    #[serde(default)]
    pub mass: MassRule,
    /// Wall: the number of particle layers (default: enough for the kernel's support).
    #[serde(default)]
    pub layers: Option<usize>,
    /// Wall: whether the layers lie inside or outside the shape's boundary.
    #[serde(default)]
    pub side: WallSide,
    /// Wall: sides of the shape's bounding box beyond which no layer is put (an open top).
    #[serde(default)]
    pub open: Vec<BoxSide>,
    /// Wall: `no_slip` (default) or `free_slip` for the viscous terms (Adami walls only).
    #[serde(default)]
    pub slip: Slip,
    /// Wall with a `velocity`: the surface slides at that velocity while the particles keep
    /// their places (a cavity's lid, a belt). Default: the particles move with it.
    #[serde(default)]
    pub sliding: bool,
}

/// How a fluid body's particle masses are set.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum MassRule {
    /// `m = rho0 dx^d`: the volumes `m / rho` follow the initial pressure.
    #[default]
    Rho0,
    /// `m = rho dx^d`: every volume starts at `dx^d`.
    Density,
}

/// What a wall does to the fluid's tangential velocity in the viscous terms.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Slip {
    /// Adami's ghost velocity `2 u_w - <u_f>`: the fluid sticks to the wall.
    #[default]
    NoSlip,
    /// Ghost velocity `<u_f>`: no mean shear from the wall.
    FreeSlip,
}

/// Particle spacing, kernel and neighbour search.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Discretisation {
    /// Particles across the scene's reference length (column width, depth, box side or
    /// channel width).
    pub resolution: usize,
    /// Smoothing length over particle spacing.
    pub h_over_dx: f64,
    /// A library kernel's name (`sph::kernels`: `wendland_c2`, `wendland_c4`, `gaussian`, ...).
    pub kernel: String,
    /// The support radius in units of `h`, for a kernel whose support is a parameter (the
    /// Gaussian's cut-off).
    #[serde(default)]
    pub cutoff: Option<f64>,
    /// The neighbour search (default `verlet`: the same pairs as a rebuild every step; the
    /// default dam break ran in 0.86× the rebuild's wall time, see the README).
    #[serde(default)]
    pub search: SearchName,
    /// Verlet skin, in particle spacings (default 0.5).
    #[serde(default)]
    pub verlet_skin: Option<f64>,
    /// Renumber the fluid particles in cell order every this many steps (default 100; 0:
    /// never), so pair loops read neighbours close in memory (`sph_runtime::reorder`).
    #[serde(default)]
    pub reorder_every: Option<u64>,
}

/// Neighbour search names.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SearchName {
    Rebuild,
    Incremental,
    #[default]
    Verlet,
}

/// Fluid properties and the scene's body force.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Fluid {
    /// Reference density (also the scheme's parameter `rho0`).
    pub rho0: f64,
    /// Artificial sound speed (also the scheme's parameter `c0`).
    pub c0: f64,
    /// Gravity vector (default none); read by the effect `gravity`.
    #[serde(default, deserialize_with = "optional_components")]
    pub gravity: Option<Vec<f64>>,
    /// Gravity ramp time (0: applied at once).
    #[serde(default)]
    pub gravity_ramp: f64,
    /// A force per unit mass that depends on position and time, `[fx, fy]` as expressions of
    /// `x`, `y`, `t` (and the geometry's constants), added to the fluid's momentum rates
    /// besides `gravity` (e.g. a central force `["-k*x", "-k*y"]`).
    #[serde(default, deserialize_with = "optional_components")]
    pub force: Option<Vec<String>>,
    /// The potential per unit mass of `force` (`force = -grad phi`), an expression of `x`,
    /// `y`, `t`: the energy check and the reported energy then count the force's work.
    #[serde(default)]
    pub force_potential: Option<String>,
}

/// Wall model.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Walls {
    #[serde(default)]
    pub model: WallModelName,
}

/// Wall model names.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum WallModelName {
    #[default]
    Adami,
    Dbc,
}

/// Time integration.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct IntegratorSpec {
    #[serde(default)]
    pub kind: IntegratorName,
    #[serde(default = "default_cfl")]
    pub cfl: f64,
    #[serde(default = "default_force")]
    pub force: f64,
    #[serde(default = "default_viscous")]
    pub viscous: f64,
    pub fixed_dt: Option<f64>,
}

fn default_cfl() -> f64 {
    0.25
}
fn default_force() -> f64 {
    0.25
}
fn default_viscous() -> f64 {
    0.125
}

impl Default for IntegratorSpec {
    fn default() -> Self {
        Self {
            kind: IntegratorName::default(),
            cfl: 0.25,
            force: 0.25,
            viscous: 0.125,
            fixed_dt: None,
        }
    }
}

/// Integrator names.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum IntegratorName {
    Euler,
    #[default]
    KickDriftKick,
}

/// δ⁺-SPH shifting (every key optional: `[shifting]` alone switches it on with the defaults
/// of `sph_runtime::shifting::Shifting`).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct ShiftingSpec {
    pub anti_clumping: bool,
    /// `R` of Lind's anti-clumping factor `1 + R (W_ij / W(dx))^n` (default 0.2, Lind et al.
    /// 2012; the Taylor–Green scenes use 1.6, see their files).
    pub anti_clumping_r: f64,
    /// `n` of the anti-clumping factor, a positive integer (default 4).
    pub anti_clumping_n: i32,
    pub beta: f64,
    /// Fixed velocity scale (default: the current largest speed).
    pub velocity_scale: Option<f64>,
    /// Respect free surfaces: no shift on the surface, only along it near it (see
    /// `sph_runtime::shifting` and `sph_runtime::free_surface`). Default: on unless the
    /// domain is periodic both ways (there a particle whose support is cut sits at a void
    /// of the tensile instability, which shifting should close, not keep).
    pub free_surface: Option<bool>,
    /// A fluid particle closer than this to a wall particle (in particle spacings) shifts
    /// only along the wall (default 0: off; see `sph_runtime::shifting` for what it does).
    pub wall_reach: f64,
    /// Each density follows the change the shift makes to its kernel sum `sum_j m_j W_ij`,
    /// smoothed over its fluid neighbours (default false; see `sph_runtime::shifting`).
    pub correct_density: bool,
}

impl Default for ShiftingSpec {
    fn default() -> Self {
        let d = sph_runtime::shifting::Shifting::default();
        Self {
            anti_clumping: d.anti_clumping,
            anti_clumping_r: d.anti_clumping_r,
            anti_clumping_n: d.anti_clumping_n,
            beta: d.beta,
            velocity_scale: d.velocity_scale,
            free_surface: None,
            wall_reach: d.wall_reach,
            correct_density: d.correct_density,
        }
    }
}

fn default_true() -> bool {
    true
}

/// How long to run and what to write.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Run {
    /// End time, in the scene's units of time.
    pub end_time: f64,
    /// Time between output frames.
    pub output_interval: f64,
    /// Largest allowed `|rho/rho0 - 1|` before the run stops (default 0.2); the older
    /// spelling of `monitor.density_band`, which replaces it when given.
    #[serde(default = "default_band")]
    pub density_band: f64,
    #[serde(default)]
    pub threads: ThreadsSpec,
    /// Time between the rows of `probes.csv` (default: `output_interval`).
    #[serde(default)]
    pub probe_interval: Option<f64>,
    /// The most particles the scene may build (default: those that fill half the machine's
    /// memory; see `sph::scenes::size_limit`).
    #[serde(default)]
    pub max_particles: Option<u64>,
    /// Steps between checkpoints (default: none by count; see `sph run --resume`).
    #[serde(default)]
    pub checkpoint_steps: Option<u64>,
    /// Seconds of wall time between checkpoints (default 600).
    #[serde(default)]
    pub checkpoint_seconds: Option<f64>,
}

fn default_band() -> f64 {
    0.2
}

/// Serial or parallel pair passes.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ThreadsSpec {
    Serial,
    #[default]
    Parallel,
}

/// Which scheme the scene runs, with which effects and parameters.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SchemeSpec {
    /// A scheme of the library (default `mueller2024`).
    #[serde(default = "default_scheme")]
    pub name: String,
    #[serde(default)]
    pub implementation: Implementation,
    /// The effects switched on (the scheme's always-on effects are added).
    pub effects: Vec<String>,
    /// The scheme's parameters by name, besides `rho0` and `c0` (from `[fluid]`). `alpha`
    /// gives an artificial viscosity as `nu = alpha h c0 / (2 (d + 2))` for schemes whose
    /// parameter is `nu`.
    #[serde(default)]
    pub params: BTreeMap<String, f64>,
}

impl SchemeSpec {
    /// Switches effect `name` on (adds it to `effects`) or off (removes it).
    pub fn set_effect(&mut self, name: &str, on: bool) {
        self.effects.retain(|e| e != name);
        if on {
            self.effects.push(name.to_owned());
        }
    }
}

fn default_scheme() -> String {
    "mueller2024".into()
}

/// Implementations of the paper's scheme.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Implementation {
    /// The hand-written neighbour loop.
    Loop,
    /// The literal matrix formulation.
    Matrix,
    /// The `sph_scheme!` block of the paper's scheme (`crate::schemes`), the default.
    #[default]
    Generated,
}

/// The run-time monitor (`[monitor]`): what is checked, how often, and what a breach does.
/// See `sph_runtime::monitor` for the checks.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MonitorSpec {
    /// Check after every `every`-th step (default 1).
    #[serde(default = "default_every")]
    pub every: u64,
    /// `stop` (default) or `warn`; non-finite values stop regardless.
    #[serde(default)]
    pub action: ActionName,
    /// Largest allowed `|rho/rho0 - 1|` (default: `run.density_band`, itself 0.2 by default).
    #[serde(default)]
    pub density_band: Option<f64>,
    /// Largest allowed rise of the total mechanical energy over its initial value, relative
    /// to it (e.g. 0.01); not checked when absent.
    #[serde(default)]
    pub max_energy_growth: Option<f64>,
    /// Smallest allowed pair distance in particle spacings (default 0.01: clumping, a
    /// particle through a wall; 0 switches the check off).
    #[serde(default = "default_min_pair_distance")]
    pub min_pair_distance: f64,
    /// Check that fluid stays inside the box of fluid and walls (default true).
    #[serde(default = "default_true")]
    pub domain: bool,
    /// Check every step's `dt` against the stability limit (default true).
    #[serde(default = "default_true")]
    pub cfl: bool,
    /// How many offending particles a report lists (default 10; all are counted).
    #[serde(default = "default_listed")]
    pub max_listed: usize,
}

fn default_min_pair_distance() -> f64 {
    sph_runtime::monitor::DEFAULT_MIN_PAIR_DISTANCE
}

fn default_every() -> u64 {
    1
}
fn default_listed() -> usize {
    10
}

impl Default for MonitorSpec {
    fn default() -> Self {
        Self {
            every: 1,
            action: ActionName::default(),
            density_band: None,
            max_energy_growth: None,
            min_pair_distance: default_min_pair_distance(),
            domain: true,
            cfl: true,
            max_listed: 10,
        }
    }
}

/// What a breach does.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ActionName {
    #[default]
    Stop,
    Warn,
}
