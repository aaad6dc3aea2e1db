//! `sph study`: runs an accuracy–cost study and draws its plots; `sph study recommend` and
//! `sph study report` read a study's `study.csv`. See [`crate::study`].
//!
//! ```text
//! sph study [--plan quick|full|3d | --quick] [--cases a,b] [--out DIR] [--repeats N] [--quiet]
//! sph study recommend --case CASE --error E [--out DIR]
//! sph study report [--out DIR]
//! ```

use crate::format::{percent, seconds};
use crate::study::analysis::recommend;
use crate::study::case::{case, case_names};
use crate::study::plan::{Run, StudyPlan, PLAN_NAMES};
use crate::study::record::{self, Row};
use crate::study::report;
use crate::study::runner::{run_plan, Progress};
use crate::study::summary::run_label;
use crate::Error;
use clap::{Args, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `sph study`.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct StudyArgs {
    #[command(subcommand)]
    pub action: Option<StudyAction>,
    /// The quick plan (minutes): three small resolutions per case, a few configurations
    /// (the same as `--plan quick`).
    #[arg(long, conflicts_with = "plan")]
    pub quick: bool,
    /// The plan: `full` (the default; hours), `quick` (minutes) or `3d` (the 3D cases, about
    /// an hour on two cores).
    #[arg(long, value_name = "NAME")]
    pub plan: Option<String>,
    /// Only these cases (comma-separated: taylor_green, poiseuille, hydrostatic_tank,
    /// dam_break; in the 3d plan taylor_green_3d, poiseuille_3d, hydrostatic_tank_3d,
    /// dam_break_3d).
    #[arg(long, value_delimiter = ',', value_name = "A,B")]
    pub cases: Vec<String>,
    /// Output folder with `study.csv` and the plots (default: `out/study` for the full plan,
    /// `out/study-quick` and `out/study-3d` for the others). Runs the file already has are not
    /// repeated.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Timed runs per thread count, of which the median is kept (default: the plan's: 3, or 1
    /// for the 3d plan).
    #[arg(long, value_name = "N")]
    pub repeats: Option<usize>,
    /// No progress bar and no line per run; the summary is still printed.
    #[arg(long)]
    pub quiet: bool,
}

/// What `sph study` can do besides running a study.
#[derive(Debug, Subcommand)]
pub enum StudyAction {
    /// Names the cheapest measured configuration that reached an error (and the next
    /// cheaper one, which did not).
    Recommend(RecommendArgs),
    /// Redraws the plots and rewrites `pareto_front.md` and `findings.md` from `study.csv`.
    Report(ReportArgs),
}

/// Arguments of `sph study recommend`.
#[derive(Debug, Args)]
pub struct RecommendArgs {
    /// The case.
    #[arg(long)]
    pub case: String,
    /// The largest acceptable headline error, relative (0.01 is 1%).
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    pub error: f64,
    /// The study's folder (default `out/study`).
    #[arg(long, value_name = "DIR", default_value = "out/study")]
    pub out: PathBuf,
}

/// Arguments of `sph study report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// The study's folder (default `out/study`).
    #[arg(long, value_name = "DIR", default_value = "out/study")]
    pub out: PathBuf,
}

/// Runs `sph study`: exit code 0, or an error (1 when output cannot be written, 2 for bad
/// arguments).
pub fn study(args: &StudyArgs) -> Result<ExitCode, Error> {
    match &args.action {
        Some(StudyAction::Recommend(r)) => recommend_cmd(r)?,
        Some(StudyAction::Report(r)) => report_cmd(&r.out)?,
        None => run_cmd(args)?,
    }
    Ok(ExitCode::SUCCESS)
}

/// The plan `--plan` or `--quick` names (`full` without either).
fn chosen_plan(args: &StudyArgs) -> Result<StudyPlan, Error> {
    let name = match (&args.plan, args.quick) {
        (Some(name), _) => name.as_str(),
        (None, true) => "quick",
        (None, false) => "full",
    };
    StudyPlan::named(name).ok_or_else(|| Error::unknown("plan", name, PLAN_NAMES.iter().copied()))
}

/// Where a plan's study goes by default: `out/study` for the full plan, else
/// `out/study-<plan>`.
fn default_out(plan: &str) -> PathBuf {
    if plan == "full" {
        PathBuf::from("out/study")
    } else {
        PathBuf::from(format!("out/study-{plan}"))
    }
}

