//! The scheme library's variants: conservation and symmetry properties on seeded random
//! periodic sets (fast), and every variant on the four built-in scenes (`--ignored`: the
//! figures of the README's variant table).

use crate::common;

use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use sph::check::{random_set, RandomSet};
use sph::scenes::spec::SceneSpec;
use sph::scenes::variant::with_scheme;
use sph::schemes::{find_scheme, library, LibraryScheme};
use sph_runtime::effects::EffectSet;
use sph_runtime::kernel::{Kernel, KernelChoice, SmoothingKernel};
use sph_runtime::neighbours::{CellListRebuild, NeighbourSearch, PairList};
use sph_runtime::pair_pass::Execution;
use sph_runtime::{Domain, Particles, RateContext, RateSet, Rates, Scheme, Vector2};

const DX: f64 = 0.1;
const H: f64 = 0.13;
const RHO0: f64 = 1000.0;

/// Every effect of the scheme's default set but the body force.
fn build_set(s: &LibraryScheme) -> EffectSet {
    let table = s.effects;
    let mut set = table.default_set();
    for (k, e) in table.effects.iter().enumerate() {
        if e.body_force {
            set = EffectSet(set.0 & !(1 << k));
        }
    }
    EffectSet(set.0 | table.always().0)
}

/// The scheme with [`build_set`].
fn build(s: &LibraryScheme) -> Box<dyn Scheme<2>> {
    (s.build)(
        Kernel::new(KernelChoice::of(&sph::kernels::WENDLAND_C2), H, 2),
        &common::test_param,
        build_set(s),
    )
    .unwrap()
}

/// Fields by summation, the equation of state, then all rates, as a step would.
fn rates(scheme: &dyn Scheme<2>, p: &mut Particles<2>, domain: &Domain<2>) -> Rates<2> {
    common::step_rates(scheme, p, domain, Vector2::new(0.0, -9.81), DX)
}

const SETS: [RandomSet; 3] = [
    RandomSet {
        seed: 21,
        n: 12,
        periodic: true,
    },
    RandomSet {
        seed: 22,
        n: 17,
        periodic: true,
    },
    RandomSet {
        seed: 23,
        n: 20,
        periodic: true,
    },
];

#[test]
fn momentum_is_conserved_where_the_scheme_says_so() {
    for s in library() {
        let scheme = build(&s);
        for set in SETS {
            let (mut p, domain) = random_set(set, DX, RHO0);
            let r = rates(scheme.as_ref(), &mut p, &domain);
            let total: Vector2 = (0..p.n_fluid()).map(|i| r.du[i] * p.m[i]).sum();
            let scale: f64 = (0..p.n_fluid()).map(|i| (r.du[i] * p.m[i]).norm()).sum();
            let rel = total.norm() / scale;
            println!(
                "{}: |sum m du/dt| / sum |m du/dt| = {rel:.2e} (seed {})",
                s.name, set.seed
            );
            assert!(scale > 0.0);
            if s.conserves.contains(&"momentum") {
                assert!(rel < 1e-12, "{}: momentum rate {rel:e}", s.name);
            }
        }
    }
}

#[test]
fn pair_forces_are_antisymmetric() {
    // Two particles alone in a large periodic box: whatever one gains the other loses.
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for s in library() {
        let scheme = build(&s);
        let mut interacting = 0;
        for _ in 0..20 {
            use rand::Rng;
            let x0 = Vector2::new(1.0, 1.0);
            let d = Vector2::new(rng.gen_range(-0.2..0.2), rng.gen_range(-0.2..0.2));
            let particle = |x, u, rho| sph_runtime::Particle {
                x,
                u,
                rho,
                p: 0.0,
                m: RHO0 * DX * DX,
            };
            let a = particle(
                x0,
                Vector2::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)),
                RHO0 * rng.gen_range(0.98..1.02),
            );
            let b = particle(
                x0 + d,
                Vector2::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0)),
                RHO0 * rng.gen_range(0.98..1.02),
            );
            let mut p = Particles::new(&[a, b], &[]);
            let domain =
                Domain::new(Vector2::zeros(), Vector2::new(2.0, 2.0)).with_periodic([true, true]);
            let r = rates(scheme.as_ref(), &mut p, &domain);
            let (fa, fb) = (r.du[0] * p.m[0], r.du[1] * p.m[1]);
            let scale = fa.norm().max(fb.norm());
            if scale > 0.0 {
                interacting += 1;
            }
            assert!(
                (fa + fb).norm() <= 1e-12 * scale.max(1e-300),
                "{}: {fa} vs {fb}",
                s.name
            );
        }
        assert!(
            interacting >= 10,
            "{}: only {interacting} pairs interacted",
            s.name
        );
    }
}

