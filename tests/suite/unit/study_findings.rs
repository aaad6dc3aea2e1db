//! Unit tests of `sph::study::findings` (`src/study/findings.rs`), here so that the library is compiled once.

use sph::study::findings::*;
use sph::study::record::Row;

fn row(case: &str, kernel: &str, res: usize, error: f64, time: f64) -> Row {
    Row {
        case: case.into(),
        config: if kernel == "gaussian_3h" {
            "baseline".into()
        } else {
            format!("kernel={kernel}")
        },
        axes: [
            ("kernel".to_string(), kernel.to_string()),
            ("scheme".to_string(), "mueller2024".to_string()),
        ]
        .into(),
        resolution: res,
        dx: 1.0 / res as f64,
        status: "ok".into(),
        error: Some(error),
        wall_s_all: Some(time),
        ..Row::default()
    }
}

#[test]
fn matched_runs_differ_in_one_axis_only() {
    let rows = [
        row("taylor_green", "gaussian_3h", 20, 0.04, 2.0),
        row("taylor_green", "gaussian_2h", 20, 0.08, 1.0),
        row("taylor_green", "gaussian_2h", 30, 0.05, 3.0),
    ];
    let refs: Vec<&Row> = rows.iter().collect();
    let m = matched(&refs, "kernel", "gaussian_2h", "gaussian_3h");
    assert_eq!(m.len(), 1);
    assert_eq!(m[0].0.error, Some(0.08));
    let text = markdown(&rows);
    assert!(
        text.contains("| taylor_green | 20 | 8.00% | 4.00% | 1.00 s | 2.00 s | 2.00× |"),
        "{text}"
    );
}
