//! Unit tests of `sph::study::case` (`src/study/case.rs`), here so that the library is compiled once.

use sph::scenes::spec::SceneSpec;
use sph::study::case::*;
use sph::study::metric::Errors;

/// A resolution at which `c`'s scene builds cheaply (a 3D periodic axis must hold twice the
/// kernel's reach: Taylor–Green's 0.2 L at 40, Poiseuille's L/2 at 16).
fn small_resolution(c: &Case) -> usize {
    match c.name {
        "taylor_green" => 16,
        "taylor_green_3d" => 40,
        "poiseuille_3d" => 16,
        _ => 10,
    }
}

/// `c`'s observer of `spec` built in `D` dimensions, finished at once.
fn observe<const D: usize>(c: &Case, spec: &SceneSpec) -> Errors {
    let scene = spec
        .build_in::<D>()
        .unwrap_or_else(|e| panic!("{}: {e}", c.name));
    c.observer(&scene)
        .unwrap_or_else(|e| panic!("{}: {e}", c.name))
        .finish(&scene.sim)
}

#[test]
fn every_case_has_a_scene_with_its_measure_and_a_known_headline() {
    for c in CASES {
        let mut spec = SceneSpec::builtin(c.scene).unwrap();
        assert!(c.time_unit(&spec) > 0.0, "{}", c.name);
        assert_eq!(spec.dimension, c.dimension, "{}", c.name);
        spec.discretisation.resolution = small_resolution(c);
        let errors = match c.dimension {
            2 => observe::<2>(c, &spec),
            _ => observe::<3>(c, &spec),
        };
        assert!(
            sph::study::metric::metric(c.headline).is_some(),
            "{}",
            c.name
        );
        if c.measured != Measured::DamBreak {
            // No history yet for the surge front; every other case measures its state.
            assert!(errors.get(c.headline).is_some(), "{}", c.name);
        }
    }
}

#[test]
fn every_3d_case_is_a_2d_case_in_three_dimensions() {
    for c in CASES.iter().filter(|c| c.dimension == 3) {
        let twin = case(c.name.trim_end_matches("_3d")).unwrap();
        assert_eq!(twin.dimension, 2, "{}", c.name);
        assert_eq!(
            (c.measured, c.headline, c.end),
            (twin.measured, twin.headline, twin.end),
            "{}",
            c.name
        );
        let (s3, s2) = (
            SceneSpec::builtin(c.scene).unwrap(),
            SceneSpec::builtin(twin.scene).unwrap(),
        );
        assert!(
            (c.time_unit(&s3) - twin.time_unit(&s2)).abs() <= 1e-12 * twin.time_unit(&s2),
            "{}: the same unit of time",
            c.name
        );
    }
}

#[test]
fn a_scene_without_the_measure_is_refused_not_a_panic() {
    let mut spec = SceneSpec::builtin("hydrostatic_tank").unwrap();
    spec.discretisation.resolution = 10;
    let scene = spec.build().unwrap();
    let e = case("taylor_green")
        .unwrap()
        .observer(&scene)
        .err()
        .expect("the tank has no Taylor–Green measure");
    assert!(e.contains("taylor_green"), "{e}");
}

#[test]
fn the_initial_taylor_green_field_is_exact() {
    let mut spec = SceneSpec::builtin("taylor_green").unwrap();
    spec.discretisation.resolution = 16;
    let e = observe::<2>(&CASES[0], &spec);
    assert!(e.get("u_l2").unwrap() < 1e-14);
    assert!(e.get("speed_l1").unwrap() < 1e-14);
    let mut spec = SceneSpec::builtin("taylor_green_3d").unwrap();
    spec.discretisation.resolution = 40;
    let e = observe::<3>(case("taylor_green_3d").unwrap(), &spec);
    assert!(e.get("u_l2").unwrap() < 1e-14);
    assert!(e.get("speed_l1").unwrap() < 1e-14);
}

#[test]
fn slope_of_a_line() {
    let pts: Vec<(f64, f64)> = (0..5).map(|k| (k as f64, 3.0 - 2.0 * k as f64)).collect();
    assert!((least_squares_slope(&pts).unwrap() + 2.0).abs() < 1e-14);
    assert_eq!(least_squares_slope(&pts[..1]), None);
}

#[test]
fn rows_know_their_dimension_from_the_case() {
    assert_eq!(dimension_of("dam_break"), 2);
    assert_eq!(dimension_of("dam_break_3d"), 3);
    assert_eq!(dimension_of("no_such_case"), 2);
}
