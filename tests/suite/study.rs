//! `sph study` end to end on a tiny sweep: every configuration gets a row, the paper's scheme
//! with its fixes converges on Taylor–Green, the runs are identical across thread counts, a
//! rerun measures nothing new, and every plot is a real picture. A tiny 3D sweep (the tank and
//! the dam break) runs through the same code: its rows count the 3D lattice, its errors are
//! bounded, one thread and all agree bit for bit.

use sph::scenes::spec::{Role, SceneSpec};
use sph::study::plan::{CasePlan, Run, StudyPlan};
use sph::study::record::Row;
use sph::study::report;
use sph::study::runner::{run_plan, Progress};

struct Silent;

impl Progress for Silent {
    fn start(&mut self, _: usize, _: f64) {}
    fn begin(&mut self, _: usize, _: &Run) {}
    fn done(&mut self, _: usize, _: &Row, _: f64) {}
    fn skipped(&mut self, _: &Run) {}
}

fn tiny() -> StudyPlan {
    StudyPlan {
        name: "tiny".into(),
        cases: vec![
            CasePlan::new("taylor_green", &[12, 16, 20])
                .until(0.5)
                .vary("shifting", &["off"]),
            CasePlan::new("poiseuille", &[8, 10]).until(0.05),
        ],
        repeats: 1,
        // one thread and all: the two runs of each configuration must agree bit for bit
        threads: vec![1, 0],
    }
}

/// The distinct colours of a PNG.
fn colours(path: &std::path::Path) -> usize {
    let img = image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8();
    assert!(
        img.width() > 100 && img.height() > 100,
        "{}",
        path.display()
    );
    let mut seen: Vec<[u8; 3]> = img.pixels().map(|p| p.0).collect();
    seen.sort_unstable();
    seen.dedup();
    seen.len()
}

