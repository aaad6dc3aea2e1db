//! The lid-driven cavity at Re = 100 (`scenes/lid_driven_cavity.toml`, 50 x 50 fluid
//! particles, a sliding lid, background pressure pb = 5 set through the initial density)
//! with and without δ⁺ shifting, and with shifting's `correct_density`. The issue asks
//! shifting to keep the closed box's fluid volume `sum m/rho` within 0.2% and its mean
//! density within 0.5% over 20 time units: **not met** (see `sph_runtime::shifting`).
//! Without shifting the box holds both; with it the volume drifts, as measured here (a
//! limitation stated in the README). Each run is also compared with Ghia, Ghia & Shin's
//! centreline velocities (1982, J. Comput. Phys. 48:387, Table I, Re = 100).

use crate::common;
use sph_runtime::kernel::SmoothingKernel;

/// Ghia et al. (1982), Table I at Re = 100: `(y, u/U)` on the vertical centreline `x = L/2`,
/// the stations strictly inside the box.
const GHIA_U_RE100: [(f64, f64); 15] = [
    (0.9766, 0.84123),
    (0.9688, 0.78871),
    (0.9609, 0.73722),
    (0.9531, 0.68717),
    (0.8516, 0.23151),
    (0.7344, 0.00332),
    (0.6172, -0.13641),
    (0.5000, -0.20581),
    (0.4531, -0.21090),
    (0.2813, -0.15662),
    (0.1719, -0.10150),
    (0.1016, -0.06434),
    (0.0703, -0.04775),
    (0.0625, -0.04192),
    (0.0547, -0.03717),
];

/// The RMS over Ghia's stations of the Shepard-interpolated `u` at `(L/2, y)` minus Ghia's,
/// over `U` (L = U = 1 in the scene).
fn ghia_rms(sim: &sph_runtime::Simulation<2>) -> f64 {
    let p = &sim.particles;
    let k = sim.kernel();
    let sum: f64 = (GHIA_U_RE100.iter())
        .map(|&(y, u_ref)| {
            let at = sph_runtime::Vector2::new(0.5, y);
            let (mut num, mut den) = (0.0, 0.0);
            for i in p.fluid() {
                let w = k.w((p.x[i] - at).norm_squared()) * p.volume(i);
                num += w * p.u[i].x;
                den += w;
            }
            (num / den - u_ref).powi(2)
        })
        .sum();
    (sum / GHIA_U_RE100.len() as f64).sqrt()
}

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
    /// The centreline's RMS difference from Ghia et al., over `U`.
    ghia: f64,
}

/// Shifting in the runs: none, the scene's, or the scene's with `correct_density`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shift {
    Off,
    On,
    Corrected,
}

fn run(shifting: Shift, end: f64) -> Sample {
    let mut spec = common::scene("lid_driven_cavity");
    match shifting {
        Shift::Off => spec.shifting = None,
        Shift::On => {}
        Shift::Corrected => spec.shifting.as_mut().unwrap().correct_density = true,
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
        ghia: ghia_rms(&scene.sim),
    };
    println!(
        "lid-driven cavity, 50^2, shifting {shifting:?}, t = {:.2}: volume {:+.3}%, mean density {:+.3}%, kinetic energy {:.5}, mean u top {:+.3} return band {:+.3}, centreline u vs Ghia et al. RMS {:.2}% of U",
        s.t,
        100.0 * s.volume,
        100.0 * s.density,
        s.kinetic,
        s.top_u,
        s.return_u,
        100.0 * s.ghia
    );
    s
}

