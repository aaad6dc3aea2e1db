//! Unit tests of `sph::scenes::error_norms` (`src/scenes/error_norms.rs`), here so that the library is compiled once.

use sph::scenes::error_norms::*;
use sph_runtime::Particle;
use sph_runtime::{Particles, Vector2};

#[test]
fn norms_of_a_known_error() {
    // Two particles with exact speeds 1 and 3; the first is 10% slow, the second points
    // the wrong way at the right speed.
    let at = |x: f64, u: Vector2| Particle {
        x: Vector2::new(x, 0.0),
        u,
        rho: 1.0,
        p: 0.0,
        m: 1.0,
    };
    let p = Particles::new(
        &[
            at(0.0, Vector2::new(0.9, 0.0)),
            at(1.0, Vector2::new(0.0, 3.0)),
        ],
        &[],
    );
    let exact = |x: &Vector2| Vector2::new(1.0 + 2.0 * x.x, 0.0);
    let e = velocity_errors(&p, exact);
    let d2: f64 = 0.1 * 0.1 + 18.0;
    assert!((e.l2 - (d2 / 10.0).sqrt()).abs() < 1e-15);
    assert!((e.linf - 18f64.sqrt() / 3.0).abs() < 1e-15);
    assert!((e.speed_l1 - 0.1 / 4.0).abs() < 1e-15);
    assert!(velocity_errors(&p, |_| Vector2::zeros()).l2.is_nan());
}
