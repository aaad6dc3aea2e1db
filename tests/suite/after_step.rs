//! Post-step updates in the language: δ⁺ shifting written as `after_step x += ...` in the
//! `sun2017` block moves particles exactly as the runtime's hand-written `[shifting]` does
//! (Taylor–Green, 60 steps), and switching the effect off leaves them unshifted; its
//! `shifting_surface`, which reads the runtime's free-surface field, moves them as the
//! runtime's surface-aware shifting does (the free disc).

use crate::common;

use sph::scenes::spec::SceneSpec;

/// The Taylor–Green scene at 20², shifted by the runtime (`runtime`) or by the block's
/// `shifting` effect.
fn taylor_green(runtime: bool, effect: bool) -> SceneSpec {
    let mut spec = common::scene("taylor_green");
    spec.discretisation.resolution = 20;
    spec.scheme.name = if runtime { "mueller2024" } else { "sun2017" }.into();
    if !runtime {
        spec.shifting = None;
        if effect {
            spec.scheme.effects.push("shifting".into());
        }
    }
    spec
}

/// Positions after `steps` steps.
fn positions(spec: &SceneSpec, steps: usize) -> Vec<[f64; 2]> {
    let mut scene = spec.build().unwrap_or_else(|e| panic!("{e}"));
    for _ in 0..steps {
        scene.sim.step().unwrap_or_else(|e| panic!("{e}"));
    }
    let p = &scene.sim.particles;
    p.fluid().map(|i| [p.x[i][0], p.x[i][1]]).collect()
}

/// Largest distance between matching particles, over the box side (periodic images folded).
fn largest_gap(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    let fold = |d: f64| d - d.round();
    a.iter()
        .zip(b)
        .map(|(p, q)| fold(p[0] - q[0]).hypot(fold(p[1] - q[1])))
        .fold(0.0, f64::max)
}

#[test]
fn shifting_in_the_language_equals_the_runtime_shifting() {
    let steps = 60;
    let dx = taylor_green(true, false).dx();
    let runtime = positions(&taylor_green(true, false), steps);
    let language = positions(&taylor_green(false, true), steps);
    let unshifted = positions(&taylor_green(false, false), steps);
    let same = largest_gap(&runtime, &language) / dx;
    let moved = largest_gap(&runtime, &unshifted) / dx;
    println!(
        "after {steps} steps: language vs runtime shifting {same:.2e} dx; shifting vs none {moved:.2e} dx"
    );
    assert!(same < 1e-10, "the two shiftings differ by {same:e} dx");
    assert!(
        moved > 1e-4,
        "shifting moved particles by only {moved:e} dx"
    );
    // With the effect off the block is the paper's scheme without shifting.
    let mut plain = taylor_green(true, false);
    plain.shifting = None;
    let off = largest_gap(&positions(&plain, steps), &unshifted) / dx;
    println!("shifting off vs the paper's scheme unshifted: {off:.2e} dx");
    assert!(
        off < 1e-10,
        "an after-step effect switched off still moves particles: {off:e} dx"
    );
}

/// The shift moves particles after the pair list was made for them, and the list is then
/// brought up to date, so after every step the run's pair list is the one a fresh cell-list
/// search finds at the current positions — for the runtime's shifting and for the block's
/// `after_step`, with the Verlet search (the default) at a skin so thin (0.02 dx) that a
/// stale list shows within a few steps. Before, the list stayed that of the positions before
/// the shift, and the next step's density rate summed it: the runtime's shifting on this case
/// differed after steps 46, 47, 52 and 55–57 of 60.
#[test]
fn after_every_shifted_step_the_pair_list_is_that_of_the_positions() {
    use sph_runtime::kernel::SmoothingKernel;
    use sph_runtime::neighbours::{make_search, PairList, SearchKind};
    use sph_runtime::pair_pass::Execution;
    for runtime in [true, false] {
        let mut spec = taylor_green(runtime, true);
        spec.discretisation.resolution = 24;
        spec.discretisation.verlet_skin = Some(0.02);
        let mut scene = spec.build().unwrap_or_else(|e| panic!("{e}"));
        let mut fresh = make_search(
            SearchKind::Rebuild,
            scene.sim.kernel().support(),
            Execution::Serial,
        );
        let mut pairs = PairList::default();
        let mut stale = Vec::new();
        for step in 1..=60 {
            scene.sim.step().unwrap_or_else(|e| panic!("{e}"));
            fresh.update(&scene.sim.particles.x, &scene.sim.domain, &mut pairs);
            if scene.sim.pairs() != &pairs {
                stale.push(step);
            }
        }
        let by = if runtime { "runtime" } else { "language" };
        assert!(
            stale.is_empty(),
            "{by} shifting: the pair list is not that of the positions after steps {stale:?}"
        );
    }
}

