//! Checking a scheme on seeded random particle sets: against a reference's rates (here),
//! for the properties every correct scheme has ([`properties`](mod@properties)), and against another scheme
//! effect by effect ([`terms`]).
//!
//! Each set is a jittered lattice of fluid particles with random velocities and densities,
//! in 2D or 3D (the functions are generic in the dimension `D`), either in a periodic box or
//! above three layers of wall particles along the last axis (whose ghost velocities are
//! random too, as a wall model would set them). For every set both schemes compute all rates
//! from the same state; the difference per field is `max_i |a_i - b_i| / max_i |a_i|`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::lattice::cell;
use sph_runtime::neighbours::{CellListRebuild, NeighbourSearch, PairList};
use sph_runtime::pair_pass::Execution;
use sph_runtime::{
    Domain, Particle, Particles, RateContext, RateSet, Rates, Scheme, Vector, Vector2,
};
use std::fmt;

pub mod catalog;
pub mod consistency;
pub mod properties;
pub mod terms;

pub use properties::{properties, PropertyReport};
pub use terms::{compare_terms, TermTable};

/// One random particle set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomSet {
    pub seed: u64,
    /// Particles per side.
    pub n: usize,
    /// Periodic box (no walls) or walls below.
    pub periodic: bool,
}

impl RandomSet {
    /// The set as [`compare`] and [`compare_terms`] build it in `dimension` dimensions: in
    /// 3D with two thirds as many particles per side (rounded up), so that the largest of
    /// [`DEFAULT_SETS`] stays at 17³ = 4913 fluid particles.
    pub fn sized_for(self, dimension: usize) -> Self {
        Self {
            n: properties::side(self.n, dimension),
            ..self
        }
    }
}

/// The sets `sph check` uses: several sizes, with walls and with periodic axes.
pub const DEFAULT_SETS: [RandomSet; 4] = [
    RandomSet {
        seed: 1,
        n: 12,
        periodic: false,
    },
    RandomSet {
        seed: 2,
        n: 20,
        periodic: false,
    },
    RandomSet {
        seed: 3,
        n: 16,
        periodic: true,
    },
    RandomSet {
        seed: 4,
        n: 25,
        periodic: true,
    },
];

/// The body force the checks apply in `D` dimensions: gravity, `-9.81` along the last axis
/// (`y` in 2D, `z` in 3D), the vertical of every set here.
pub fn gravity<const D: usize>() -> Vector<D> {
    let mut g = Vector::<D>::zeros();
    g[D - 1] = -9.81;
    g
}

/// Builds a set at spacing `dx` and reference density `rho0` (pressures left at zero) in
/// `D` dimensions: `n^D` jittered fluid particles, and for a set with walls three layers of
/// wall particles below them along the last axis (`n^(D-1)` per layer).
pub fn random_set<const D: usize>(set: RandomSet, dx: f64, rho0: f64) -> (Particles<D>, Domain<D>) {
    let mut rng = ChaCha8Rng::seed_from_u64(set.seed);
    let n = set.n;
    let mass = rho0 * dx.powi(D as i32);
    let mut fluid = Vec::new();
    for k in 0..n.pow(D as u32) {
        let idx = cell(k, [n; D]);
        let jitter = Vector::<D>::from_fn(|_, _| rng.gen_range(-0.3..0.3));
        let x = (Vector::<D>::from_fn(|a, _| idx[a] as f64 + 0.5) + jitter) * dx;
        let u = Vector::<D>::from_fn(|_, _| rng.gen_range(-1.0..1.0));
        let rho = rho0 * rng.gen_range(0.98..1.02);
        fluid.push(Particle {
            x,
            u,
            rho,
            p: 0.0,
            m: mass,
        });
    }
    let mut walls = Vec::new();
    if !set.periodic {
        for layer in 0..3 {
            for k in 0..n.pow(D as u32 - 1) {
                let idx = cell(k, [n; D]);
                let x = Vector::<D>::from_fn(|a, _| {
                    if a == D - 1 {
                        -(layer as f64 + 0.5) * dx
                    } else {
                        (idx[a] as f64 + 0.5) * dx
                    }
                });
                let rho = rho0 * rng.gen_range(0.99..1.01);
                walls.push(Particle {
                    x,
                    u: Vector::<D>::zeros(),
                    rho,
                    p: 0.0,
                    m: mass,
                });
            }
        }
    }
    let mut p = Particles::new(&fluid, &walls);
    for w in p.walls() {
        p.ug[w] = Vector::<D>::from_fn(|_, _| rng.gen_range(-0.5..0.5));
    }
    let l = n as f64 * dx;
    let domain = if set.periodic {
        Domain::new(Vector::<D>::zeros(), Vector::<D>::repeat(l)).with_periodic([true; D])
    } else {
        let mut min = Vector::<D>::zeros();
        min[D - 1] = -3.0 * dx;
        Domain::new(min, Vector::<D>::repeat(l))
    };
    (p, domain)
}

/// The state a step computes its rates at: the pair list of `p`, its fields by summation,
/// and pressures from `scheme`'s equation of state.
pub(crate) fn prepare<const D: usize>(
    scheme: &dyn Scheme<D>,
    p: &mut Particles<D>,
    domain: &Domain<D>,
) -> PairList {
    let mut pairs = PairList::default();
    CellListRebuild::new(scheme.kernel().support()).update(&p.x, domain, &mut pairs);
    scheme.update_fields(&mut sph_runtime::FieldContext {
        particles: p,
        pairs: &pairs,
        domain,
        exec: Execution::Serial,
    });
    for i in 0..p.len() {
        p.p[i] = scheme.pressure(p.rho[i]);
    }
    pairs
}

