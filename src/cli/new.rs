//! `sph new FILE [--from SCENE]`: writes a scene file to start a case from: a built-in
//! scene's text (default `hydrostatic_probes`, the case of bodies with every kind of field
//! commented), which `sph run FILE` then runs. An existing file is never overwritten.

use crate::scenes::builtin::{builtin, builtin_names};
use clap::Args;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `sph new`.
#[derive(Debug, Args)]
pub struct NewArgs {
    /// The scene file to write (it must not exist).
    pub file: PathBuf,
    /// The built-in scene to copy (default: `hydrostatic_probes`, a case built from bodies).
    #[arg(long, default_value = "hydrostatic_probes")]
    pub from: String,
}

/// Writes the scene file; exit code 2 when the scene is unknown or the file exists.
pub fn new(args: &NewArgs) -> ExitCode {
    let Some(text) = builtin(&args.from) else {
        eprintln!(
            "error: no built-in scene `{}` (built-in: {})",
            args.from,
            builtin_names().join(", ")
        );
        return ExitCode::from(2);
    };
    let file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&args.file);
    let written = file.and_then(|mut f| f.write_all(text.as_bytes()));
    match written {
        Ok(()) => {
            println!(
                "wrote {} (a copy of the built-in `{}`): edit it, then `sph run {}`",
                args.file.display(),
                args.from,
                args.file.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: cannot create {}: {e}", args.file.display());
            ExitCode::from(2)
        }
    }
}