#[test]
fn the_sliding_lid_drives_the_cavity_and_shifting_drifts_its_volume() {
    let still = run(Shift::Off, 2.0);
    // The lid drives one clockwise vortex: the fluid follows it along the top and returns
    // below the centre.
    assert!(still.top_u > 0.1 && still.return_u < -0.02, "{still:?}");
    assert!(still.kinetic > 0.01, "{still:?}");
    // Without shifting the closed box keeps its volume and mean density (measured +0.02%).
    assert!(still.volume.abs() < 0.002, "{still:?}");
    assert!(still.density.abs() < 0.005, "{still:?}");
    // With δ⁺ shifting the volume drifts (measured -0.51% at t = 2): the limitation.
    let shifted = run(Shift::On, 2.0);
    assert!(
        (-0.01..-0.0025).contains(&shifted.volume),
        "shifting's volume drift changed: {shifted:?}"
    );
    // With `correct_density` each density follows its kernel sum through the shift
    // (measured +0.13% at t = 2, within the 0.2% this early).
    let corrected = run(Shift::Corrected, 2.0);
    assert!(corrected.volume.abs() < 0.002, "{corrected:?}");
}

#[test]
#[ignore = "long tier: three 20-time-unit cavity runs (about 4 minutes)"]
fn over_twenty_time_units_shifting_drifts_the_volume_and_the_kinetic_energy() {
    let still = run(Shift::Off, 20.0);
    let shifted = run(Shift::On, 20.0);
    let corrected = run(Shift::Corrected, 20.0);
    // Without shifting: the bounds hold (measured -0.09%).
    assert!(still.volume.abs() < 0.002, "{still:?}");
    assert!(still.density.abs() < 0.005, "{still:?}");
    // Plain shifting, measured: volume -2.54%, kinetic energy 0.78 of the unshifted run's.
    assert!((-0.03..-0.01).contains(&shifted.volume), "{shifted:?}");
    let ratio = shifted.kinetic / still.kinetic;
    assert!(
        (0.65..0.85).contains(&ratio),
        "kinetic energy ratio {ratio}"
    );
    // With `correct_density`, measured: volume +0.76% (the drift's sign turned, its size
    // a third), kinetic energy 1.08 of the unshifted run's.
    assert!((0.004..0.012).contains(&corrected.volume), "{corrected:?}");
    let ratio = corrected.kinetic / still.kinetic;
    assert!((1.0..1.2).contains(&ratio), "kinetic energy ratio {ratio}");
    // Against Ghia et al.'s centreline (measured RMS 8.65% no shifting, 8.70% shifting,
    // 8.46% corrected): all within 11%, and the corrected run closer than plain shifting.
    for s in [&still, &shifted, &corrected] {
        assert!(s.ghia < 0.11, "{s:?}");
    }
    assert!(corrected.ghia < shifted.ghia, "{corrected:?} {shifted:?}");
}

/// The fluid's volume `sum m/rho` over its initial value, minus 1, in the periodic
/// Taylor–Green box (`scenes/taylor_green.toml`, 50², shifting on) at `t`.
fn taylor_green_volume(correct_density: bool, t: f64) -> f64 {
    let mut spec = common::scene("taylor_green");
    spec.shifting.as_mut().unwrap().correct_density = correct_density;
    let mut scene = spec.build().unwrap();
    let volume = |p: &sph_runtime::Particles<2>| p.fluid().map(|i| p.volume(i)).sum::<f64>();
    let v0 = volume(&scene.sim.particles);
    scene.sim.run_to(t).unwrap();
    volume(&scene.sim.particles) / v0 - 1.0
}

#[test]
fn in_a_periodic_box_the_corrected_shift_keeps_the_volume() {
    // As the initial lattice relaxes under shifting the kernel sums fall and the volume
    // with them (measured -0.70% at t = 0.25); following the kernel sums keeps it
    // (measured -0.005%).
    let plain = taylor_green_volume(false, 0.25);
    let corrected = taylor_green_volume(true, 0.25);
    println!(
        "Taylor-Green 50^2 with shifting, t = 0.25: volume {:+.3}%, with correct_density {:+.3}%",
        100.0 * plain,
        100.0 * corrected
    );
    assert!((-0.01..-0.005).contains(&plain), "{plain}");
    assert!(corrected.abs() < 0.0005, "{corrected}");
}
