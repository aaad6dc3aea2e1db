//! `sph::cli::output_folder`: which files are a run's, and what a new run does with a
//! folder holding one.

use sph::cli::output_folder::{is_run_file, prepare};
use std::path::{Path, PathBuf};

#[test]
fn run_files_are_known_by_name() {
    for name in [
        "frame_00000.vtu",
        "frame_12345.vtu.part",
        "dam_break.pvd",
        "dam_break.pvd.part",
        "diagnostics.csv",
        "report.json",
        "failed.vtu",
        // A run over several ranks: a frame's `.pvtu` and pieces, a rank's checkpoint part.
        "frame_00003.pvtu",
        "frame_00003.rank0001.vtu",
        "checkpoint.rank0002.step000000120.bin",
        "checkpoint.rank0002.step000000120.bin.part",
    ] {
        assert!(is_run_file(name), "{name}");
    }
    for name in [
        "frame_.vtu",
        "frame_01a.vtu",
        "notes.txt",
        "mesh.vtu",
        "scene.toml",
        "frame_00003.rank.vtu",
        "frame_x.pvtu",
        "checkpoint.rank0002.bin",
    ] {
        assert!(!is_run_file(name), "{name}");
    }
}

fn folder(files: &[&str]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "sph-output-folder-{}-{}",
        std::process::id(),
        files.join("+")
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in files {
        std::fs::write(dir.join(f), "x").unwrap();
    }
    dir
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    v.sort();
    v
}

#[test]
fn a_folder_with_an_earlier_run_is_refused_and_left_as_it_was() {
    let dir = folder(&[
        "frame_00000.vtu",
        "frame_00001.vtu",
        "tank.pvd",
        "notes.txt",
    ]);
    let e = prepare(&dir, false).unwrap_err();
    // Bad input, not a failed write: the folder is named, and the program exits with 2.
    assert!(
        matches!(&e, sph::Error::Input { path, .. } if path == &dir),
        "{e:?}"
    );
    assert_eq!(e.exit_code(), 2);
    let e = e.to_string();
    assert!(
        e.contains("holds an earlier run (2 frames, tank.pvd)"),
        "{e}"
    );
    assert!(e.contains("--force"), "{e}");
    assert_eq!(names(&dir).len(), 4);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn force_removes_the_run_files_and_nothing_else() {
    let dir = folder(&[
        "frame_00000.vtu",
        "tank.pvd",
        "diagnostics.csv",
        "notes.txt",
        "mesh.vtu",
    ]);
    prepare(&dir, true).unwrap();
    assert_eq!(names(&dir), ["mesh.vtu", "notes.txt"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn part_files_of_a_killed_run_are_removed_without_force() {
    let dir = folder(&["frame_00003.vtu.part", "notes.txt"]);
    prepare(&dir, false).unwrap();
    assert_eq!(names(&dir), ["notes.txt"]);
    std::fs::remove_dir_all(&dir).unwrap();
    // A folder that does not exist is ready.
    prepare(&dir, false).unwrap();
}
