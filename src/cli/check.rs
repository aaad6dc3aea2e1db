//! `sph check SCHEME`: on seeded random particle sets, compares a library scheme's rates with
//! its hand-written reference (where one exists), checks the properties every correct scheme
//! has (`crate::check::properties`), and compares it effect by effect with its nearest
//! relative in the library (body force: gravity).

use crate::check::catalog::{catalog, find, CHECK_DX};
use crate::check::{compare, compare_terms, properties, DEFAULT_SETS, GRAVITY};
use clap::Args;
use std::process::ExitCode;

/// Arguments of `sph check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// A scheme of the library (`sph explain --list` names them); all when omitted.
    pub scheme: Option<String>,
    /// Largest relative difference accepted.
    #[arg(long, default_value_t = 1e-12)]
    pub tolerance: f64,
}

/// Runs `sph check`: exit code 0 when every difference is within the tolerance, 1 otherwise.
pub fn check(args: &CheckArgs) -> ExitCode {
    let entries = match &args.scheme {
        Some(name) => match find(name) {
            Some(e) => vec![e],
            None => {
                let names: Vec<&str> = catalog().iter().map(|e| e.name).collect();
                eprintln!(
                    "unknown scheme `{name}`; the library has: {}",
                    names.join(", ")
                );
                return ExitCode::from(2);
            }
        },
        None => catalog(),
    };
    let mut ok = true;
    for e in entries {
        let scheme = (e.make)();
        if let Some(reference) = e.reference {
            let reference = reference();
            let report = compare(scheme.as_ref(), reference.as_ref(), &DEFAULT_SETS, CHECK_DX);
            let verdict = if report.worst() <= args.tolerance {
                "ok"
            } else {
                "DIFFERS"
            };
            ok &= report.worst() <= args.tolerance;
            println!(
                "{} vs {}: {verdict} (tolerance {:e})\n{report}\n",
                e.name,
                reference.name(),
                args.tolerance
            );
        }
        let props = properties(scheme.as_ref(), CHECK_DX);
        let verdict = if props.holds() { "ok" } else { "FAILS" };
        ok &= props.holds();
        println!(
            "{}: properties of every correct scheme: {verdict}\n{props}",
            e.name
        );
        if let Some(relative) = e.relative.and_then(find) {
            let table = compare_terms(
                scheme.as_ref(),
                (relative.make)().as_ref(),
                &DEFAULT_SETS,
                CHECK_DX,
                GRAVITY,
            );
            println!(
                "{} vs {}, effect by effect:\n{table}",
                e.name, relative.name
            );
        }
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
