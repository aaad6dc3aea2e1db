//! The `sph` program.
//!
//! ```text
//! sph run [SCENE] [--out DIR] [--force] [--end-time T] [--png-at T] [--quiet]
//!         [--checkpoint-steps N] [--checkpoint-seconds S] [--max-particles N]
//! sph run --resume DIR [--end-time T]
//! sph plan [SCENE] [--full]
//! sph bench [SCENE] [--threads N] [--steps N] [--warmup N] [--resolution R] [--scheme NAME]
//! sph explain [SCHEME] [--list]
//! sph check [SCHEME] [--tolerance TOL]
//! sph study [--quick] [--cases a,b] [--out DIR]
//! sph study recommend --case CASE --error E [--out DIR]
//! sph study report [--out DIR]
//! sph new FILE [--from SCENE]
//! ```
//!
//! Exit codes: 0 success; 1 the run failed (the guard stopped it, or output could not be
//! written); 2 the command line or the scene is invalid (nothing has been written).

pub mod bench;
pub mod check;
pub mod checkpoint;
pub mod explain;
pub mod new;
pub mod output_folder;
pub mod plan;
pub mod ranks;
pub mod run;
pub mod study;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// A symbolic SPH scheme compiler: run WCSPH scenes and write ParaView output.
#[derive(Debug, Parser)]
#[command(name = "sph", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// What `sph` can do.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Runs a scene and writes frames (`.vtu` + `.pvd`), `diagnostics.csv` and `frame.png`.
    Run(run::RunArgs),
    /// Prints what a scene will compute: active effects, passes, pair terms, gathers, cost.
    Plan(plan::PlanArgs),
    /// Measures a scene's step: time per step, particle-steps and pair evaluations per
    /// second, where the step's time goes, and memory. Writes nothing.
    Bench(bench::BenchArgs),
    /// Prints the plan a library scheme compiled into (passes, pair terms, gathers, rates).
    Explain(explain::ExplainArgs),
    /// Compares library schemes with their hand-written references on random particle sets.
    Check(check::CheckArgs),
    /// Measures what accuracy costs in time: sweeps resolution, kernel, scheme and fixes on
    /// cases with a known answer, writes `study.csv` and plots.
    Study(study::StudyArgs),
    /// Writes a scene file to start a case from (a copy of a built-in scene).
    New(new::NewArgs),
}

/// Parses the command line and runs it; an error is printed (a scene file's with its source
/// line, see [`crate::Error::render`]) and gives the exit code of its kind.
pub fn main() -> ExitCode {
    let done = match Cli::parse().command {
        Command::Run(args) => run::run(&args),
        Command::Plan(args) => plan::plan(&args),
        Command::Bench(args) => bench::bench(&args),
        Command::Explain(args) => Ok(explain::explain(&args)),
        Command::Check(args) => Ok(check::check(&args)),
        Command::Study(args) => study::study(&args),
        Command::New(args) => Ok(new::new(&args)),
    };
    done.unwrap_or_else(|e| {
        eprintln!("{}", e.render());
        ExitCode::from(e.exit_code())
    })
}
