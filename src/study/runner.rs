//! Running a plan: each run built, stepped to its end time and measured, timed `repeats`
//! times at each thread count, and written to `study.csv` as soon as it is done.
//!
//! The time of a run is the wall time spent inside `Simulation::step` (the neighbour search,
//! every pass, the integrator and the run-time monitor with its default checks); building the
//! scene and the case's measurements are not in it. A run at one thread builds and steps the
//! scene in a rayon pool of one thread with serial pair passes; "all threads" is rayon's
//! default pool size. Runs the monitor stops are recorded with the reason and not repeated;
//! a run whose scene cannot be built (a periodic axis shorter than twice the kernel's reach
//! at that resolution, say) is recorded `invalid:` with the scene's own message.
//!
//! A scene is built and stepped in the dimension its file states (`dimension`, 2 or 3): one
//! generic step loop, `run_once` choosing `D`.

use super::case::Observer;
use super::metric::Errors;
use super::plan::{Run, StudyPlan};
use super::record::{self, Row, CODE_VERSION};
use crate::scenes::spec::{SceneSpec, ThreadsSpec};
use std::collections::HashSet;
use std::path::Path;
use std::time::{Duration, Instant};

/// What one timed run measured.
#[derive(Clone, Debug)]
struct Timed {
    status: String,
    errors: Errors,
    steps: u64,
    t_reached: f64,
    wall: f64,
    pair_sum: u128,
    particles: usize,
    fluid: usize,
    threads: usize,
}

fn pool(threads: usize) -> Result<rayon::ThreadPool, String> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| format!("cannot start a thread pool: {e}"))
}

/// Builds, steps and measures `spec` once on `threads` threads (0: all), in the dimension
/// the scene states (`Err` for one other than 2 or 3, or a scene that cannot be built).
fn run_once(run: &Run, spec: &SceneSpec, threads: usize) -> Result<Timed, String> {
    match spec.dimension().map_err(|e| e.to_string())? {
        2 => run_once_in::<2>(run, spec, threads),
        3 => run_once_in::<3>(run, spec, threads),
        d => Err(format!("key `dimension`: must be 2 or 3, got {d}")),
    }
}

/// [`run_once`] in `D` dimensions.
fn run_once_in<const D: usize>(
    run: &Run,
    spec: &SceneSpec,
    threads: usize,
) -> Result<Timed, String> {
    let pool = pool(threads)?;
    let threads = pool.current_num_threads();
    pool.install(|| {
        let mut spec = spec.clone();
        spec.run.threads = if threads == 1 {
            ThreadsSpec::Serial
        } else {
            ThreadsSpec::Parallel
        };
        let mut scene = spec.build_in::<D>().map_err(|e| e.to_string())?;
        let mut observer: Box<dyn Observer<D>> = run.case.observer(&scene)?;
        let t_end = spec.run.end_time;
        let unit = run.case.time_unit(&spec);
        let sim = &mut scene.sim;
        observer.sample(sim);
        let mut wall = Duration::ZERO;
        let mut pair_sum: u128 = 0;
        let mut status = "ok".to_string();
        while sim.time() < t_end {
            let start = Instant::now();
            let step = sim.step();
            wall += start.elapsed();
            match step {
                Ok(info) => pair_sum += info.pairs as u128,
                Err(report) => {
                    status = format!(
                        "stopped: {} at {} = {:.4}",
                        report.check,
                        run.case.time_label(),
                        report.time / unit
                    );
                    break;
                }
            }
            observer.sample(sim);
        }
        let errors = if status == "ok" {
            observer.finish(sim)
        } else {
            Errors::new()
        };
        Ok(Timed {
            status,
            errors,
            steps: sim.steps(),
            t_reached: sim.time() / unit,
            wall: wall.as_secs_f64(),
            pair_sum,
            particles: sim.particles.owned().len(),
            fluid: sim.particles.n_fluid(),
            threads,
        })
    })
}

/// The median of `v` (the mean of the middle two for an even count).
pub fn median(v: &[f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    Some(if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    })
}

/// A row for `run` with nothing measured yet.
fn empty_row(plan: &StudyPlan, run: &Run) -> Row {
    let spec = run.spec.as_ref().ok();
    Row {
        code_version: CODE_VERSION.into(),
        plan: plan.name.clone(),
        case: run.case.name.into(),
        config: run.config.clone(),
        axes: spec.map_or_else(Default::default, |s| {
            super::axis::read_all(s)
                .into_iter()
                .map(|(a, v)| (a.to_string(), v))
                .collect()
        }),
        resolution: run.level,
        dx: spec.map_or(f64::NAN, SceneSpec::dx),
        end: run.end,
        t_reached: 0.0,
        repeats: plan.repeats,
        threads: plan
            .threads
            .iter()
            .map(|&t| if t == 0 { "all".into() } else { t.to_string() })
            .collect::<Vec<_>>()
            .join(","),
        threads_all: rayon::current_num_threads(),
        deterministic: true,
        ..Row::default()
    }
}