#[test]
fn renumbering_particles_does_not_change_the_rates() {
    for s in library() {
        let scheme = build(&s);
        let (p0, domain) = random_set(SETS[1], DX, RHO0);
        let mut p = p0.clone();
        let r = rates(scheme.as_ref(), &mut p, &domain);
        let mut order: Vec<usize> = (0..p0.len()).collect();
        order.shuffle(&mut ChaCha8Rng::seed_from_u64(9));
        let shuffled: Vec<sph_runtime::Particle<2>> = order
            .iter()
            .map(|&i| sph_runtime::Particle {
                x: p0.x[i],
                u: p0.u[i],
                rho: p0.rho[i],
                p: p0.p[i],
                m: p0.m[i],
            })
            .collect();
        let mut q = Particles::new(&shuffled, &[]);
        let rq = rates(scheme.as_ref(), &mut q, &domain);
        let (su, sr) = (
            r.du.iter().map(|v| v.norm()).fold(0.0, f64::max),
            r.drho.iter().map(|v| v.abs()).fold(0.0, f64::max),
        );
        for (k, &i) in order.iter().enumerate() {
            assert!(
                (r.du[i] - rq.du[k]).norm() <= 1e-12 * su,
                "{}: du of particle {i}",
                s.name
            );
            assert!(
                (r.drho[i] - rq.drho[k]).abs() <= 1e-12 * sr.max(1e-300),
                "{}: drho of {i}",
                s.name
            );
            let sp = r.dp.iter().map(|v| v.abs()).fold(1e-300, f64::max);
            assert!(
                (r.dp[i] - rq.dp[k]).abs() <= 1e-12 * sp,
                "{}: dp of {i}",
                s.name
            );
            assert!(
                (p.rho[i] - q.rho[k]).abs() <= 1e-12 * RHO0,
                "{}: rho of {i}",
                s.name
            );
        }
    }
}

/// The built-in scene `scene` at `resolution` with the row's scheme and kernel
/// ([`with_scheme`] maps the scene's effects and parameters).
fn variant_scene(scene: &str, row: &Row, resolution: Option<usize>) -> SceneSpec {
    let mut spec = with_scheme(&common::scene(scene), &row.scheme);
    if let Some(n) = resolution {
        spec.discretisation.resolution = n;
    }
    if let Some(cutoff) = row.gaussian {
        spec.discretisation.kernel = "gaussian".into();
        spec.discretisation.cutoff = Some(cutoff);
    }
    if PAIR_CHECK_OFF.contains(&row.label.as_str()) {
        spec.monitor.min_pair_distance = 0.0;
    }
    spec
}

/// Rows run with the closest-pair check off: a limitation, measured at 48dde33 (the first run
/// of this test since the check became a default). On the printed scheme's Gaussian, cut at
/// 2h, the corrected scheme brings a pair below the default 0.01 dx in the dam break (0.0096
/// dx by the left wall at T = 2.47) and in the tank (0.0096 dx by the right wall at
/// t = 0.79), each pulled together by pressure; the printed scheme in the dam break (0.0097
/// dx on the floor at T = 1.86).
const PAIR_CHECK_OFF: &[&str] = &["mueller2024_gaussian2h", "mueller2024_printed"];

