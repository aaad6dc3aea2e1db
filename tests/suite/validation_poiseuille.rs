//! Poiseuille flow against the series solution of Morris et al. (1997).
//!
//! Acceptance: with Adami walls (and the Morris viscous operator) the steady profile is
//! within 2% (relative L2) of the series and within 5% at t = 0.1 L^2/nu. The DBC-wall and
//! paper-viscosity figures are measured and printed beside it.

use crate::common;

use sph::scenes::poiseuille_profile::PoiseuilleSeries;
use sph::scenes::spec::{SceneSpec, WallModelName, Walls};

/// Runs the channel and returns the profile errors at t = 0.1 L^2/nu and t = L^2/nu.
fn errors(spec: &SceneSpec) -> (f64, f64) {
    let (early, steady, _) = common::poiseuille_errors(&mut spec.build().unwrap());
    (early, steady)
}

#[test]
fn series_matches_the_reference_table() {
    // Our series against the independently computed table in tests/data.
    let s = PoiseuilleSeries {
        width: 1e-3,
        force: 2e-4,
        nu: 1e-6,
        dx: 5e-5,
        layers: 20,
    };
    let times = [0.0225, 0.045, 0.1125, 0.225, 1.0];
    for row in common::reference_csv("poiseuille_morris1997_series.csv") {
        let y = row[0] * 1e-3;
        for (k, t) in times.iter().enumerate() {
            assert!(
                (s.velocity(y, *t) - row[k + 1]).abs() < 1e-11,
                "y/L={} t={t}",
                row[0]
            );
        }
        assert!((s.velocity(y, 1e3) - row[6]).abs() < 1e-12);
    }
}

#[test]
fn adami_walls_and_morris_viscosity_match_the_series() {
    let spec = common::scene("poiseuille");
    let (early, steady, centre) = common::poiseuille_errors(&mut spec.build().unwrap());
    println!(
        "poiseuille Adami + Morris: L2 error {early:.4} at t = 0.1 L^2/nu, {steady:.4} steady; centre-line velocity {:+.2}% off the series",
        100.0 * centre
    );
    assert!(
        centre.abs() < 0.02,
        "centre-line velocity {centre} off the series"
    );

    let mut dbc = spec.clone();
    dbc.walls = Some(Walls {
        model: WallModelName::Dbc,
    });
    let mut paper = spec.clone();
    paper.scheme.set_effect("viscosity_morris", false);
    paper.scheme.set_effect("viscosity", true);
    let mut both = dbc.clone();
    both.scheme.set_effect("viscosity_morris", false);
    both.scheme.set_effect("viscosity", true);
    let mut others = Vec::new();
    for (name, s) in [
        ("DBC + Morris", &dbc),
        ("Adami + paper viscosity", &paper),
        ("DBC + paper viscosity (as printed)", &both),
    ] {
        let (e, st) = errors(s);
        println!("poiseuille {name}: L2 error {e:.4} at t = 0.1 L^2/nu, {st:.4} steady");
        others.push(st);
    }
    assert!(steady < 0.02, "steady profile error {steady} (bound 2%)");
    assert!(
        early < 0.05,
        "profile error at t = 0.1 L^2/nu {early} (bound 5%)"
    );
    // Each fix must buy accuracy: every other combination is worse in the steady state.
    assert!(others.iter().all(|&e| e > steady), "{others:?} vs {steady}");
}
