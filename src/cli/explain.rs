//! `sph explain SCHEME`: prints the plan a library scheme compiled into.

use crate::schemes::catalog::{catalog, find};
use clap::Args;
use std::process::ExitCode;

/// Arguments of `sph explain`.
#[derive(Debug, Args)]
pub struct ExplainArgs {
    /// A scheme of the library (`sph explain --list` names them).
    pub scheme: Option<String>,
    /// List the library's schemes.
    #[arg(long)]
    pub list: bool,
}

/// Prints the list of schemes, one per line.
pub fn print_list() {
    for e in catalog() {
        println!("{:<30} {}", e.name, e.summary);
    }
}

/// Runs `sph explain`.
pub fn explain(args: &ExplainArgs) -> ExitCode {
    let Some(name) = args.scheme.as_deref().filter(|_| !args.list) else {
        print_list();
        return ExitCode::SUCCESS;
    };
    match find(name) {
        Some(e) => {
            println!("scheme `{}`: {}\n", e.name, e.summary);
            println!("{}", e.plan());
            ExitCode::SUCCESS
        }
        None => {
            let names: Vec<&str> = catalog().iter().map(|e| e.name).collect();
            eprintln!(
                "unknown scheme `{name}`; the library has: {}",
                names.join(", ")
            );
            ExitCode::from(2)
        }
    }
}
