//! Taylor–Green vortex (Re = 100, 50 x 50, t = 1) against the analytic decay.
//!
//! Acceptance: with δ⁺ shifting, max |u| within 5% of `U e^{-8 pi^2 t / Re}` AND the relative
//! L2 error of the velocity field below 5%. The paper's scheme without shifting is run too;
//! its error is printed and must be large (particles string up at the saddle points).

use crate::common;

use sph::scenes::taylor_green::TaylorGreen;

fn run(shifting: bool) -> (f64, f64) {
    let mut spec = common::scene("taylor_green");
    if !shifting {
        spec.shifting = None;
    }
    let mut scene = spec.build().unwrap();
    scene.sim.run_to(1.0).unwrap();
    let tg = TaylorGreen {
        length: 1.0,
        u0: 1.0,
        nu: 0.01,
        rho0: 1.0,
    };
    let t = scene.sim.time();
    (
        tg.max_speed_ratio(&scene.sim.particles, t) - 1.0,
        tg.l2_error(&scene.sim.particles, t),
    )
}

#[test]
fn analytic_decay_matches_the_reference_table() {
    let tg = TaylorGreen {
        length: 1.0,
        u0: 1.0,
        nu: 0.01,
        rho0: 1.0,
    };
    for row in common::reference_csv("tgv_re100_decay_analytic.csv") {
        assert!(
            (tg.max_speed(row[0]) - row[1]).abs() < 1e-8,
            "t = {}",
            row[0]
        );
    }
}

#[test]
fn shifting_keeps_the_decay_within_five_percent() {
    let (umax, l2) = run(true);
    let (umax_plain, l2_plain) = run(false);
    println!(
        "taylor_green with shifting:    max|u| error {:+.2}%, L2 {:.2}%",
        100.0 * umax,
        100.0 * l2
    );
    println!(
        "taylor_green without shifting: max|u| error {:+.2}%, L2 {:.2}%",
        100.0 * umax_plain,
        100.0 * l2_plain
    );
    assert!(umax.abs() < 0.05, "max |u| off by {umax}");
    assert!(l2 < 0.05, "L2 error {l2}");
    // The unshifted scheme fails badly (a check before this project started measured -46% to
    // -65% of max |u| at t = 1); shifting is what fixes it.
    assert!(
        umax_plain < -0.2 && l2_plain > 0.2,
        "without shifting: {umax_plain}, {l2_plain}"
    );
}
