//! `sph check SCHEME`: on seeded random particle sets, compares a library scheme's rates with
//! its hand-written reference (where one exists), checks the properties every correct scheme
//! has (`crate::check::properties`), and compares it effect by effect with its nearest
//! relative in the library (body force: gravity), on 2D sets or, with `--dimension 3`, 3D
//! ones.

use crate::check::catalog::{catalog, find, Entry, CHECK_DX};
use crate::check::{compare, compare_terms, gravity, properties, DEFAULT_SETS};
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
    /// The dimension of the random sets and of the schemes (2 or 3).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub dimension: u8,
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
        ok &= if args.dimension == 3 {
            check_entry::<3>(&e, args.tolerance)
        } else {
            check_entry::<2>(&e, args.tolerance)
        };
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// Checks one entry in `D` dimensions, printing each table; true when every check holds.
fn check_entry<const D: usize>(e: &Entry, tolerance: f64) -> bool {
    let mut ok = true;
    let scheme = e.make_in::<D>();
    if let Some(reference) = e.reference_in::<D>() {
        let report = compare(scheme.as_ref(), reference.as_ref(), &DEFAULT_SETS, CHECK_DX);
        let verdict = if report.worst() <= tolerance {
            "ok"
        } else {
            "DIFFERS"
        };
        ok &= report.worst() <= tolerance;
        println!(
            "{} vs {} in {D}D: {verdict} (tolerance {tolerance:e})\n{report}\n",
            e.name,
            reference.name(),
        );
    }
    let props = properties(scheme.as_ref(), CHECK_DX);
    let verdict = if props.holds() { "ok" } else { "FAILS" };
    ok &= props.holds();
    println!(
        "{}: properties of every correct scheme in {D}D: {verdict}\n{props}",
        e.name
    );
    if let Some(relative) = e.relative.and_then(find) {
        let table = compare_terms(
            scheme.as_ref(),
            relative.make_in::<D>().as_ref(),
            &DEFAULT_SETS,
            CHECK_DX,
            gravity::<D>(),
        );
        println!(
            "{} vs {} in {D}D, effect by effect:\n{table}",
            e.name, relative.name
        );
    }
    ok
}
