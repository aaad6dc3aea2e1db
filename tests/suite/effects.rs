//! Switching effects: a run with an effect off equals a run with its coefficient set to zero
//! (1e-13 relative over 100 steps), and the plan of a scene without viscosity contains no
//! viscosity term, no gather only viscosity needs, and no viscous time-step limit.

use crate::common;

use sph::scenes::spec::SceneSpec;
use sph_runtime::Particles;

/// Largest difference of `a` and `b` relative to the largest magnitude of `a`.
fn rel<'a, T: 'a>(
    a: &'a [T],
    b: &'a [T],
    norm: impl Fn(&T) -> f64,
    sub: impl Fn(&T, &T) -> f64,
) -> f64 {
    let scale = a
        .iter()
        .map(&norm)
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    a.iter().zip(b).map(|(x, y)| sub(x, y)).fold(0.0, f64::max) / scale
}

/// Runs `spec` for 100 steps; returns the particles and the time reached.
fn hundred_steps(spec: &SceneSpec) -> (Particles<2>, f64) {
    let mut scene = spec.build().unwrap_or_else(|e| panic!("{e}"));
    for _ in 0..100 {
        scene.sim.step().unwrap();
    }
    (scene.sim.particles.clone(), scene.sim.time())
}

/// Compares the run with `effect` off against the run with it on and `param = zero`.
fn off_equals_zero(
    scene: &str,
    effect: &str,
    on_extra: &[(&str, f64)],
    zero: &dyn Fn(&mut SceneSpec),
) {
    let mut base = common::scene(scene);
    for e in [
        "diffusion",
        "diffusion_fluid",
        "viscosity",
        "viscosity_morris",
    ] {
        base.scheme.set_effect(e, false);
    }
    for (k, v) in on_extra {
        base.scheme.params.insert(k.to_string(), *v);
    }
    let mut off = base.clone();
    off.scheme.set_effect(effect, false);
    let mut on = base.clone();
    on.scheme.set_effect(effect, true);
    zero(&mut on);
    let ((a, ta), (b, tb)) = (hundred_steps(&off), hundred_steps(&on));
    let dx = rel(&a.x, &b.x, |v| v.norm(), |v, w| (v - w).norm());
    let du = rel(&a.u, &b.u, |v| v.norm(), |v, w| (v - w).norm());
    let drho = rel(&a.rho, &b.rho, |v| v.abs(), |v, w| (v - w).abs());
    let moved = rel(
        &a.u,
        &vec![nalgebra::Vector2::zeros(); a.u.len()],
        |v| v.norm(),
        |v, w| (v - w).norm(),
    );
    println!(
        "{scene}, `{effect}` off vs coefficient 0, 100 steps: x {dx:.1e}, u {du:.1e}, rho {drho:.1e} relative; t {ta:.6e} vs {tb:.6e}"
    );
    assert!(moved > 0.0, "the fluid must move");
    assert_eq!(ta, tb, "the time steps differ");
    for (name, d) in [("x", dx), ("u", du), ("rho", drho)] {
        assert!(d <= 1e-13, "{scene} `{effect}`: {name} differs by {d:e}");
    }
}

#[test]
fn diffusion_off_equals_delta_zero() {
    off_equals_zero("dam_break", "diffusion", &[], &|s| {
        s.scheme.params.insert("delta".into(), 0.0);
    });
    off_equals_zero("dam_break", "diffusion_fluid", &[], &|s| {
        s.scheme.params.insert("delta".into(), 0.0);
    });
}

#[test]
fn viscosity_off_equals_nu_zero() {
    off_equals_zero("dam_break", "viscosity", &[("delta", 0.1)], &|s| {
        s.scheme.params.remove("alpha");
        s.scheme.params.insert("nu".into(), 0.0);
    });
    off_equals_zero("dam_break", "viscosity_morris", &[("delta", 0.1)], &|s| {
        s.scheme.params.remove("alpha");
        s.scheme.params.insert("nu".into(), 0.0);
    });
}

#[test]
fn gravity_off_equals_g_zero() {
    // The Taylor-Green box has no walls and needs no hydrostatic initial state.
    off_equals_zero("taylor_green", "gravity", &[], &|s| {
        s.fluid.gravity = Some(vec![0.0, 0.0]);
    });
}

#[test]
fn a_scene_without_viscosity_plans_no_viscosity() {
    let mut spec = common::scene("hydrostatic_tank");
    let all = spec.build().unwrap();
    let all = all
        .sim
        .scheme()
        .plan()
        .expect("a compiled scheme has a plan");
    spec.scheme.set_effect("viscosity", false);
    spec.scheme.params.remove("alpha");
    let scene = spec.build().unwrap();
    let plan = scene.sim.scheme().plan().unwrap();
    println!("{plan}");
    // The comparison is meaningful: with viscosity the momentum pass reads the walls' ghost
    // velocity, which only the viscous term needs.
    assert!(all.pass_effects_contain("viscosity"));
    assert!(all.passes.iter().any(|p| p.gathers.contains(&"ug_j")));
    assert!(!plan.effects.contains(&"viscosity"), "{:?}", plan.effects);
    assert!(plan.specialised);
    assert!(!plan.pass_effects_contain("viscosity"));
    assert!(!plan.text.contains("[viscosity]"), "{}", plan.text);
    for pass in plan.passes {
        assert!(!pass.gathers.contains(&"ug_j"), "{pass:?}");
    }
    let momentum = |p: &sph_runtime::plan_info::PlanInfo| {
        *p.passes.iter().find(|p| p.kind == "momentum").unwrap()
    };
    assert!(momentum(&plan).flops < momentum(&all).flops);
    assert!(momentum(&plan).bytes < momentum(&all).bytes);
    assert!(!scene.sim.scheme().reads_ghost_velocity());
    assert_eq!(scene.sim.scheme().kinematic_viscosity(), 0.0);
    assert!(scene.sim.dt_limits().viscous.is_infinite());
}
