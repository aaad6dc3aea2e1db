//! `study.csv`: one row per run, and how a study resumes from it.
//!
//! A row is keyed by the code version ([`CODE_VERSION`]), the case, the value of every axis,
//! the resolution, the end time, the repeats and the thread counts: a rerun skips every run
//! whose key is already in the file, so an interrupted study continues where it stopped and
//! a changed one measures only what is new. The file is rewritten whole (to a temporary file,
//! then renamed) after every run, so a kill leaves the previous complete file.
//!
//! Columns, in order: `code_version, plan, case, config`, one per axis (see
//! [`super::axis::AXES`]), `resolution, dx, particles, fluid_particles, end, t_reached,
//! steps, status, error` (the case's headline error), one per metric
//! ([`super::metric::METRICS`]), `deterministic, repeats, threads, threads_all, wall_s_1,
//! wall_s_all, wall_s_1_runs, wall_s_all_runs, pairs_per_step`, then the derived
//! `s_per_particle_step_1, particle_steps_per_s_all, pair_interactions_per_s_1,
//! pair_interactions_per_s_all`.
//!
//! A row's dimension is its case's ([`Row::dimension`]: the 3D cases are named `*_3d`); the
//! file has no column for it, so 2D and 3D rows share one file and older files read as they
//! did.

use super::axis::AXES;
use super::metric::METRICS;
use std::collections::BTreeMap;
use std::path::Path;

/// The code version this program was built from: its package version and a hash of the
/// sources, scenes and data that decide what a simulation computes (see `build.rs`).
pub const CODE_VERSION: &str = env!("SPH_CODE_VERSION");

/// One run's results.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Row {
    pub code_version: String,
    pub plan: String,
    pub case: String,
    pub config: String,
    /// The value of every axis, by axis name.
    pub axes: BTreeMap<String, String>,
    pub resolution: usize,
    pub dx: f64,
    pub particles: usize,
    pub fluid_particles: usize,
    /// End time and the time reached, in the case's unit.
    pub end: f64,
    pub t_reached: f64,
    pub steps: u64,
    /// `ok`, `stopped: ...` (the monitor stopped the run) or `invalid: ...` (the
    /// configuration cannot be built).
    pub status: String,
    /// The case's headline error (absent unless `status` is `ok`).
    pub error: Option<f64>,
    pub errors: BTreeMap<String, f64>,
    /// True when every timed run measured bitwise the same errors.
    pub deterministic: bool,
    pub repeats: usize,
    /// The thread counts each run was timed at, as the plan says them (`1,all`).
    pub threads: String,
    /// How many threads "all" was.
    pub threads_all: usize,
    /// Wall time of the steps, one thread and all threads: the median and every run.
    pub wall_s_1: Option<f64>,
    pub wall_s_all: Option<f64>,
    pub wall_s_1_runs: Vec<f64>,
    pub wall_s_all_runs: Vec<f64>,
    /// Mean length of the pair list over the steps.
    pub pairs_per_step: f64,
}

impl Row {
    /// The resume key (see the module docs).
    pub fn key(&self) -> String {
        let axes: Vec<String> = AXES
            .iter()
            .map(|a| self.axes.get(a.name).cloned().unwrap_or_default())
            .collect();
        format!(
            "{}|{}|{}|{}|{}|{}|{}",
            self.code_version,
            self.case,
            axes.join(","),
            self.resolution,
            self.end,
            self.repeats,
            self.threads
        )
    }

    /// True when the run finished and measured its errors.
    pub fn ok(&self) -> bool {
        self.status == "ok"
    }

    /// The time a study ranks by: the all-threads median, or else the one-thread median.
    pub fn time(&self) -> Option<f64> {
        self.wall_s_all.or(self.wall_s_1)
    }

    /// The dimension of the row's case, 2 or 3 (from the case: `study.csv` has no column for
    /// it; a case no longer known is taken as 2D, as every case of older studies was).
    pub fn dimension(&self) -> usize {
        super::case::dimension_of(&self.case)
    }

    /// The value of axis `name`.
    pub fn axis(&self, name: &str) -> &str {
        self.axes.get(name).map_or("", String::as_str)
    }

    /// Seconds per particle and step on one thread.
    pub fn s_per_particle_step_1(&self) -> Option<f64> {
        let work = self.particles as f64 * self.steps as f64;
        self.wall_s_1.filter(|_| work > 0.0).map(|w| w / work)
    }

    /// Particle-steps per second on all threads.
    pub fn particle_steps_per_s_all(&self) -> Option<f64> {
        let work = self.particles as f64 * self.steps as f64;
        self.wall_s_all.filter(|w| *w > 0.0).map(|w| work / w)
    }

    fn pair_rate(&self, wall: Option<f64>) -> Option<f64> {
        wall.filter(|w| *w > 0.0)
            .map(|w| self.pairs_per_step * self.steps as f64 / w)
    }
}

/// The column names, in order.
pub fn header() -> Vec<String> {
    let mut h: Vec<String> = ["code_version", "plan", "case", "config"]
        .map(String::from)
        .to_vec();
    h.extend(AXES.iter().map(|a| a.name.to_string()));
    h.extend(
        [
            "resolution",
            "dx",
            "particles",
            "fluid_particles",
            "end",
            "t_reached",
            "steps",
            "status",
            "error",
        ]
        .map(String::from),
    );
    h.extend(METRICS.iter().map(|m| m.name.to_string()));
    h.extend(
        [
            "deterministic",
            "repeats",
            "threads",
            "threads_all",
            "wall_s_1",
            "wall_s_all",
            "wall_s_1_runs",
            "wall_s_all_runs",
            "pairs_per_step",
            "s_per_particle_step_1",
            "particle_steps_per_s_all",
            "pair_interactions_per_s_1",
            "pair_interactions_per_s_all",
        ]
        .map(String::from),
    );
    h
}

