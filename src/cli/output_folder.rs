//! The output folder of `sph run`: which files in it belong to a run, and what a new run may
//! do with a folder that already holds one.
//!
//! A run writes only files of known names ([`is_run_file`]): its frames `frame_NNNNN.vtu`
//! (over several ranks `frame_NNNNN.pvtu` and its pieces `frame_NNNNN.rankRRRR.vtu`), the
//! collection `*.pvd`, `diagnostics.csv`/`.png`, `probes.csv`/`.png`, `frame.png`,
//! `report.txt`/`.json`, `last_good.vtu`, `failed.vtu`, `checkpoint.bin` (and its ranks' parts
//! `checkpoint.rankRRRR.stepSSSSSSSSS.bin`), and the `.part` files
//! it writes them through (a `.part` is left only where a run was killed while writing). Before
//! a run:
//!
//! - a folder holding a finished run file is refused, naming what is there, and left as it
//!   is, unless `--force`, which removes the run files and nothing else (a user's own files
//!   in the folder stay);
//! - otherwise the `.part` files are removed (they are never a finished file);
//! - `--resume` goes on with the run in the folder: only its `.part` files are removed
//!   ([`remove_parts`]), the rest is cut back to the checkpoint by `sph run` itself.

use crate::Error;
use std::path::{Path, PathBuf};

/// The fixed names a run writes (besides its frames and its `.pvd`).
const RUN_FILES: [&str; 10] = [
    "diagnostics.csv",
    "diagnostics.png",
    "probes.csv",
    "probes.png",
    "frame.png",
    "report.txt",
    "report.json",
    "last_good.vtu",
    "failed.vtu",
    "checkpoint.bin",
];

/// Whether a file name is one `sph run` writes (a `.part` counts as its file).
pub fn is_run_file(name: &str) -> bool {
    let name = name.strip_suffix(".part").unwrap_or(name);
    RUN_FILES.contains(&name)
        || name.ends_with(".pvd")
        || is_frame(name)
        || is_checkpoint_piece(name)
}

/// Digits only, at least one.
fn digits(s: &str) -> Option<usize> {
    (!s.is_empty() && s.bytes().all(|b| b.is_ascii_digit()))
        .then(|| s.parse().ok())
        .flatten()
}

/// The number of a frame file: `frame_K.vtu` (one process), `frame_K.pvtu` and its pieces
/// `frame_K.rankR.vtu` (several ranks), `K` and `R` digits.
pub fn frame_number(name: &str) -> Option<usize> {
    let rest = name.strip_prefix("frame_")?;
    if let Some(k) = rest.strip_suffix(".pvtu") {
        return digits(k);
    }
    let rest = rest.strip_suffix(".vtu")?;
    match rest.split_once(".rank") {
        Some((k, r)) => digits(r).and(digits(k)),
        None => digits(rest),
    }
}

fn is_frame(name: &str) -> bool {
    frame_number(name).is_some()
}

/// A rank's part of a checkpoint, `checkpoint.rankR.stepS.bin` (see
/// [`super::checkpoint::piece_name`]).
pub fn is_checkpoint_piece(name: &str) -> bool {
    name.strip_prefix("checkpoint.rank")
        .and_then(|rest| rest.strip_suffix(".bin"))
        .and_then(|rest| rest.split_once(".step"))
        .is_some_and(|(r, s)| digits(r).is_some() && digits(s).is_some())
}

/// Makes `dir` ready for a new run: removes its `.part` files and, with `force`, its run
/// files; without `force`, a folder holding a finished run file is an `Err` that names the
/// folder and what is in it. A folder that does not exist yet is ready.
pub fn prepare(dir: &Path, force: bool) -> Result<(), Error> {
    let (parts, finished) = run_files(dir)?;
    if !finished.is_empty() && !force {
        return Err(Error::input(dir, refusal(dir, &finished)));
    }
    remove(&parts)?;
    if force {
        remove(&finished)?;
    }
    Ok(())
}

/// Removes the `.part` files a killed run left in `dir`, and nothing else.
pub fn remove_parts(dir: &Path) -> Result<(), Error> {
    remove(&run_files(dir)?.0)
}

fn remove(paths: &[PathBuf]) -> Result<(), Error> {
    for path in paths {
        std::fs::remove_file(path).map_err(|e| Error::io(path, "cannot remove", e))?;
    }
    Ok(())
}

/// The run files in `dir`, sorted: its `.part` files, and its finished ones (none for a
/// folder that does not exist).
fn run_files(dir: &Path) -> Result<(Vec<PathBuf>, Vec<PathBuf>), Error> {
    let entries = match std::fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Default::default()),
        Err(e) => return Err(Error::io(dir, "cannot read the output folder", e)),
    };
    let mut found: Vec<PathBuf> = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| Error::io(dir, "cannot read the output folder", e))?;
        let name = entry.file_name();
        let Some(name) = name.to_str() else { continue };
        if entry.file_type().is_ok_and(|t| t.is_file()) && is_run_file(name) {
            found.push(entry.path());
        }
    }
    found.sort();
    Ok(found
        .into_iter()
        .partition(|p| p.extension().is_some_and(|e| e == "part")))
}

/// The message for a folder that holds an earlier run.
fn refusal(dir: &Path, finished: &[PathBuf]) -> String {
    let names: Vec<String> = finished
        .iter()
        .filter_map(|p| p.file_name()?.to_str().map(str::to_owned))
        .collect();
    // A frame over ranks is a `.pvtu` and its pieces: counted once.
    let mut numbers: Vec<usize> = names.iter().filter_map(|n| frame_number(n)).collect();
    numbers.sort_unstable();
    numbers.dedup();
    let frames = numbers.len();
    let mut listed: Vec<String> = names.iter().filter(|n| !is_frame(n)).cloned().collect();
    if frames > 0 {
        listed.insert(
            0,
            format!("{frames} frame{}", if frames == 1 { "" } else { "s" }),
        );
    }
    let resume = if names.iter().any(|n| n == "checkpoint.bin") {
        format!(", `--resume {}` to go on with it", dir.display())
    } else {
        String::new()
    };
    format!(
        "the output folder holds an earlier run ({}); give `--force` to replace it (its run \
         files are removed, nothing else){resume} or `--out` another folder",
        listed.join(", ")
    )
}
