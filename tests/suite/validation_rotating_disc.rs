//! A fluid disc in solid-body rotation inside a rotating circular wall
//! (`scenes/rotating_disc.toml`): `u = Omega x r` is an exact solution for any viscosity, so
//! after one revolution the fluid must still be in it. The error is the RMS over the fluid
//! particles of `|u_i - Omega x x_i|`, over `Omega R`; the largest one is printed too.

use crate::common;
use sph_runtime::Vector2;

#[test]
fn a_disc_in_a_rotating_ring_stays_in_solid_body_rotation_for_a_revolution() {
    let mut scene = common::scene("rotating_disc").build().unwrap();
    let (omega, radius) = (1.0, 1.0);
    let end = 2.0 * std::f64::consts::PI / omega;
    scene.sim.run_to(end).unwrap();
    let p = &scene.sim.particles;
    let exact = |x: Vector2| Vector2::new(-omega * x.y, omega * x.x);
    let errors: Vec<f64> = p
        .fluid()
        .map(|i| (p.u[i] - exact(p.x[i])).norm() / (omega * radius))
        .collect();
    let rms = (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt();
    let max = errors.iter().copied().fold(0.0, f64::max);
    println!(
        "rotating disc, R/dx = 20, after one revolution: velocity error RMS {:.3}%, max {:.3}% of Omega R",
        100.0 * rms,
        100.0 * max
    );
    assert!(rms < 0.02, "RMS {:.3}%", 100.0 * rms);
    // The ring turned with the fluid: every wall particle is back near where it started,
    // at its radius, moving at Omega r.
    for w in p.walls() {
        let r = p.x[w].norm();
        assert!((1.0..1.2).contains(&r), "wall particle at r = {r}");
        assert!((p.u[w] - exact(p.x[w])).norm() < 1e-9);
    }
    // No fluid particle has left the ring.
    let r_max = p.fluid().map(|i| p.x[i].norm()).fold(0.0, f64::max);
    assert!(
        r_max < radius + 0.5 * scene.dx,
        "a fluid particle at r = {r_max}"
    );
}