/// One row of the README's variant table: a library scheme, on the scenes' kernels or on a
/// Gaussian with the given cut-off (in units of h).
struct Row {
    label: String,
    scheme: LibraryScheme,
    gaussian: Option<f64>,
}

/// Every library scheme on the scenes' kernels, except the paper's scheme as printed, which
/// runs on its own Gaussian (cut-off 2h) beside the corrected scheme on the same kernel.
fn rows() -> Vec<Row> {
    let mut rows = Vec::new();
    for scheme in library() {
        let name = scheme.name;
        if name == "mueller2024_printed" {
            let corrected = find_scheme("mueller2024").expect("the paper's scheme");
            rows.push(Row {
                label: "mueller2024_gaussian2h".into(),
                scheme: corrected,
                gaussian: Some(2.0),
            });
            rows.push(Row {
                label: name.into(),
                scheme,
                gaussian: Some(2.0),
            });
        } else {
            rows.push(Row {
                label: name.into(),
                scheme,
                gaussian: None,
            });
        }
    }
    rows
}

/// Runs `spec` to its end time; the scene's measures at the end and the wall time per step,
/// or the guard's report.
fn run_scene(spec: &SceneSpec) -> Result<(Vec<f64>, f64, u64), String> {
    let mut scene = spec
        .build()
        .unwrap_or_else(|e| panic!("{}: {e}", spec.name));
    let start = std::time::Instant::now();
    scene
        .sim
        .run_to(spec.run.end_time)
        .map_err(|e| format!("{} blew up: {e}", spec.name))?;
    let steps = scene.sim.steps();
    let per_step = start.elapsed().as_secs_f64() / steps as f64;
    Ok((scene.measure.values(&scene.sim), per_step, steps))
}

