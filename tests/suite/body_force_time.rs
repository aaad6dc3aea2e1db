//! The body force is taken at the time the rates belong to. An isolated particle (no
//! neighbours, so only the body force acts) under gravity ramped in with the smooth factor
//! `f(t)` gains, over a kick-drift-kick step, `dt/2 (f(t_n) + f(t_{n+1})) g`: the closing
//! momentum evaluation is at the step's end. It took `f(t_n)` there (issue 16), so the first
//! step from rest gained nothing.

use sph::schemes::{Mueller2024, Mueller2024Params};
use sph_runtime::body_force::BodyForce;
use sph_runtime::timestep::TimestepConfig;
use sph_runtime::{Domain, Particle, Particles, Simulation, SimulationConfig, Vector2};

#[test]
fn a_ramped_body_force_is_taken_at_the_end_of_a_kick_drift_kick_step() {
    let (dx, dt, ramp) = (0.01, 1e-4, 2e-3);
    let params = Mueller2024Params::from_fn(crate::common::test_param).unwrap();
    let scheme = Mueller2024::<2>::new(1.3 * dx, params)
        .with_effects(&["gravity"])
        .unwrap();
    let particle = Particle {
        x: Vector2::new(0.5, 0.5),
        u: Vector2::zeros(),
        rho: 1000.0,
        p: 0.0,
        m: 1000.0 * dx * dx,
    };
    let mut config = SimulationConfig::new(dx);
    config.timestep = TimestepConfig {
        fixed: Some(dt),
        ..TimestepConfig::default()
    };
    let force = BodyForce {
        g: Vector2::new(0.0, -9.81),
        ramp_time: ramp,
    };
    config.body_force = force;
    let mut sim = Simulation::new(
        Particles::new(&[particle], &[]),
        Domain::new(Vector2::zeros(), Vector2::new(1.0, 1.0)),
        Box::new(scheme),
        config,
    )
    .unwrap();
    let mut expected = 0.0;
    for n in 0..30 {
        let t = n as f64 * dt;
        sim.step().unwrap();
        expected += 0.5 * dt * (force.at(t).y + force.at(t + dt).y);
        let u = sim.particles.u[0].y;
        assert!(
            (u - expected).abs() <= 1e-12 * expected.abs(),
            "step {}: u = {u}, the trapezoid rule gives {expected}",
            n + 1
        );
    }
}