/// The update after the pass costs a pair-list update (a Verlet filter) per step, so it is
/// made only when the block's `after_step` effect is on: `sun2017` with its shifting off
/// updates the list once per step (after the drift), as a scheme without `after_step` does;
/// with it on, twice.
#[test]
fn the_pair_list_is_updated_after_the_pass_only_when_it_moved_particles() {
    for (effect, per_step) in [(false, 1), (true, 2)] {
        let mut scene = taylor_green(false, effect)
            .build()
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(scene.sim.scheme().moves_after_step(), effect);
        scene.sim.reset_profile();
        for _ in 0..10 {
            scene.sim.step().unwrap_or_else(|e| panic!("{e}"));
        }
        assert_eq!(
            scene.sim.profile().searches,
            10 * per_step,
            "shifting effect {effect}"
        );
    }
}

/// The free disc (`scenes/rotating_free_disc.toml`, R/dx = 20, a free surface all round)
/// shifted by the runtime's surface-aware `[shifting]`, or by the block's `shifting_surface`
/// or blind `shifting` (`sun2017`), or not at all.
fn free_disc(shift: Option<&str>) -> SceneSpec {
    let mut spec = common::scene("rotating_free_disc");
    match shift {
        Some("runtime") => {}
        Some(effect) => {
            spec.scheme.name = "sun2017".into();
            spec.shifting = None;
            spec.scheme.effects.push(effect.into());
        }
        None => spec.shifting = None,
    }
    spec
}

/// Largest distance between matching particles, in a free domain.
fn largest_distance(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p[0] - q[0]).hypot(p[1] - q[1]))
        .fold(0.0, f64::max)
}

/// The block's `shifting_surface` reads the runtime's one free-surface detection
/// (`surface_i`, `normal_i`) and moves particles as the runtime's surface-aware shifting
/// does. Over a first step the two classify alike (the runtime classifies its first shift's
/// neighbours in a pass of its own), so they agree to round-off. Later the runtime reads its
/// neighbours' classes one step old, to save a pass, and the block the current ones; over
/// 40 steps of the disc no particle's refined class comes out differently, so they still
/// agree to round-off (measured 8e-15 dx), but a longer run may part them where a
/// neighbour changes class. The blind shift moves the surface particles, which the aware
/// ones leave in place.
#[test]
fn surface_aware_shifting_in_the_language_equals_the_runtime_one() {
    let dx = free_disc(None).dx();
    let run = |shift, steps| positions(&free_disc(shift), steps);
    let (runtime, language) = (run(Some("runtime"), 1), run(Some("shifting_surface"), 1));
    let (blind, unshifted) = (run(Some("shifting"), 1), run(None, 1));
    let same = largest_distance(&runtime, &language) / dx;
    let moved = largest_distance(&language, &unshifted) / dx;
    let surface = largest_distance(&language, &blind) / dx;
    println!(
        "first step: language vs runtime {same:.2e} dx; aware shift {moved:.2e} dx; aware vs blind {surface:.2e} dx"
    );
    assert!(
        same < 1e-12,
        "the two aware shiftings differ by {same:e} dx"
    );
    assert!(
        moved > 1e-6,
        "the aware shift moved particles by {moved:e} dx"
    );
    assert!(
        surface > 0.1 * moved,
        "aware and blind shifts differ by only {surface:e} dx (shift {moved:e} dx)"
    );
    let steps = 40;
    let (runtime, language) = (
        run(Some("runtime"), steps),
        run(Some("shifting_surface"), steps),
    );
    let unshifted = run(None, steps);
    let lag = largest_distance(&runtime, &language) / dx;
    let moved = largest_distance(&language, &unshifted) / dx;
    println!("after {steps} steps: language vs runtime {lag:.2e} dx; aware shift {moved:.2e} dx");
    assert!(
        lag < 1e-12,
        "after {steps} steps the two aware shiftings differ by {lag:e} dx (shift {moved:e} dx)"
    );
    assert!(
        moved > 1e-3,
        "the aware shift moved particles by {moved:e} dx"
    );
}
