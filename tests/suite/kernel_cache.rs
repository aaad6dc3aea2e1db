//! Kick-drift-kick closes a step with the momentum rates at `x_{n+1}` and opens the next with
//! the density rates at the same positions: the generated momentum pass keeps the kernel
//! values the density pass reads (`sph_runtime::kernel_cache`), and the density pass reads
//! them instead of evaluating the kernel. These tests hold it to what it promises: the kept
//! values are the kernel's at each stored pair, the density rates are the same bits with and
//! without them (fluid rows from the cache, wall rows of DBC walls evaluated), the density
//! pass really reads them, and a new pair list (a shift, a restore) drops them.

use crate::common;

use sph::scenes::spec::WallModelName;
use sph::scenes::variant::with_scheme;
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::{RateContext, RateSet, Rates};

/// The default dam break at a/dx = 20 with `scheme` and `walls`, after 30 steps.
fn dam_break_after_steps(
    scheme: &sph::schemes::LibraryScheme,
    walls: WallModelName,
) -> sph::scenes::Scene {
    let mut spec = common::scene("dam_break");
    spec.discretisation.resolution = 20;
    spec.walls.get_or_insert_with(Default::default).model = walls;
    let mut scene = with_scheme(&spec, scheme).build().unwrap();
    for _ in 0..30 {
        scene.sim.step().unwrap();
    }
    scene
}

/// The density rates of `sim`'s scheme at its current state into `out` (as the next step's
/// first evaluation computes them: same pair list, same positions).
fn density_rates(sim: &sph_runtime::Simulation<2>, walls: WallModelName, out: &mut Rates<2>) {
    let ctx = RateContext {
        particles: &sim.particles,
        pairs: &sim.pairs,
        domain: &sim.domain,
        body_force: sph_runtime::Vector2::new(0.0, -9.81),
        wall_density_rates: walls == WallModelName::Dbc,
        set: RateSet::Density,
        exec: sph_runtime::pair_pass::Execution::Serial,
        spacing: 0.1 / 20.0,
    };
    out.reset(sim.particles.len(), RateSet::Density);
    sim.scheme().rates(&ctx, out);
}

#[test]
fn the_density_pass_reads_the_kernel_values_the_momentum_pass_kept_and_gets_the_same_bits() {
    let mut kept_by = Vec::new();
    for s in sph::schemes::library() {
        for walls in [WallModelName::Adami, WallModelName::Dbc] {
            let scene = dam_break_after_steps(&s, walls);
            let sim = &scene.sim;
            let cache = &sim.rates.kernel_cache;
            let nf = sim.particles.n_fluid();
            let pairs_of_fluid = sim.pairs.offsets[nf] as usize;
            let plan = sim.scheme().plan().expect("a generated scheme");
            let density = plan.passes.iter().find(|p| p.kind == "density");
            if !density.is_some_and(|d| d.reads_f || d.reads_w) {
                // A density by summation (becker2007): no density pass reads the kernel.
                assert!(!cache.valid, "{}: values kept for no one", s.name);
                assert!(cache.f.is_empty() && cache.w.is_empty() && cache.wf.is_empty());
                continue;
            }
            // The column the scheme keeps: `F` alone for every library scheme's density pass
            // (continuity and diffusion read the kernel's gradient only).
            assert!(
                density.is_some_and(|d| d.reads_f && !d.reads_w),
                "{}",
                s.name
            );
            assert!(cache.valid, "{} ({walls:?}): no values kept", s.name);
            assert_eq!(cache.f.len(), pairs_of_fluid, "{} ({walls:?})", s.name);
            assert!(cache.w.is_empty() && cache.wf.is_empty(), "{}", s.name);
            // They are the kernel's, bit for bit, at each stored pair of a fluid row.
            let kernel = sim.kernel();
            for i in 0..nf {
                let first = sim.pairs.offsets[i] as usize;
                for (n, &j) in sim.pairs.row(i).iter().enumerate() {
                    let dx = sim
                        .domain
                        .delta(&sim.particles.x[i], &sim.particles.x[j as usize]);
                    let (_, f) = kernel.w_f(dx.norm_squared());
                    assert_eq!(
                        cache.f[first + n].to_bits(),
                        f.to_bits(),
                        "{}: pair ({i}, {j})",
                        s.name
                    );
                }
            }
            // The density rates with them and without (a fresh `Rates` keeps nothing).
            let mut with = sim.rates.clone();
            let mut without = Rates::zeros(sim.particles.len());
            density_rates(sim, walls, &mut with);
            density_rates(sim, walls, &mut without);
            assert!(!without.kernel_cache.valid);
            let bits = |r: &Rates<2>| -> Vec<u64> {
                r.drho.iter().chain(&r.dp).map(|v| v.to_bits()).collect()
            };
            assert_eq!(bits(&with), bits(&without), "{} ({walls:?})", s.name);
            if walls == WallModelName::Dbc {
                // The wall rows were computed too (DBC walls evolve their density).
                let n = sim.particles.len();
                assert!(
                    (nf..n).any(|i| with.drho[i] != 0.0),
                    "{}: no wall density rate",
                    s.name
                );
            }
            // And the density pass read them: doubled values change its rates.
            let mut poisoned = sim.rates.clone();
            poisoned.kernel_cache.f.iter_mut().for_each(|f| *f *= 2.0);
            density_rates(sim, walls, &mut poisoned);
            assert_ne!(
                bits(&poisoned),
                bits(&without),
                "{} ({walls:?}): cache not read",
                s.name
            );
            kept_by.push(s.name);
        }
    }
    // Every library scheme but the one with a density by summation.
    assert_eq!(
        kept_by.len(),
        2 * (sph::schemes::library().len() - 1),
        "{kept_by:?}"
    );
}

/// Values kept for one pair list are never read with another: a shift (which moves the
/// particles after the momentum pass and renews the list) and a restore drop them.
#[test]
fn a_new_pair_list_drops_the_kept_kernel_values() {
    let mut spec = common::scene("dam_break");
    spec.discretisation.resolution = 20;
    let mut plain = spec.build().unwrap();
    plain.sim.step().unwrap();
    assert!(plain.sim.rates.kernel_cache.valid);
    let state = plain.sim.state();
    plain.sim.restore(state).unwrap();
    assert!(
        !plain.sim.rates.kernel_cache.valid,
        "a restore keeps old values"
    );
    plain.sim.step().unwrap();
    assert!(plain.sim.rates.kernel_cache.valid);

    let shifted: sph::scenes::spec::SceneSpec = toml::from_str(&format!(
        "{}\n[shifting]\n",
        sph::scenes::builtin::builtin("dam_break").unwrap()
    ))
    .unwrap();
    let mut shifted_spec = shifted;
    shifted_spec.discretisation.resolution = 20;
    let mut shifted = shifted_spec.build().unwrap();
    shifted.sim.step().unwrap();
    let cache = &shifted.sim.rates.kernel_cache;
    assert!(!cache.valid, "values kept across the shift's new pair list");
    // A run that shifts after every step does not keep values it would drop.
    assert!(
        !cache.keep && cache.f.is_empty(),
        "values kept for a shifted run"
    );
}