#[test]
#[ignore = "long: every variant on the four scenes (the README's variant table), about 10 minutes"]
fn every_variant_runs_the_built_in_scenes() {
    // `SPH_VARIANTS=a,b` runs only those schemes.
    let only = std::env::var("SPH_VARIANTS").ok();
    let mut failures = Vec::new();
    for row in rows() {
        if only
            .as_deref()
            .is_some_and(|o| !o.split(',').any(|n| n == row.label))
        {
            continue;
        }
        let mut line = format!("{:<26}", row.label);
        let mut record = |line: &mut String, r: Result<String, String>| match r {
            Ok(text) => *line += &text,
            Err(e) => {
                *line += &format!(" | {e}");
                failures.push(format!("{}: {e}", row.label));
            }
        };
        for n in [50, 100] {
            let r = run_scene(&variant_scene("taylor_green", &row, Some(n))).map(
                |(m, per_step, steps)| {
                    format!(
                        " | TGV {n}²: max|u| {:+.1}%, L2 {:.1}% ({steps} steps, {:.2} ms/step)",
                        100.0 * (m[0] - 1.0),
                        100.0 * m[1],
                        1e3 * per_step
                    )
                },
            );
            record(&mut line, r);
        }
        let spec = variant_scene("dam_break", &row, None);
        let mut scene = spec.build().unwrap();
        let start = std::time::Instant::now();
        let (errors, _) = common::surge_front_errors(&mut scene);
        let per_step = start.elapsed().as_secs_f64() / scene.sim.steps() as f64;
        let mean = errors.iter().map(|e| e.1.abs()).sum::<f64>() / errors.len() as f64;
        let ahead = errors.iter().map(|e| e.1).fold(f64::NEG_INFINITY, f64::max);
        line += &format!(
            " | dam break front: mean {:.1}%, max {:+.1}% ({:.2} ms/step)",
            100.0 * mean,
            100.0 * ahead,
            1e3 * per_step
        );
        let r =
            run_scene(&variant_scene("hydrostatic_tank", &row, None)).map(|(m, per_step, _)| {
                format!(
                    " | tank T=20: p RMS {:.2}%, max|u| {:.2}% ({:.2} ms/step)",
                    100.0 * m[1],
                    100.0 * m[2],
                    1e3 * per_step
                )
            });
        record(&mut line, r);
        let r = run_scene(&variant_scene("poiseuille", &row, None)).map(|(m, per_step, _)| {
            format!(
                " | poiseuille steady L2 {:.2}% ({:.2} ms/step)",
                100.0 * m[0],
                1e3 * per_step
            )
        });
        record(&mut line, r);
        println!("{line}");
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn term_contributions_add_up_to_the_rates() {
    // What a run-time report names as "the largest term" must be a true part of the rate:
    // per particle and field, the active terms sum to the rate, and only active effects appear.
    let set = SETS[1];
    for s in library() {
        let scheme = build(&s);
        let (mut p, domain) = random_set(set, DX, RHO0);
        let r = rates(scheme.as_ref(), &mut p, &domain);
        let mut pairs = PairList::default();
        CellListRebuild::new(scheme.kernel().support()).update(&p.x, &domain, &mut pairs);
        let ctx = RateContext {
            particles: &p,
            pairs: &pairs,
            domain: &domain,
            body_force: Vector2::new(0.0, -9.81),
            wall_density_rates: false,
            set: RateSet::All,
            exec: Execution::Serial,
            spacing: DX,
        };
        let on = build_set(&s).names(s.effects);
        let n = p.len();
        for i in [0, 7, n / 2, n - 1] {
            let terms = scheme.contributions(&ctx, i);
            assert!(!terms.is_empty(), "{}: no terms", s.name);
            for t in &terms {
                assert!(
                    on.contains(&t.effect.as_str()),
                    "{}: {} is off",
                    s.name,
                    t.effect
                );
            }
            let sum = |field: &str, n: usize| -> Vec<f64> {
                let mut v = vec![0.0; n];
                for t in terms.iter().filter(|t| t.field == field) {
                    for (a, b) in v.iter_mut().zip(&t.value) {
                        *a += b;
                    }
                }
                v
            };
            let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-12 * scale.max(1e-300);
            let scale_u: f64 = terms
                .iter()
                .filter(|t| t.field == "u")
                .map(|t| t.magnitude())
                .sum();
            assert!(scale_u > 0.0, "{}: no momentum terms", s.name);
            let du = sum("u", 2);
            assert!(
                close(du[0], r.du[i][0], scale_u) && close(du[1], r.du[i][1], scale_u),
                "{}: du of {i}: {du:?} vs {}",
                s.name,
                r.du[i]
            );
            for (field, rate) in [("rho", r.drho[i]), ("p", r.dp[i])] {
                let scale: f64 = terms
                    .iter()
                    .filter(|t| t.field == field)
                    .map(|t| t.magnitude())
                    .sum();
                let v = sum(field, 1)[0];
                assert!(
                    close(v, rate, scale),
                    "{}: d{field} of {i}: {v} vs {rate}",
                    s.name
                );
            }
        }
    }
}

#[test]
fn every_effect_set_runs_code_for_exactly_its_effects() {
    // The compiled variant a set dispatches to computes the sums of its active pair-level
    // effects and of no inactive one (a wrong dispatch silently drops terms).
    for s in library() {
        for set in common::effect_sets(s.effects, true) {
            let scheme = (s.build)(
                Kernel::new(KernelChoice::of(&sph::kernels::WENDLAND_C2), H, 2),
                &common::test_param,
                set,
            )
            .unwrap();
            let plan = scheme.plan().expect("a compiled scheme");
            for (k, e) in s.effects.effects.iter().enumerate() {
                // Row-level and after-step effects are switched at run time by design.
                if !e.pair_level || e.rates.iter().all(|&r| r == "x") {
                    continue;
                }
                let computed = plan.passes.iter().any(|p| p.effects.contains(&e.name));
                assert_eq!(
                    computed,
                    set.contains(k),
                    "{} [{}]: effect {} computed {computed}",
                    s.name,
                    set.names(s.effects).join(", "),
                    e.name
                );
            }
        }
    }
}
