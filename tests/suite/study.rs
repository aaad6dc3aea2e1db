//! `sph study` end to end on a tiny sweep: every configuration gets a row, the paper's scheme
//! with its fixes converges on Taylor–Green, the runs are identical across thread counts, a
//! rerun measures nothing new, and every plot is a real picture.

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
