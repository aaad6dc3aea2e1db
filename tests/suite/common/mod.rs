//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod stability;

use sph::scenes::builtin::builtin;
use sph::scenes::poiseuille_profile::PoiseuilleSeries;
use sph::scenes::spec::SceneSpec;
use sph::scenes::surge_front::SurgeFront;
use sph::scenes::Scene;

/// The built-in scene `name`, parsed.
pub fn scene(name: &str) -> SceneSpec {
    toml::from_str(builtin(name).expect("built-in scene")).expect("built-in scene parses")
}

/// Rows of a reference table in `data/` (see `sph::data`).
pub fn reference_csv(name: &str) -> Vec<Vec<f64>> {
    sph::data::table(name)
        .unwrap_or_else(|| panic!("no reference table {name}"))
        .rows
}

/// Points `(x, y)`.
pub type Series = Vec<(f64, f64)>;

/// Runs a dam-break scene (a = 0.1 m) to T = t sqrt(g/a) = 2.6 and compares its surge front
/// with Martin & Moyce (1952): `(T, relative error)` at the data's times in [0.5, 2.5], and
/// the front history `(T, x/a)`.
pub fn surge_front_errors<const D: usize>(scene: &mut Scene<D>) -> (Series, Series) {
    let (a, g) = (0.1, 9.81);
    let measure = SurgeFront {
        a,
        height: a,
        dx: scene.dx,
        g,
    };
    let mut history: Vec<(f64, f64)> = Vec::new();
    let t_end = 2.6 / (g / a).sqrt();
    scene
        .sim
        .run_until(t_end, |sim, _| {
            history.push((
                measure.dimensionless_time(sim.time()),
                measure.front(&sim.particles),
            ))
        })
        .unwrap();
    (sph::scenes::surge_front::front_errors(&history), history)
}

/// The largest front speed over the times of `errors`, in units of `sqrt(g a)`, from a finite
/// difference of the front `history` `(T, x/a)` over `dT = 0.1`.
pub fn front_speed(errors: &Series, history: &Series) -> f64 {
    errors
        .iter()
        .map(|&(t, _)| {
            (sph::data::interpolate(history, t + 0.05) - sph::data::interpolate(history, t - 0.05))
                / 0.1
        })
        .fold(0.0, f64::max)
}

/// Runs a Poiseuille channel scene (`L = 1 mm`, `nu = 1e-6`) and returns its profile errors
/// against the series at `t = 0.1 L^2/nu` and `t = L^2/nu` (steady), and the relative error
/// of the centre-line velocity at the end.
pub fn poiseuille_errors<const D: usize>(scene: &mut Scene<D>) -> (f64, f64, f64) {
    let series = *scene
        .measure_as::<PoiseuilleSeries>()
        .expect("the channel measures its profile");
    let viscous_time = 1.0e-3f64.powi(2) / 1.0e-6;
    scene.sim.run_to(0.1 * viscous_time).unwrap();
    let early = series.l2_error(&scene.sim.particles, scene.sim.time());
    scene.sim.run_to(viscous_time).unwrap();
    let steady = series.l2_error(&scene.sim.particles, scene.sim.time());
    let exact = series.velocity(0.5 * series.width, scene.sim.time());
    let centre = (series.centre_velocity(&scene.sim.particles) - exact) / exact;
    (early, steady, centre)
}

/// Largest `|rho_i / rho0 - 1|` over fluid particles.
pub fn density_deviation(p: &sph_runtime::Particles<2>, rho0: f64) -> f64 {
    p.fluid()
        .map(|i| (p.rho[i] / rho0 - 1.0).abs())
        .fold(0.0, f64::max)
}

/// Smallest distance between two fluid particles, over the simulation's pair list (every
/// pair closer than the kernel support is in it), at the current positions.
pub fn min_fluid_pair_distance(sim: &sph_runtime::Simulation<2>) -> f64 {
    let p = &sim.particles;
    let n = p.n_fluid();
    let mut min2 = f64::INFINITY;
    for i in 0..n.min(sim.pairs.n_rows()) {
        for &j in sim.pairs.row(i) {
            let j = j as usize;
            if j < n && j != i {
                min2 = min2.min(sim.domain.delta(&p.x[i], &p.x[j]).norm_squared());
            }
        }
    }
    min2.sqrt()
}

/// Every valid effect set of `table`: the always-on effects plus any combination of the others
/// with at most one effect of each exclusive group; body-force effects only when
/// `body_force` is set.
pub fn effect_sets(
    table: &sph_runtime::effects::EffectTable,
    body_force: bool,
) -> Vec<sph_runtime::effects::EffectSet> {
    use sph_runtime::effects::EffectSet;
    let n = table.effects.len();
    let always = table.always();
    (0..1u64 << n)
        .map(EffectSet)
        .filter(|s| s.0 & always.0 == always.0)
        .filter(|s| table.check(*s).is_ok())
        .filter(|s| {
            body_force
                || !table
                    .effects
                    .iter()
                    .enumerate()
                    .any(|(k, e)| e.body_force && s.contains(k))
        })
        .collect()
}

