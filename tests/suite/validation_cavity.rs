//! The lid-driven cavity at Re = 100 (`scenes/lid_driven_cavity.toml`, 50 x 50 fluid
//! particles, a sliding lid, background pressure pb = 5 set through the initial density)
//! with and without δ⁺ shifting. The issue asks shifting to keep the closed box's fluid
//! volume `sum m/rho` within 0.2% and its mean density within 0.5% over 20 time units:
//! **not met** (see `sph_runtime::shifting`). Without shifting the box holds both; with it
//! the volume drifts, as measured here (a limitation stated in the README).

use crate::common;

/// One state of a run: volume over the initial volume minus 1, mean density over the
/// initial mean minus 1, kinetic energy, and the mean x velocity in the top fifth and in the
/// band 0.3 < y < 0.6 where the vortex returns (Ghia et al. 1982: u is most negative near y = 0.45).
#[derive(Clone, Copy, Debug)]
struct Sample {
    t: f64,
    volume: f64,
    density: f64,
    kinetic: f64,
    top_u: f64,
    return_u: f64,
}

fn run(shifting: bool, end: f64) -> Sample {
    let mut spec = common::scene("lid_driven_cavity");
    if !shifting {
        spec.shifting = None;
    }
    let mut scene = spec.build().unwrap();
    let totals = |p: &sph_runtime::Particles<2>| {
        let volume: f64 = p.fluid().map(|i| p.m[i] / p.rho[i]).sum();
        let rho = p.fluid().map(|i| p.rho[i]).sum::<f64>() / p.n_fluid() as f64;
        (volume, rho)
    };
    let (v0, rho0) = totals(&scene.sim.particles);
    scene.sim.run_to(end).unwrap();
    let p = &scene.sim.particles;
    let (v, rho) = totals(p);
    let mean_u = |lo: f64, hi: f64| {
        let row: Vec<f64> = p
            .fluid()
            .filter(|&i| (lo..hi).contains(&p.x[i].y))
            .map(|i| p.u[i].x)
            .collect();
        row.iter().sum::<f64>() / row.len() as f64
    };
    let s = Sample {
        t: scene.sim.time(),
        volume: v / v0 - 1.0,
        density: rho / rho0 - 1.0,
        kinetic: p.kinetic_energy(),
        top_u: mean_u(0.8, 1.0),
        return_u: mean_u(0.3, 0.6),
    };
    println!(
        "lid-driven cavity, 50^2, shifting {shifting}, t = {:.2}: volume {:+.3}%, mean density {:+.3}%, kinetic energy {:.5}, mean u top {:+.3} return band {:+.3}",
        s.t,
        100.0 * s.volume,
        100.0 * s.density,
        s.kinetic,
        s.top_u,
        s.return_u
    );
    s
}

#[test]
fn the_sliding_lid_drives_the_cavity_and_shifting_drifts_its_volume() {
    let still = run(false, 2.0);
    // The lid drives one clockwise vortex: the fluid follows it along the top and returns
    // below the centre.
    assert!(still.top_u > 0.1 && still.return_u < -0.02, "{still:?}");
    assert!(still.kinetic > 0.01, "{still:?}");
    // Without shifting the closed box keeps its volume and mean density (measured +0.02%).
    assert!(still.volume.abs() < 0.002, "{still:?}");
    assert!(still.density.abs() < 0.005, "{still:?}");
    // With δ⁺ shifting the volume drifts (measured -0.59% at t = 2): the limitation.
    let shifted = run(true, 2.0);
    assert!(
        (-0.01..-0.0025).contains(&shifted.volume),
        "shifting's volume drift changed: {shifted:?}"
    );
}

#[test]
#[ignore = "long tier: two 20-time-unit cavity runs (about 3 minutes)"]
fn over_twenty_time_units_shifting_loses_volume_and_kinetic_energy() {
    let still = run(false, 20.0);
    let shifted = run(true, 20.0);
    // Measured: no shifting -0.10%; shifting -1.50% and 14% less kinetic energy.
    assert!(still.volume.abs() < 0.002, "{still:?}");
    assert!(still.density.abs() < 0.005, "{still:?}");
    assert!((-0.03..-0.01).contains(&shifted.volume), "{shifted:?}");
    let ratio = shifted.kinetic / still.kinetic;
    assert!(
        (0.75..0.95).contains(&ratio),
        "kinetic energy ratio {ratio}"
    );
}