fn num(v: f64) -> String {
    crate::format::csv_number(v)
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), num)
}

fn list(v: &[f64]) -> String {
    v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(";")
}

/// The row's fields in [`header`] order.
pub fn fields(r: &Row) -> Vec<String> {
    let mut f = vec![
        r.code_version.clone(),
        r.plan.clone(),
        r.case.clone(),
        r.config.clone(),
    ];
    f.extend(AXES.iter().map(|a| r.axis(a.name).to_string()));
    f.extend([
        r.resolution.to_string(),
        num(r.dx),
        r.particles.to_string(),
        r.fluid_particles.to_string(),
        num(r.end),
        num(r.t_reached),
        r.steps.to_string(),
        r.status.clone(),
        opt(r.error),
    ]);
    f.extend(METRICS.iter().map(|m| opt(r.errors.get(m.name).copied())));
    f.extend([
        r.deterministic.to_string(),
        r.repeats.to_string(),
        r.threads.clone(),
        r.threads_all.to_string(),
        opt(r.wall_s_1),
        opt(r.wall_s_all),
        list(&r.wall_s_1_runs),
        list(&r.wall_s_all_runs),
        num(r.pairs_per_step),
        opt(r.s_per_particle_step_1()),
        opt(r.particle_steps_per_s_all()),
        opt(r.pair_rate(r.wall_s_1)),
        opt(r.pair_rate(r.wall_s_all)),
    ]);
    f
}

/// A problem reading `study.csv`: the file, the line and the column.
#[derive(Debug, thiserror::Error)]
#[error("{file}:{line}: {message}")]
pub struct ReadError {
    pub file: String,
    pub line: u64,
    pub message: String,
}

/// Reads the rows of `path` (none when it does not exist). Columns are found by name, so a
/// file written before a column was added still reads (the column empty).
pub fn read(path: &Path) -> Result<Vec<Row>, ReadError> {
    let file = path.display().to_string();
    let err = |line: u64, message: String| ReadError {
        file: file.clone(),
        line,
        message,
    };
    if !path.exists() {
        return Ok(Vec::new());
    }
    let mut reader = csv::Reader::from_path(path).map_err(|e| err(0, e.to_string()))?;
    let names: Vec<String> = reader
        .headers()
        .map_err(|e| err(1, e.to_string()))?
        .iter()
        .map(String::from)
        .collect();
    let mut rows = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let line = k as u64 + 2;
        let record = record.map_err(|e| err(line, e.to_string()))?;
        let get = |name: &str| -> &str {
            names
                .iter()
                .position(|n| n == name)
                .and_then(|i| record.get(i))
                .unwrap_or("")
        };
        let parse_f = |name: &str| -> Result<Option<f64>, ReadError> {
            let v = get(name);
            if v.is_empty() {
                return Ok(None);
            }
            v.parse()
                .map(Some)
                .map_err(|_| err(line, format!("column `{name}`: `{v}` is not a number")))
        };
        let parse_u = |name: &str| -> Result<u64, ReadError> {
            let v = get(name);
            v.parse()
                .map_err(|_| err(line, format!("column `{name}`: `{v}` is not a count")))
        };
        let parse_list = |name: &str| -> Result<Vec<f64>, ReadError> {
            get(name)
                .split(';')
                .filter(|s| !s.is_empty())
                .map(|v| {
                    v.parse()
                        .map_err(|_| err(line, format!("column `{name}`: `{v}` is not a number")))
                })
                .collect()
        };
        let mut errors = BTreeMap::new();
        for m in METRICS {
            if let Some(v) = parse_f(m.name)? {
                errors.insert(m.name.to_string(), v);
            }
        }
        rows.push(Row {
            code_version: get("code_version").into(),
            plan: get("plan").into(),
            case: get("case").into(),
            config: get("config").into(),
            axes: AXES
                .iter()
                .map(|a| (a.name.to_string(), get(a.name).to_string()))
                .collect(),
            resolution: parse_u("resolution")? as usize,
            dx: parse_f("dx")?.unwrap_or(f64::NAN),
            particles: parse_u("particles")? as usize,
            fluid_particles: parse_u("fluid_particles")? as usize,
            end: parse_f("end")?.unwrap_or(f64::NAN),
            t_reached: parse_f("t_reached")?.unwrap_or(f64::NAN),
            steps: parse_u("steps")?,
            status: get("status").into(),
            error: parse_f("error")?,
            errors,
            deterministic: get("deterministic") == "true",
            repeats: parse_u("repeats")? as usize,
            threads: get("threads").into(),
            threads_all: parse_u("threads_all")? as usize,
            wall_s_1: parse_f("wall_s_1")?,
            wall_s_all: parse_f("wall_s_all")?,
            wall_s_1_runs: parse_list("wall_s_1_runs")?,
            wall_s_all_runs: parse_list("wall_s_all_runs")?,
            pairs_per_step: parse_f("pairs_per_step")?.unwrap_or(0.0),
        });
    }
    Ok(rows)
}

/// Writes `rows` to `path` whole: to `path.part`, then renamed over `path`.
pub fn write(path: &Path, rows: &[Row]) -> std::io::Result<()> {
    let part = path.with_extension("csv.part");
    {
        let mut w = csv::Writer::from_path(&part)?;
        w.write_record(header())?;
        for r in rows {
            w.write_record(fields(r))?;
        }
        w.flush()?;
    }
    std::fs::rename(&part, path)
}
