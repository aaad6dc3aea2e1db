//! Unit tests of `sph::study::case` (`src/study/case.rs`), here so that the library is compiled once.

use sph::scenes::spec::SceneSpec;
use sph::study::case::*;

#[test]
fn every_case_has_a_scene_with_its_measure_and_a_known_headline() {
    for c in CASES {
        let spec = SceneSpec::builtin(c.scene).unwrap();
        assert!((c.time_unit)(&spec) > 0.0, "{}", c.name);
        let mut spec = spec;
        spec.discretisation.resolution = 10;
        if c.name == "taylor_green" {
            spec.discretisation.resolution = 16;
        }
        let scene = spec.build().unwrap();
        let obs = (c.observer)(&scene);
        let errors = obs.finish(&scene.sim);
        assert!(
            sph::study::metric::metric(c.headline).is_some(),
            "{}",
            c.name
        );
        if c.name != "dam_break" {
            // No history yet for the surge front; every other case measures its state.
            assert!(errors.get(c.headline).is_some(), "{}", c.name);
        }
    }
}

#[test]
fn the_initial_taylor_green_field_is_exact() {
    let mut spec = SceneSpec::builtin("taylor_green").unwrap();
    spec.discretisation.resolution = 16;
    let scene = spec.build().unwrap();
    let e = (CASES[0].observer)(&scene).finish(&scene.sim);
    assert!(e.get("u_l2").unwrap() < 1e-14);
    assert!(e.get("speed_l1").unwrap() < 1e-14);
}

#[test]
fn slope_of_a_line() {
    let pts: Vec<(f64, f64)> = (0..5).map(|k| (k as f64, 3.0 - 2.0 * k as f64)).collect();
    assert!((least_squares_slope(&pts).unwrap() + 2.0).abs() < 1e-14);
    assert_eq!(least_squares_slope(&pts[..1]), None);
}