fn run_cmd(args: &StudyArgs) -> Result<(), Error> {
    let mut plan = chosen_plan(args)?;
    if !args.cases.is_empty() {
        plan = plan.only_cases(&args.cases)?;
    }
    if let Some(n) = args.repeats {
        if n == 0 {
            return Err(Error::argument("--repeats", "must be at least 1, got 0"));
        }
        plan.repeats = n;
    }
    let dir = args.out.clone().unwrap_or_else(|| default_out(&plan.name));
    let mut progress = Bar::new(args.quiet);
    let (rows, summary) = run_plan(&plan, &dir, &mut progress)?;
    progress.finish();
    let files = report(&dir, &rows)?;
    println!(
        "study `{}`: {} runs measured in {:.0} s, {} already in {} for this code version",
        plan.name,
        summary.measured,
        summary.wall.as_secs_f64(),
        summary.skipped,
        dir.join("study.csv").display()
    );
    println!("wrote {}", list_files(&files));
    Ok(())
}

fn list_files(files: &[PathBuf]) -> String {
    files
        .iter()
        .map(|f| f.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn read_rows(dir: &Path) -> Result<Vec<Row>, Error> {
    let csv = dir.join("study.csv");
    if !csv.exists() {
        return Err(Error::input(
            &csv,
            "does not exist: run `sph study` first, or give the study's folder with --out (the quick study writes out/study-quick; the committed study is in docs/study)",
        ));
    }
    Ok(record::read(&csv)?)
}

fn report_cmd(dir: &Path) -> Result<(), Error> {
    let rows = read_rows(dir)?;
    let files = report(dir, &rows)?;
    println!("wrote {}", list_files(&files));
    Ok(())
}

fn describe(r: &Row) -> String {
    format!(
        "{} ({} particles): error {}, {} on {} threads, {} on 1 thread",
        run_label(r),
        r.particles,
        percent(r.error),
        seconds(r.wall_s_all),
        r.threads_all,
        seconds(r.wall_s_1)
    )
}

fn recommend_cmd(args: &RecommendArgs) -> Result<(), Error> {
    let Some(c) = case(&args.case) else {
        return Err(Error::unknown("case", &args.case, case_names()));
    };
    if !(args.error.is_finite() && args.error > 0.0) {
        return Err(Error::argument(
            "--error",
            format!(
                "must be a positive relative error (0.01 is 1%), got {}",
                args.error
            ),
        ));
    }
    let rows = read_rows(&args.out)?;
    let of: Vec<&Row> = rows.iter().filter(|r| r.case == c.name).collect();
    if of.is_empty() {
        return Err(Error::input(
            args.out.join("study.csv"),
            format!("has no runs of `{}`", c.name),
        ));
    }
    let rec = recommend(&of, args.error);
    println!(
        "{}: headline error `{}`, target {}",
        c.name,
        c.headline,
        percent(Some(args.error))
    );
    match rec.cheapest {
        Some(r) => {
            println!("cheapest that reached it: {}", describe(r));
            match rec.next_cheaper {
                Some(n) => println!("next cheaper, which did not: {}", describe(n)),
                None => println!("no cheaper run was measured"),
            }
        }
        None => {
            println!("no measured configuration reached it");
            if let Some(b) = rec.best {
                println!("most accurate measured: {}", describe(b));
            }
        }
    }
    Ok(())
}

/// The progress bar over a study (hidden when stderr is not a terminal; then one line per
/// run is printed instead, unless quiet).
struct Bar {
    bar: ProgressBar,
    quiet: bool,
    runs: usize,
    label: String,
}

impl Bar {
    fn new(quiet: bool) -> Self {
        let bar = if quiet || !std::io::stderr().is_terminal() {
            ProgressBar::hidden()
        } else {
            let bar = ProgressBar::new(1);
            if let Ok(style) = ProgressStyle::with_template(
                "[{bar:30.cyan/blue}] {percent:>3}% {msg} ({elapsed} elapsed, ETA {eta})",
            ) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar
        };
        Self {
            bar,
            quiet,
            runs: 0,
            label: String::new(),
        }
    }

    fn line(&self, text: String) {
        if self.quiet {
            return;
        }
        if self.bar.is_hidden() {
            println!("{text}");
        } else {
            self.bar.println(text);
        }
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl Progress for Bar {
    fn start(&mut self, runs: usize, cost: f64) {
        self.runs = runs;
        self.bar.set_length(cost.max(1.0) as u64);
        self.bar.set_position(0);
    }

    fn begin(&mut self, k: usize, run: &Run) {
        self.label = format!(
            "[{}/{}] {} {} @ {}",
            k + 1,
            self.runs,
            run.case.name,
            run.config,
            run.level
        );
        self.bar.set_message(self.label.clone());
    }

    fn done(&mut self, _: usize, row: &Row, cost: f64) {
        let what = if row.ok() {
            format!(
                "{} {}, {} (1 thread), {} ({} threads)",
                case(&row.case).map_or("error", |c| c.headline),
                percent(row.error),
                seconds(row.wall_s_1),
                seconds(row.wall_s_all),
                row.threads_all
            )
        } else {
            row.status.clone()
        };
        self.line(format!("{}: {what}", self.label));
        self.bar.inc(cost as u64);
    }

    fn skipped(&mut self, _: &Run) {}
}
