//! Post-step updates in the language: δ⁺ shifting written as `after_step x += ...` in the
//! `sun2017` block moves particles exactly as the runtime's hand-written `[shifting]` does
//! (Taylor–Green, 60 steps), and switching the effect off leaves them unshifted.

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