/// The pair list of `p`, its fields by summation and the equation of state (`ug = u`, no
/// wall model): the state a step computes its rates at.
fn prepare(
    scheme: &dyn sph_runtime::Scheme<2>,
    p: &mut sph_runtime::Particles<2>,
    domain: &sph_runtime::Domain<2>,
) -> sph_runtime::neighbours::PairList {
    use sph_runtime::kernel::SmoothingKernel;
    use sph_runtime::neighbours::{CellListRebuild, NeighbourSearch, PairList};
    use sph_runtime::pair_pass::Execution;
    use sph_runtime::FieldContext;
    let mut pairs = PairList::default();
    CellListRebuild::new(scheme.kernel().support()).update(&p.x, domain, &mut pairs);
    scheme.update_fields(&mut FieldContext {
        particles: p,
        pairs: &pairs,
        domain,
        exec: Execution::Serial,
    });
    for i in 0..p.len() {
        p.p[i] = scheme.pressure(p.rho[i]);
        p.ug[i] = p.u[i];
    }
    pairs
}

/// What `scheme` sees at `p` with body force `g` and particle spacing `dx`.
fn rate_context<'a>(
    p: &'a sph_runtime::Particles<2>,
    pairs: &'a sph_runtime::neighbours::PairList,
    domain: &'a sph_runtime::Domain<2>,
    g: sph_runtime::Vector2,
    dx: f64,
) -> sph_runtime::RateContext<'a, 2> {
    sph_runtime::RateContext {
        particles: p,
        pairs,
        domain,
        body_force: g,
        wall_density_rates: false,
        set: sph_runtime::RateSet::All,
        exec: sph_runtime::pair_pass::Execution::Serial,
        spacing: dx,
    }
}

/// Fields by summation, the equation of state (`ug = u`, no wall model), then all rates of
/// `scheme` with body force `g`, as a step would compute them (particle spacing `dx`).
pub fn step_rates(
    scheme: &dyn sph_runtime::Scheme<2>,
    p: &mut sph_runtime::Particles<2>,
    domain: &sph_runtime::Domain<2>,
    g: sph_runtime::Vector2,
    dx: f64,
) -> sph_runtime::Rates<2> {
    let pairs = prepare(scheme, p, domain);
    let mut out = sph_runtime::Rates::zeros(p.len());
    scheme.rates(&rate_context(p, &pairs, domain, g, dx), &mut out);
    out
}

/// As [`step_rates`], but each fluid particle's rates term by term (`Scheme::contributions`:
/// one entry per active term, named by its effect).
pub fn step_terms(
    scheme: &dyn sph_runtime::Scheme<2>,
    p: &mut sph_runtime::Particles<2>,
    domain: &sph_runtime::Domain<2>,
    g: sph_runtime::Vector2,
    dx: f64,
) -> Vec<Vec<sph_runtime::Contribution>> {
    let pairs = prepare(scheme, p, domain);
    let ctx = rate_context(p, &pairs, domain, g, dx);
    p.fluid().map(|i| scheme.contributions(&ctx, i)).collect()
}

/// Parameter values for the edge-case and perturbed-lattice tests (viscosities large enough to
/// matter).
pub fn test_param(name: &str) -> Option<f64> {
    Some(match name {
        "c0" => 20.0,
        "rho0" => 1000.0,
        "nu" => 0.05,
        "alpha" => 0.1,
        "delta" => 0.1,
        // The printed diffusion in units of the sets' spacing 0.1 (lengths in spacings).
        "ell" => 0.1,
        "edac_alpha" => 0.5,
        // No clamp: the summed density is used as it is.
        "rho_floor" => 0.0,
        _ => return None,
    })
}

/// Every variant: each library scheme with each valid effect set (see [`effect_sets`]), and the
/// hand-written loop and matrix references with each of theirs, on `kernel`, named for reports.
pub fn all_variants(
    kernel: sph_runtime::kernel::Kernel,
    body_force: bool,
) -> Vec<(String, Box<dyn sph_runtime::Scheme<2>>)> {
    use sph::reference::{LoopReference, MatrixReference, PaperWcsph, EFFECTS};
    let mut out: Vec<(String, Box<dyn sph_runtime::Scheme<2>>)> = Vec::new();
    for s in sph::schemes::library() {
        for set in effect_sets(s.effects, body_force) {
            let name = format!("{} [{}]", s.name, set.names(s.effects).join(", "));
            out.push((name, (s.build)(kernel, &test_param, set).unwrap()));
        }
    }
    for set in effect_sets(&EFFECTS, body_force) {
        let on = |n: &str| EFFECTS.index(n).is_some_and(|k| set.contains(k));
        let params = PaperWcsph::from_effects(
            kernel,
            1000.0,
            20.0,
            &on,
            test_param("delta").unwrap(),
            test_param("nu").unwrap(),
        );
        let names = set.names(&EFFECTS).join(", ");
        out.push((
            format!("loop [{names}]"),
            Box::new(LoopReference::new(params)),
        ));
        out.push((
            format!("matrix [{names}]"),
            Box::new(MatrixReference::new(params)),
        ));
    }
    out
}
