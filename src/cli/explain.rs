//! `sph explain SCHEME`: prints the plan a library scheme compiled into, or with `--stage S`
//! any stage of its compilation (`syntax`: the block with `extends` resolved, `checked`,
//! `graph`, `plan`, `emit`); `sph explain --kernel NAME` a library kernel as written and as
//! compiled (its pieces and derived gradient).

use crate::check::catalog::{catalog, find};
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
    /// Show a library kernel (`--kernel list` names them).
    #[arg(long, value_name = "NAME")]
    pub kernel: Option<String>,
    /// Show one stage of the scheme's compilation: syntax (the block, `extends` resolved),
    /// checked, graph, plan (every effect on) or emit (the generated code).
    #[arg(long, value_name = "STAGE", value_parser = ["syntax", "checked", "graph", "plan", "emit"])]
    pub stage: Option<String>,
}

/// Prints the library's schemes (the names scenes, `--scheme` and `extends` take), then the
/// further effect sets `sph check` compares with hand-written references, one per line.
pub fn print_list() {
    let (schemes, sets): (Vec<_>, Vec<_>) = catalog()
        .into_iter()
        .partition(|e| crate::schemes::find_scheme(e.name).is_some());
    println!("schemes (for [scheme] name, --scheme and extends):");
    for e in schemes {
        println!("  {:<30} {}", e.name, e.summary);
    }
    println!("effect sets of those checked against hand-written references (sph explain and sph check take them):");
    for e in sets {
        println!("  {:<30} {}", e.name, e.summary);
    }
}

/// Runs `sph explain`.
pub fn explain(args: &ExplainArgs) -> ExitCode {
    if let Some(k) = &args.kernel {
        return match crate::kernels::by_name(k) {
            Some(def) => {
                println!("{}", crate::kernels::describe(def));
                ExitCode::SUCCESS
            }
            None if k == "list" => {
                for def in crate::kernels::LIBRARY {
                    println!("{:<16} {}", def.name, def.summary);
                }
                ExitCode::SUCCESS
            }
            None => {
                eprintln!(
                    "unknown kernel `{k}`; the library has: {}",
                    crate::kernels::names().join(", ")
                );
                ExitCode::from(2)
            }
        };
    }
    let Some(name) = args.scheme.as_deref().filter(|_| !args.list) else {
        print_list();
        return ExitCode::SUCCESS;
    };
    match find(name) {
        Some(e) => match &args.stage {
            Some(stage) => {
                let scheme = e.make();
                match scheme.stages().iter().find(|(s, _)| s == stage) {
                    Some((_, text)) => {
                        println!("{text}");
                        ExitCode::SUCCESS
                    }
                    None => {
                        eprintln!("`{}` is not a compiled scheme: it has no stages", e.name);
                        ExitCode::from(2)
                    }
                }
            }
            None => {
                println!("scheme `{}`: {}\n", e.name, e.summary);
                println!("{}", e.plan());
                ExitCode::SUCCESS
            }
        },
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