#[test]
fn a_tiny_sweep_measures_converges_resumes_and_plots() {
    let dir = std::env::temp_dir().join(format!("sph-study-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let plan = tiny();
    let (rows, summary) = run_plan(&plan, &dir, &mut Silent).unwrap();

    // A row per configuration and resolution, each finished and deterministic.
    let runs = plan.runs();
    assert_eq!(rows.len(), runs.len());
    assert_eq!(summary.measured, runs.len());
    for (row, run) in rows.iter().zip(&runs) {
        assert_eq!(
            (row.case.as_str(), &row.config),
            (run.case.name, &run.config)
        );
        assert_eq!(row.resolution, run.level);
        assert_eq!(
            row.status, "ok",
            "{} {} {}",
            row.case, row.config, row.resolution
        );
        assert!(
            row.deterministic,
            "{} {}: 1 thread and all differ",
            row.case, row.config
        );
        assert_eq!(row.wall_s_1_runs.len(), 1);
        assert_eq!(row.wall_s_all_runs.len(), 1);
        assert!(row.steps > 0 && row.pairs_per_step > 0.0);
    }

    // The paper's scheme with its fixes (the baseline: shifting on) converges: its error
    // falls between the two finest levels; without shifting it is worse at the finest.
    let error = |config: &str, n: usize| {
        rows.iter()
            .find(|r| r.case == "taylor_green" && r.config == config && r.resolution == n)
            .and_then(|r| r.error)
            .unwrap()
    };
    println!(
        "taylor_green baseline speed_l1: {:.4} (12²), {:.4} (16²), {:.4} (20²); shifting off at 20²: {:.4}",
        error("baseline", 12),
        error("baseline", 16),
        error("baseline", 20),
        error("shifting=off", 20)
    );
    assert!(error("baseline", 20) < error("baseline", 16));
    assert!(error("baseline", 20) < error("shifting=off", 20));

    // A rerun finds every row and measures nothing.
    let (again, summary) = run_plan(&plan, &dir, &mut Silent).unwrap();
    assert_eq!((summary.measured, summary.skipped), (0, runs.len()));
    assert_eq!(again, rows);

    // Every plot exists and is a picture with more than a few colours.
    let files = report(&dir, &rows).unwrap();
    for name in [
        "pareto_taylor_green.png",
        "convergence_taylor_green.png",
        "pareto_poiseuille.png",
        "convergence_poiseuille.png",
        "time_per_particle_step.png",
    ] {
        let path = dir.join(name);
        assert!(files.contains(&path), "{name} not written");
        assert!(colours(&path) > 8, "{name} is nearly blank");
    }
    let front = std::fs::read_to_string(dir.join("pareto_front.md")).unwrap();
    assert!(
        front.contains("**taylor_green**") && front.contains("| baseline | 20 |"),
        "{front}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The fluid particles `scene` has at `resolution` by its geometry: each fluid box holds
/// `extent / dx` lattice points along each axis.
fn lattice_fluid(scene: &str, resolution: usize) -> usize {
    let mut spec = SceneSpec::builtin(scene).unwrap();
    spec.discretisation.resolution = resolution;
    let dx = spec.dx();
    spec.geometry
        .bodies
        .iter()
        .filter(|b| b.role == Role::Fluid)
        .map(|b| {
            let (lo, hi) = b.shape.bounds::<3>();
            (0..3)
                .map(|a| ((hi[a] - lo[a]) / dx).round() as usize)
                .product::<usize>()
        })
        .sum()
}

#[test]
fn a_tiny_3d_sweep_counts_the_lattice_bounds_its_errors_and_is_deterministic() {
    let dir = std::env::temp_dir().join(format!("sph-study-3d-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let plan = StudyPlan {
        name: "tiny-3d".into(),
        cases: vec![
            // Gravity is ramped in over the first unit of time; by t sqrt(g/H) = 5 the
            // pressure has settled to within its acoustic sloshing.
            CasePlan::new("hydrostatic_tank_3d", &[6, 8]).until(5.0),
            // To the case's end, so the front is compared over all of Martin & Moyce's window.
            CasePlan::new("dam_break_3d", &[8]),
        ],
        repeats: 1,
        threads: vec![1, 0],
    };
    let (rows, summary) = run_plan(&plan, &dir, &mut Silent).unwrap();
    let runs = plan.runs();
    assert_eq!((rows.len(), summary.measured), (runs.len(), runs.len()));
    for (row, run) in rows.iter().zip(&runs) {
        let what = format!("{} @ {}", row.case, row.resolution);
        assert_eq!(
            (row.case.as_str(), row.resolution),
            (run.case.name, run.level)
        );
        assert_eq!(row.dimension(), 3, "{what}");
        assert_eq!(row.status, "ok", "{what}");
        assert!(row.deterministic, "{what}: 1 thread and all differ");
        assert_eq!((row.wall_s_1_runs.len(), row.wall_s_all_runs.len()), (1, 1));
        // n³ fluid particles: the tank's water is H × H × H, the dam's column a × a × a,
        // with `resolution` spacings across H (a).
        let n = row.resolution;
        assert_eq!(lattice_fluid(run.case.scene, n), n * n * n, "{what}");
        assert_eq!(row.fluid_particles, n * n * n, "{what}");
        assert!(
            row.particles > row.fluid_particles,
            "{what}: the walls are counted"
        );
        let error = row.error.unwrap_or(f64::NAN);
        println!(
            "{what}: {} = {error:.4}, {} particles, {} steps, {:.2} s + {:.2} s",
            run.case.headline,
            row.particles,
            row.steps,
            row.wall_s_1.unwrap_or(0.0),
            row.wall_s_all.unwrap_or(0.0)
        );
        assert!(error.is_finite(), "{what}: headline {error}");
    }
    let error = |case: &str, n: usize| {
        rows.iter()
            .find(|r| r.case == case && r.resolution == n)
            .and_then(|r| r.error)
            .unwrap()
    };
    // Measured: the tank's centre-line pressure is off by 3.9% of rho g H at H/dx = 6 and
    // 2.4% at 8 (at t sqrt(g/H) = 5; 4.1% at 8 by 20, against the 2D tank's 3.2% at
    // H/dx = 10), and falls with resolution; the front is off by 7.8% on average at
    // a/dx = 8 (the 2D dam break: 5.4% at 10). The bounds leave room for the last digits
    // of another machine, not for a wrong pressure or a stalled front.
    let (tank_6, tank_8) = (
        error("hydrostatic_tank_3d", 6),
        error("hydrostatic_tank_3d", 8),
    );
    assert!(
        tank_6 < 0.05 && tank_8 < 0.05,
        "pressure_rms {tank_6}, {tank_8}"
    );
    assert!(tank_8 < tank_6, "the tank's error falls with resolution");
    let front = error("dam_break_3d", 8);
    assert!(front < 0.10, "front_mean {front}");
    std::fs::remove_dir_all(&dir).unwrap();
}
