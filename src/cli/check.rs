//! `sph check SCHEME`: compares a library scheme's rates with its hand-written reference on
//! seeded random particle sets and prints the largest difference per field.

use crate::check::{compare, DEFAULT_SETS};
use crate::schemes::catalog::{catalog, find, CHECK_DX};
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
        let Some(reference) = e.reference else {
            println!("{}: no hand-written reference to check against", e.name);
            continue;
        };
        let (scheme, reference) = ((e.make)(), reference());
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
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