/// Measures one run: `plan.repeats` timed runs at each of `plan.threads`.
pub fn measure(plan: &StudyPlan, run: &Run) -> Row {
    let mut row = empty_row(plan, run);
    let spec = match &run.spec {
        Ok(s) => s,
        Err(e) => {
            row.status = format!("invalid: {e}");
            return row;
        }
    };
    let mut first: Option<Timed> = None;
    'all: for &threads in &plan.threads {
        for _ in 0..plan.repeats {
            let timed = match run_once(run, spec, threads) {
                Ok(t) => t,
                Err(e) => {
                    row.status = format!("invalid: {e}");
                    return row;
                }
            };
            if threads == 1 {
                row.wall_s_1_runs.push(timed.wall);
            } else {
                row.wall_s_all_runs.push(timed.wall);
                row.threads_all = timed.threads;
            }
            match &first {
                None => first = Some(timed.clone()),
                Some(f) => {
                    row.deterministic &= f.errors.identical(&timed.errors)
                        && f.steps == timed.steps
                        && f.status == timed.status;
                }
            }
            if timed.status != "ok" {
                break 'all;
            }
        }
    }
    let Some(f) = first else {
        row.status = "invalid: the plan times no run (repeats or threads empty)".into();
        return row;
    };
    row.status = f.status;
    row.steps = f.steps;
    row.t_reached = f.t_reached;
    row.particles = f.particles;
    row.fluid_particles = f.fluid;
    row.pairs_per_step = if f.steps > 0 {
        f.pair_sum as f64 / f.steps as f64
    } else {
        0.0
    };
    row.errors = f.errors.iter().map(|(k, v)| (k.to_string(), v)).collect();
    row.error = f.errors.get(run.case.headline).filter(|_| row.ok());
    row.wall_s_1 = median(&row.wall_s_1_runs);
    row.wall_s_all = median(&row.wall_s_all_runs);
    row
}

/// An estimate of a run's cost, to weigh the progress bar: particles times the steps the
/// initial time step implies, times the timed runs (a one-thread run counted as
/// `threads_all^0.8` of an all-threads one). 0 for a run that cannot be built.
fn estimated_cost(plan: &StudyPlan, run: &Run) -> f64 {
    let Ok(spec) = &run.spec else { return 0.0 };
    let per_run = match spec.dimension {
        2 => particle_steps_in::<2>(spec),
        3 => particle_steps_in::<3>(spec),
        _ => None,
    };
    let all = rayon::current_num_threads() as f64;
    let runs: f64 = plan
        .threads
        .iter()
        .map(|&t| if t == 1 { all.powf(0.8) } else { 1.0 })
        .sum::<f64>()
        * plan.repeats as f64;
    per_run.unwrap_or(0.0) * runs
}

/// Particles times the steps to `spec`'s end time at its initial time step, in `D`
/// dimensions (`None` when the scene cannot be built).
fn particle_steps_in<const D: usize>(spec: &SceneSpec) -> Option<f64> {
    let scene = spec.build_in::<D>().ok()?;
    let dt = scene
        .sim
        .config
        .timestep
        .dt(&scene.sim.dt_limits())
        .max(1e-300);
    let steps = (spec.run.end_time / dt).max(1.0);
    Some(scene.sim.particles.len() as f64 * steps)
}

/// How a study reports its progress.
pub trait Progress {
    /// Before the first run: how many runs there are and their estimated total cost.
    fn start(&mut self, runs: usize, cost: f64);
    /// Before run `k`.
    fn begin(&mut self, k: usize, run: &Run);
    /// After run `k`, with its row and estimated cost.
    fn done(&mut self, k: usize, row: &Row, cost: f64);
    /// A run skipped because `study.csv` has it.
    fn skipped(&mut self, run: &Run);
}

/// What a study did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    pub measured: usize,
    pub skipped: usize,
    pub wall: Duration,
}

/// Runs `plan`, appending to `dir/study.csv` (created with `dir` when missing) and skipping
/// runs it already has for this code version. Returns every row of the file afterwards.
pub fn run_plan(
    plan: &StudyPlan,
    dir: &Path,
    progress: &mut dyn Progress,
) -> Result<(Vec<Row>, Summary), crate::Error> {
    std::fs::create_dir_all(dir).map_err(|e| crate::Error::io(dir, "cannot create", e))?;
    let csv = dir.join("study.csv");
    let mut rows = record::read(&csv)?;
    let started = Instant::now();
    let done: HashSet<String> = rows.iter().map(Row::key).collect();
    let mut todo = Vec::new();
    let mut summary = Summary::default();
    for run in plan.runs() {
        if done.contains(&empty_row(plan, &run).key()) {
            progress.skipped(&run);
            summary.skipped += 1;
        } else {
            todo.push(run);
        }
    }
    let costs: Vec<f64> = todo.iter().map(|r| estimated_cost(plan, r)).collect();
    progress.start(todo.len(), costs.iter().sum());
    for (k, run) in todo.iter().enumerate() {
        progress.begin(k, run);
        let row = measure(plan, run);
        progress.done(k, &row, costs[k]);
        rows.push(row);
        record::write(&csv, &rows).map_err(|e| crate::Error::io(&csv, "cannot write", e))?;
        summary.measured += 1;
    }
    summary.wall = started.elapsed();
    Ok((rows, summary))
}
