//! Unit tests of `sph::study::analysis` (`src/study/analysis.rs`), here so that the library is compiled once.

use sph::study::analysis::*;
use sph::study::record::Row;

fn row(config: &str, resolution: usize, error: f64, time: f64) -> Row {
    Row {
        config: config.into(),
        resolution,
        dx: 1.0 / resolution as f64,
        status: "ok".into(),
        error: Some(error),
        wall_s_all: Some(time),
        ..Row::default()
    }
}

#[test]
fn the_front_keeps_runs_no_faster_run_beats() {
    let rows = [
        row("a", 10, 0.10, 1.0),
        row("b", 10, 0.20, 2.0), // slower and worse than a
        row("c", 20, 0.05, 3.0),
        row("d", 20, 0.05, 4.0), // as good as c but slower
        row("e", 40, 0.01, 9.0),
    ];
    let refs: Vec<&Row> = rows.iter().collect();
    let front: Vec<&str> = pareto_front(&refs)
        .into_iter()
        .map(|k| rows[k].config.as_str())
        .collect();
    assert_eq!(front, ["a", "c", "e"]);
}

#[test]
fn second_order_errors_give_order_two() {
    let rows: Vec<Row> = [10, 20, 40]
        .iter()
        .map(|&n| row("a", n, 3.0 / (n * n) as f64, 1.0))
        .collect();
    let refs: Vec<&Row> = rows.iter().collect();
    let c = Convergence::of(&refs);
    assert!((c.order.unwrap() - 2.0).abs() < 1e-12);
    assert!(c.local.iter().all(|p| (p - 2.0).abs() < 1e-12));
    assert!(!c.stalls());
    // An error that stops falling stalls.
    let mut flat = rows.clone();
    flat[2].error = Some(flat[1].error.unwrap() * 0.95);
    let refs: Vec<&Row> = flat.iter().collect();
    assert!(Convergence::of(&refs).stalls());
}

#[test]
fn recommend_names_the_cheapest_that_reaches_and_the_next_cheaper() {
    let rows = [
        row("a", 10, 0.10, 1.0),
        row("b", 20, 0.02, 2.0),
        row("c", 30, 0.009, 5.0),
        row("d", 40, 0.008, 4.0),
    ];
    let refs: Vec<&Row> = rows.iter().collect();
    let r = recommend(&refs, 0.01);
    assert_eq!(r.cheapest.unwrap().config, "d");
    assert_eq!(r.next_cheaper.unwrap().config, "b");
    assert_eq!(r.best.unwrap().config, "d");
    let none = recommend(&refs, 0.001);
    assert!(none.cheapest.is_none() && none.next_cheaper.is_none());
    assert_eq!(none.best.unwrap().config, "d");
}
