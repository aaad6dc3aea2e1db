//! Unit tests of `sph::study::record` (`src/study/record.rs`), here so that the library is compiled once.

use sph::study::axis::AXES;
use sph::study::record::*;

fn row() -> Row {
    Row {
        code_version: "0.1.0-abc".into(),
        plan: "quick".into(),
        case: "taylor_green".into(),
        config: "kernel=wendland_c2".into(),
        axes: AXES
            .iter()
            .map(|a| (a.name.to_string(), format!("v_{}", a.name)))
            .collect(),
        resolution: 24,
        dx: 1.0 / 24.0,
        particles: 576,
        fluid_particles: 576,
        end: 2.0,
        t_reached: 2.0001,
        steps: 321,
        status: "ok".into(),
        error: Some(0.0123),
        errors: [("speed_l1".to_string(), 0.0123), ("u_l2".to_string(), 0.02)].into(),
        deterministic: true,
        repeats: 3,
        threads: "1,all".into(),
        threads_all: 2,
        wall_s_1: Some(1.5),
        wall_s_all: Some(0.9),
        wall_s_1_runs: vec![1.4, 1.5, 1.7],
        wall_s_all_runs: vec![0.9, 0.8, 1.0],
        pairs_per_step: 12345.0,
    }
}

#[test]
fn rows_survive_a_round_trip_through_the_file() {
    let dir = std::env::temp_dir().join(format!("sph-record-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("study.csv");
    let mut failed = row();
    failed.status = "stopped: density band at t = 0.5".into();
    failed.error = None;
    failed.errors.clear();
    failed.wall_s_all = None;
    failed.wall_s_all_runs.clear();
    let mut other = row();
    other.resolution = 32;
    write(&path, &[row(), failed.clone(), other]).unwrap();
    let back = read(&path).unwrap();
    assert_eq!(back[..2], [row(), failed]);
    assert_eq!(back[0].key(), back[1].key(), "the same configuration");
    assert_ne!(back[0].key(), back[2].key(), "another resolution");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_bad_number_is_reported_with_its_line_and_column() {
    let dir = std::env::temp_dir().join(format!("sph-record-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("study.csv");
    write(&path, &[row()]).unwrap();
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace(",0.0123,", ",zero,");
    std::fs::write(&path, text).unwrap();
    let e = read(&path).unwrap_err().to_string();
    assert!(e.contains("study.csv:2:") && e.contains("`error`"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn derived_rates_follow_from_the_times() {
    let r = row();
    assert_eq!(r.s_per_particle_step_1(), Some(1.5 / (576.0 * 321.0)));
    assert_eq!(r.particle_steps_per_s_all(), Some(576.0 * 321.0 / 0.9));
    assert_eq!(r.time(), Some(0.9));
}
