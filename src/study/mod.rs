//! `sph study`: what accuracy costs in time, measured.
//!
//! A study runs each [case] (a scene with a known answer) in many configurations —
//! the case's baseline scene with one [axis] set otherwise: kernel and cut-off,
//! `h/dx`, scheme, shifting, wall model, viscous operator, diffusion, integrator, CFL number,
//! neighbour search — each at several resolutions ([`plan`]). Every run records its errors
//! against the exact answer ([`metric`]) and its wall time, the median of `repeats` runs on
//! one thread and on all ([`runner`]), into `study.csv` ([`record`]; resumable: a rerun
//! measures only what the file lacks for this code version). From the file come the Pareto
//! front of error against time, convergence orders and the cheapest configuration reaching an
//! error ([`analysis`], [`summary`]), the pictures (`plots`, feature `plots`) and the README's
//! findings ([`findings`]).
//!
//! Cases are 2D or 3D: each run's scene is built and stepped in the dimension its file states,
//! through one generic step loop, and a 3D case is the 2D one's measure on a 3D scene
//! (`taylor_green_3d`, `poiseuille_3d`, `hydrostatic_tank_3d`, `dam_break_3d`; the `3d` plan,
//! [`plan::StudyPlan::three_d`], runs them).
//!
//! ```no_run
//! use sph::study::{plan::StudyPlan, report, runner::{run_plan, Progress}};
//! # struct Quiet;
//! # impl Progress for Quiet {
//! #     fn start(&mut self, _: usize, _: f64) {}
//! #     fn begin(&mut self, _: usize, _: &sph::study::plan::Run) {}
//! #     fn done(&mut self, _: usize, _: &sph::study::record::Row, _: f64) {}
//! #     fn skipped(&mut self, _: &sph::study::plan::Run) {}
//! # }
//! let plan = StudyPlan::quick().only_cases(&["taylor_green".into()]).unwrap();
//! let dir = std::path::Path::new("out/study-quick");
//! let (rows, _) = run_plan(&plan, dir, &mut Quiet).unwrap();
//! report(dir, &rows).unwrap(); // the plots, pareto_front.md and findings.md
//! ```

pub mod analysis;
pub mod axis;
pub mod case;
pub mod findings;
pub mod metric;
pub mod plan;
#[cfg(feature = "plots")]
pub mod plots;
pub mod record;
pub mod runner;
pub mod summary;

/// Draws every plot of `rows` and writes `pareto_front.md` and `findings.md` into `dir`;
/// returns the files written (feature `plots`).
#[cfg(feature = "plots")]
pub fn report(
    dir: &std::path::Path,
    rows: &[record::Row],
) -> anyhow::Result<Vec<std::path::PathBuf>> {
    let mut files = plots::draw_all(dir, rows)?;
    let path = dir.join("findings.md");
    std::fs::write(&path, findings::markdown(rows))?;
    files.push(path);
    Ok(files)
}
