//! A drop at rest in a central force field `f = -k r` (`scenes/central_force_drop.toml`,
//! R = 1, k = 1, rho0 = 1): a position-dependent body force (`fluid.force`). The equilibrium
//! is `u = 0`, `p = rho0 k (R^2 - r^2) / 2`.
//!
//! Measured at t sqrt(k) = 20, the scene's R/dx = 40: the largest speed over `sqrt(k) R`
//! (0.544%, bound 1%: met), and the RMS of the pressure error over `rho0 k R^2 / 2` at the
//! particles deeper than the kernel's reach (2h) below the surface (1.015%, bound 2%: met).
//! The error is mostly a bias: the interior pressure drifts low after t sqrt(k) ≈ 10, as
//! Molteni–Colagrossi diffusion acts on the equilibrium's density gradient (the drop's
//! hydrostatic `rho`, which that diffusion does not know). The drift is proportional to the
//! diffusion's `delta h c0`, so it halves with `h`: at R/dx = 20 the same run ends 2.26% off
//! (above the bound), which the test also measures.

use crate::common;
use sph_runtime::kernel::SmoothingKernel;

/// The drop at `resolution`, run to the scene's end: (max |u| over `sqrt(k) R`, the interior
/// pressure's RMS error over `rho0 k R^2 / 2`), printed.
fn drop_at_rest(resolution: usize) -> (f64, f64) {
    let mut spec = common::scene("central_force_drop");
    spec.discretisation.resolution = resolution;
    let mut scene = spec.build().unwrap();
    let end = scene.spec.run.end_time;
    scene.sim.run_to(end).unwrap();
    let p = &scene.sim.particles;
    let reach = scene.sim.kernel().support();
    let exact = |r2: f64| 0.5 * (1.0 - r2);
    let inner: Vec<usize> = p.fluid().filter(|&i| p.x[i].norm() < 1.0 - reach).collect();
    let rms = (inner
        .iter()
        .map(|&i| (p.p[i] - exact(p.x[i].norm_squared())).powi(2))
        .sum::<f64>()
        / inner.len() as f64)
        .sqrt()
        / 0.5;
    let u_max = p.fluid().map(|i| p.u[i].norm()).fold(0.0, f64::max);
    println!(
        "central-force drop, R/dx = {resolution}, t sqrt(k) = {end}: max |u| {:.3}% of sqrt(k) R, interior pressure RMS {:.3}% of rho k R^2 / 2",
        100.0 * u_max,
        100.0 * rms
    );
    // The force holds the drop together: no particle has moved out of it.
    assert!(p.fluid().all(|i| p.x[i].norm() < 1.0));
    (u_max, rms)
}

#[test]
#[ignore = "long tier: the drop at R/dx = 40 to t sqrt(k) = 20 (about 3 minutes)"]
fn at_the_scenes_resolution_the_drop_meets_the_bounds() {
    let resolution = common::scene("central_force_drop")
        .discretisation
        .resolution;
    let (u_max, rms) = drop_at_rest(resolution);
    // Measured 0.544% and 1.015% at the scene's R/dx = 40.
    assert!(u_max < 0.01, "max |u| {u_max}");
    assert!(rms < 0.02, "interior pressure RMS {:.3}%", 100.0 * rms);
}

#[test]
fn a_drop_in_a_central_force_stays_at_rest() {
    // The fast tier's version, at half the scene's resolution, where the diffusion's drift
    // is twice as large: measured 0.127% and 2.26% (above the 2%, which the scene's
    // R/dx = 40 meets: the long tier's test above).
    let resolution = common::scene("central_force_drop")
        .discretisation
        .resolution;
    let (u_coarse, rms_coarse) = drop_at_rest(resolution / 2);
    assert!(u_coarse < 0.01, "max |u| {u_coarse}");
    assert!(
        (0.02..0.025).contains(&rms_coarse),
        "interior pressure RMS at R/dx = {}: {:.3}%",
        resolution / 2,
        100.0 * rms_coarse
    );
}

/// The drop released from rest at zero pressure (not in equilibrium) falls in, overshoots and
/// breathes: energy moves between the force's potential, the motion and the compression.
/// With the potential `k r^2 / 2` (`fluid.force_potential`) the total `E` may only fall
/// (viscosity and diffusion dissipate); without it, kinetic plus elastic energy alone rises
/// far above its start, so the potential is what makes the balance close.
#[test]
fn the_central_forces_potential_closes_the_energy_balance() {
    let mut spec = common::scene("central_force_drop");
    // The energy balance, not the resolution, is under test: the coarse drop suffices.
    spec.discretisation.resolution = 20;
    spec.geometry.bodies[0].pressure = None;
    let mut scene = spec.build().unwrap();
    let e0 = scene.sim.energy().expect("the field has a potential");
    // The largest gain of E, and the largest energy the motion and compression took from
    // the potential (kinetic + elastic above their start).
    let (mut gain, mut exchanged): (f64, f64) = (f64::NEG_INFINITY, 0.0);
    let mut t = 0.0;
    while t < 3.0 {
        t += 0.1;
        scene.sim.run_to(t).unwrap();
        let e = scene.sim.energy().unwrap();
        gain = gain.max(e.total() - e0.total());
        exchanged = exchanged.max(e.kinetic + e.elastic - e0.kinetic - e0.elastic);
    }
    println!(
        "central-force drop released at p = 0, t sqrt(k) <= 3: kinetic + elastic took up to {exchanged:.4e} from the potential; E rose at most {gain:.3e} ({:.3}% of that)",
        100.0 * gain / exchanged
    );
    assert!(exchanged > 0.0);
    assert!(
        gain <= 0.01 * exchanged,
        "E rose by {gain:e}, {:.2}% of the {exchanged:e} exchanged",
        100.0 * gain / exchanged
    );
}

#[test]
fn the_energy_check_needs_a_potential() {
    let mut spec = common::scene("central_force_drop");
    spec.fluid.force_potential = None;
    spec.monitor.max_energy_growth = Some(0.01);
    let err = spec.build().err().expect("refused").to_string();
    assert!(
        err.contains("the energy check needs the force field's potential"),
        "{err}"
    );
}
