//! Unit tests of `sph::plot` (`src/plot/mod.rs`), here so that the library is compiled once.

use plotters::style::RGBColor;
use sph::plot::*;

#[test]
fn viridis_runs_from_dark_purple_to_yellow() {
    assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
    assert_eq!(viridis(1.0), RGBColor(254, 232, 37));
    assert_eq!(viridis(f64::NAN), viridis(1.0));
    assert_eq!(viridis(-1.0), viridis(0.0));
}

#[test]
fn log_ticks_are_round_and_dense_enough() {
    assert_eq!(
        log_ticks(&(0.5..200.0)),
        [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0]
    );
    let narrow = log_ticks(&(0.021..0.058));
    assert!(narrow.len() >= 4, "{narrow:?}");
    assert!(narrow.iter().all(|v| (0.021..0.058).contains(v)));
}

#[test]
fn ranges_cover_their_values() {
    let r = log_range([0.01, 1.0, f64::NAN, -1.0], 1.5);
    assert!(r.start < 0.01 && r.end > 1.0);
    assert_eq!(log_range([], 1.5), 0.1..1.0);
    let r = linear_range([2.0, 4.0], 0.1);
    assert!((r.start - 1.8).abs() < 1e-12 && (r.end - 4.2).abs() < 1e-12);
}
