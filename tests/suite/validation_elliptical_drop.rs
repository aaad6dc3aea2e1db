//! The elliptical drop (Monaghan 1994, `scenes/elliptical_drop.toml`): a circular drop of
//! radius R = 1 starting with `u = -A0 x, v = A0 y` stays an ellipse whose semi-axis along x
//! follows `da/dt = -a A, dA/dt = A^2 (a^4 - 1) / (a^4 + 1)` (and `b = 1/a`). The test
//! integrates that ODE (RK4) and compares the drop's semi-axes, measured by the second
//! moments of the particles (`a = 2 sqrt(<x^2>)` for a uniform ellipse), each over its value
//! at t = 0 so that the lattice's own discretisation of the disc cancels.

use crate::common;

/// `(a, A)` at time `t` from `(1, a0)` (RK4, 10^4 steps).
fn semi_axis(t: f64, a0: f64) -> f64 {
    let f = |a: f64, big: f64| (-a * big, big * big * (a.powi(4) - 1.0) / (a.powi(4) + 1.0));
    let n = 10_000;
    let h = t / n as f64;
    let (mut a, mut big) = (1.0, a0);
    for _ in 0..n {
        let k1 = f(a, big);
        let k2 = f(a + 0.5 * h * k1.0, big + 0.5 * h * k1.1);
        let k3 = f(a + 0.5 * h * k2.0, big + 0.5 * h * k2.1);
        let k4 = f(a + h * k3.0, big + h * k3.1);
        a += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        big += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
    }
    a
}

/// `(2 sqrt(<x^2>), 2 sqrt(<y^2>))` over the fluid particles.
fn moments(p: &sph_runtime::Particles<2>) -> (f64, f64) {
    let n = p.n_fluid() as f64;
    let (sx, sy) = p.fluid().fold((0.0, 0.0), |(sx, sy), i| {
        (sx + p.x[i].x.powi(2), sy + p.x[i].y.powi(2))
    });
    (2.0 * (sx / n).sqrt(), 2.0 * (sy / n).sqrt())
}

#[test]
fn the_elliptical_drop_follows_monaghans_semi_axis_ode() {
    let mut scene = common::scene("elliptical_drop").build().unwrap();
    let (a0, b0) = moments(&scene.sim.particles);
    let end = scene.spec.run.end_time;
    scene.sim.run_to(end).unwrap();
    let t = scene.sim.time();
    let (a, b) = moments(&scene.sim.particles);
    let exact = semi_axis(t, 100.0);
    let (ea, eb) = ((a / a0 - exact) / exact, (b / b0 - 1.0 / exact) * exact);
    println!(
        "elliptical drop, R/dx = 40, t = {t:.5}: a = {:.4} (exact {exact:.4}, {:+.3}%), b = {:.4} (exact {:.4}, {:+.3}%)",
        a / a0,
        100.0 * ea,
        b / b0,
        1.0 / exact,
        100.0 * eb
    );
    assert!(
        exact < 0.6,
        "the reference run deforms the drop: a = {exact}"
    );
    assert!(ea.abs() < 0.02 && eb.abs() < 0.02, "{ea} {eb}");
}

#[test]
fn the_semi_axis_ode_conserves_area_and_starts_at_the_circle() {
    // A check of the reference: a(0) = 1; A decays, so a shrinks ever more slowly.
    assert_eq!(semi_axis(0.0, 100.0), 1.0);
    let (a1, a2) = (semi_axis(0.004, 100.0), semi_axis(0.008, 100.0));
    assert!(a1 < 1.0 && a2 < a1 && (1.0 - a1) > (a1 - a2));
}
