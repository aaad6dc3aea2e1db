//! Couette flow start-up (`scenes/couette.toml`): the plate at y = 0 starts moving at U, the
//! plate at y = H rests, x is periodic. The transient has the series solution
//!
//! ```text
//! u(y, t) = U (1 - y/H) - (2U/pi) sum_n sin(n pi y/H) exp(-n^2 pi^2 nu t / H^2) / n.
//! ```
//!
//! The velocity error is the relative L2 over the fluid particles,
//! `sqrt(sum_i (u_i - u(y_i, t))^2 / sum_i u(y_i, t)^2)` (x components; the y components
//! enter the numerator too).

use crate::common;
use std::f64::consts::PI;

/// The series solution at height `y` and time `t` (U = H = 1).
fn couette(y: f64, t: f64, nu: f64) -> f64 {
    let transient: f64 = (1..=200)
        .map(|n| {
            let n = n as f64;
            (n * PI * y).sin() * (-(n * PI).powi(2) * nu * t).exp() / n
        })
        .sum();
    1.0 - y - 2.0 / PI * transient
}

#[test]
fn couette_start_up_follows_the_series_solution_with_a_moving_adami_wall() {
    let mut scene = common::scene("couette").build().unwrap();
    let nu = 0.1;
    let mut errors = Vec::new();
    for t in [0.1 / nu, 1.0 / nu] {
        scene.sim.run_to(t).unwrap();
        let p = &scene.sim.particles;
        let time = scene.sim.time();
        let (mut num, mut den) = (0.0, 0.0);
        for i in p.fluid() {
            let exact = couette(p.x[i].y, time, nu);
            num += (p.u[i].x - exact).powi(2) + p.u[i].y.powi(2);
            den += exact * exact;
        }
        let error = (num / den).sqrt();
        println!(
            "couette at t = {time:.3} (t nu/H^2 = {:.3}), H/dx = 20: velocity L2 error {:.3}%",
            time * nu,
            100.0 * error
        );
        errors.push(error);
    }
    assert!(
        errors[0] < 0.02,
        "t = 0.1 H^2/nu: {:.3}%",
        100.0 * errors[0]
    );
    assert!(errors[1] < 0.01, "steady: {:.3}%", 100.0 * errors[1]);
    // The moving plate has travelled U t through the periodic axis and is still a plate.
    let p = &scene.sim.particles;
    let plate: Vec<usize> = p.walls().filter(|&w| p.x[w].y < 0.0).collect();
    assert_eq!(plate.len(), 60);
    assert!(plate
        .iter()
        .all(|&w| p.u[w].x == 1.0 && (0.0..=0.5).contains(&p.x[w].x)));
}

#[test]
fn the_series_solution_starts_at_rest_and_ends_linear() {
    // A check of the reference itself: at t = 0 the fluid is at rest inside the gap, and for
    // large t the profile is the straight line between the plates.
    // (200 terms: the partial sums of sin(n pi y)/n converge like 1/(200 pi y) at t = 0.)
    for y in [0.25, 0.5, 0.75] {
        assert!(
            couette(y, 0.0, 0.1).abs() < 0.01,
            "{}",
            couette(y, 0.0, 0.1)
        );
        assert!((couette(y, 100.0, 0.1) - (1.0 - y)).abs() < 1e-12);
    }
}