/// What a scheme sees at `p` with body force `g` (serial, every rate).
pub(crate) fn context<'a, const D: usize>(
    p: &'a Particles<D>,
    pairs: &'a PairList,
    domain: &'a Domain<D>,
    g: Vector<D>,
    walls_evolve: bool,
    dx: f64,
) -> RateContext<'a, D> {
    RateContext {
        particles: p,
        pairs,
        domain,
        body_force: g,
        wall_density_rates: walls_evolve,
        set: RateSet::All,
        exec: Execution::Serial,
        spacing: dx,
    }
}

/// The body force of [`rates`], [`compare`] and [`against_library`] in 2D: gravity,
/// `(0, -9.81)` ([`gravity`] in any dimension).
pub const GRAVITY: Vector2 = Vector2::new(0.0, -9.81);

/// All rates of `scheme` for a state of particle spacing `dx` in `D` dimensions, with body
/// force [`gravity`] (`-9.81` along the last axis).
pub fn rates<const D: usize>(
    scheme: &dyn Scheme<D>,
    p: &Particles<D>,
    pairs: &PairList,
    domain: &Domain<D>,
    walls_evolve: bool,
    dx: f64,
) -> Rates<D> {
    let mut out = Rates::zeros(p.len());
    let ctx = RateContext {
        exec: Execution::Parallel,
        ..context(p, pairs, domain, gravity::<D>(), walls_evolve, dx)
    };
    scheme.rates(&ctx, &mut out);
    out
}

/// `max |a - b| / max |a|`.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let diff = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    if scale > 0.0 {
        diff / scale
    } else {
        diff
    }
}

/// Largest relative differences found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CheckReport {
    pub sets: usize,
    /// The dimension of the sets (2 or 3).
    pub dimension: usize,
    pub drho: f64,
    pub du: f64,
    pub pressure: f64,
}

impl CheckReport {
    /// The largest of the differences.
    pub fn worst(&self) -> f64 {
        self.drho.max(self.du).max(self.pressure)
    }
}

impl fmt::Display for CheckReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} random {}D sets (walls and periodic), largest relative difference per field:",
            self.sets, self.dimension
        )?;
        writeln!(f, "  d(rho)/dt  {:.3e}", self.drho)?;
        writeln!(f, "  d(u)/dt    {:.3e}", self.du)?;
        write!(f, "  p(rho)     {:.3e}", self.pressure)
    }
}

/// Compares `scheme` with `reference` on `sets` ([`RandomSet::sized_for`] `D`) at spacing
/// `dx` in `D` dimensions (the kernel is the scheme's), with walls that evolve their density (so wall rows are compared too)
/// and body force [`gravity`].
pub fn compare<const D: usize>(
    scheme: &dyn Scheme<D>,
    reference: &dyn Scheme<D>,
    sets: &[RandomSet],
    dx: f64,
) -> CheckReport {
    let mut report = CheckReport {
        sets: sets.len(),
        dimension: D,
        ..CheckReport::default()
    };
    let rho0 = reference.rho0();
    for &set in sets {
        let (mut p, domain) = random_set::<D>(set.sized_for(D), dx, rho0);
        for i in 0..p.len() {
            p.p[i] = reference.pressure(p.rho[i]);
        }
        let ps: Vec<f64> = p.rho.iter().map(|&r| scheme.pressure(r)).collect();
        report.pressure = report.pressure.max(relative(&p.p, &ps));
        let mut pairs = PairList::default();
        CellListRebuild::new(scheme.kernel().support()).update(&p.x, &domain, &mut pairs);
        let walls_evolve = !set.periodic;
        let a = rates(reference, &p, &pairs, &domain, walls_evolve, dx);
        let b = rates(scheme, &p, &pairs, &domain, walls_evolve, dx);
        let rows = if walls_evolve { p.owned() } else { p.fluid() };
        report.drho = report
            .drho
            .max(relative(&a.drho[rows.clone()], &b.drho[rows]));
        for c in 0..D {
            let ac: Vec<f64> = p.fluid().map(|i| a.du[i][c]).collect();
            let bc: Vec<f64> = p.fluid().map(|i| b.du[i][c]).collect();
            report.du = report.du.max(relative(&ac, &bc));
        }
    }
    report
}

/// Compares `scheme` with the catalog entry `name` ([`crate::check::catalog`]) on 2D
/// [`DEFAULT_SETS`] at the catalog's spacing, with body force [`GRAVITY`] (the catalog's
/// entries have their `gravity` effect on): build `scheme` at
/// [`crate::check::catalog::CHECK_H`] with [`crate::check::catalog::value`] for the
/// comparison to mean anything. Errors name an unknown entry. In 3D:
/// [`against_library_in`].
pub fn against_library(scheme: &dyn Scheme<2>, name: &str) -> Result<CheckReport, crate::Error> {
    against_library_in::<2>(scheme, name)
}

/// [`against_library`] in `D` dimensions: the entry built in `D`, the sets `D`-dimensional,
/// the body force [`gravity`].
pub fn against_library_in<const D: usize>(
    scheme: &dyn Scheme<D>,
    name: &str,
) -> Result<CheckReport, crate::Error> {
    use crate::check::catalog;
    let entry = catalog::find(name).ok_or_else(|| {
        crate::Error::unknown(
            "catalog entry",
            name,
            catalog::catalog().iter().map(|e| e.name),
        )
    })?;
    Ok(compare(
        scheme,
        entry.make_in::<D>().as_ref(),
        &DEFAULT_SETS,
        catalog::CHECK_DX,
    ))
}
