//! The paper's §1 diffusion term as printed (coefficient c0, a length short) in SI units:
//! the run-time guard must stop the run with a report, not let it produce garbage.

use crate::common;

#[test]
fn printed_diffusion_in_metres_is_caught_by_the_guard() {
    let mut spec = common::scene("dam_break");
    // a = 0.1 m with a/dx = 50 gives dx = 0.002 m, as in the issue.
    spec.discretisation.resolution = 50;
    spec.scheme.set_effect("diffusion", false);
    spec.scheme.set_effect("diffusion_printed", true);
    spec.scheme.params.remove("delta");
    // The compiler refuses this term (a unit error, see tests/ui); the hand-written loop runs it.
    spec.scheme.implementation = sph::scenes::spec::Implementation::Loop;
    let mut scene = spec.build().unwrap();
    assert!((scene.dx - 0.002).abs() < 1e-12);
    let err = scene
        .sim
        .run_to(0.05)
        .expect_err("the printed term must blow up in SI units");
    println!("guard report: {err}");
    assert_eq!(err.field, "rho");
    assert!(err.step < 1000, "caught only at step {}", err.step);
    assert!(err.reason.contains("band"), "{}", err.reason);
    // The state kept is the last one that passed the guard.
    let good = scene.sim.last_good();
    assert!(good
        .rho
        .iter()
        .all(|r| (r / 1000.0 - 1.0).abs() <= 0.2 && r.is_finite()));

    // The corrected (Molteni–Colagrossi) form runs the same time span without complaint.
    let mut fixed = spec.clone();
    fixed.scheme.set_effect("diffusion_printed", false);
    fixed.scheme.set_effect("diffusion", true);
    fixed.scheme.params.insert("delta".into(), 0.1);
    fixed.build().unwrap().sim.run_to(0.05).unwrap();
}
