//! `sph run --resume`: a run killed with SIGKILL at random moments and resumed each time
//! writes exactly what an uninterrupted run writes — every file, to the byte, on one thread
//! and on two — and each kill leaves a `.pvd` that lists only complete frames; a checkpoint that is not the folder's run's is refused and changes nothing; a
//! full disk while a checkpoint is written is reported with the path and leaves the previous
//! checkpoint to resume from.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant, SystemTime};

/// A fresh, empty folder under the system's temporary folder.
fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sph-resume-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `sph` on `threads` threads, quiet.
fn sph(threads: usize, args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_sph"));
    c.env("RAYON_NUM_THREADS", threads.to_string())
        .args(args)
        .arg("--quiet")
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

fn finish(mut c: Command) -> Output {
    c.output().expect("sph runs")
}

/// Every file in `dir` by name, with its bytes.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().into_owned();
            (name, std::fs::read(e.path()).unwrap())
        })
        .collect()
}

fn assert_same_files(expected: &Path, got: &Path) {
    let (a, b) = (files(expected), files(got));
    assert_eq!(
        a.keys().collect::<Vec<_>>(),
        b.keys().collect::<Vec<_>>(),
        "the same files"
    );
    let differ: Vec<&String> = a.keys().filter(|name| b[*name] != a[*name]).collect();
    assert!(differ.is_empty(), "differ: {differ:?}");
}

/// What a kill leaves: every frame the `.pvd` lists is written, and has its complete row in
/// `diagnostics.csv`.
fn assert_consistent(dir: &Path) {
    let pvd = std::fs::read_to_string(dir.join("dam_break.pvd")).unwrap();
    let listed: Vec<&str> = pvd
        .lines()
        .filter_map(|l| l.split("file=\"").nth(1)?.split('"').next())
        .collect();
    assert!(!listed.is_empty(), "{pvd}");
    for file in &listed {
        assert!(dir.join(file).is_file(), "{file} is listed but not written");
    }
    let csv = std::fs::read_to_string(dir.join("diagnostics.csv")).unwrap();
    let rows = csv.matches('\n').count() - 1;
    assert!(
        rows >= listed.len(),
        "{} frames listed, {rows} rows",
        listed.len()
    );
}

fn modified(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path).and_then(|m| m.modified()).ok()
}

/// The dam break to `t = 0.05` (about 1300 steps), a checkpoint every 3 steps.
const RUN: [&str; 8] = [
    "run",
    "dam_break",
    "--end-time",
    "0.05",
    "--checkpoint-steps",
    "3",
    "--out",
    "",
];

fn run_into(dir: &Path) -> Vec<&str> {
    let mut args = RUN.to_vec();
    args[7] = dir.to_str().unwrap();
    args
}

#[test]
fn a_run_killed_five_times_and_resumed_writes_what_an_uninterrupted_run_writes() {
    let root = temp_dir("kill");
    let reference = root.join("reference");
    let out = finish(sph(1, &run_into(&reference)));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let killed = root.join("killed");
    let checkpoint = killed.join("checkpoint.bin");
    let part = killed.join("checkpoint.bin.part");
    let resume = ["run", "--resume", killed.to_str().unwrap()];
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    let mut in_writes = 0;
    for attempt in 0..5 {
        // Alternately one and two threads: a resumed run on either is the same run.
        let threads = 1 + attempt % 2;
        let args = if attempt == 0 {
            run_into(&killed)
        } else {
            resume.to_vec()
        };
        let before = modified(&checkpoint);
        let mut child = sph(threads, &args).spawn().expect("sph starts");
        // This process's first checkpoint, then a random moment later.
        let deadline = Instant::now() + Duration::from_secs(120);
        while modified(&checkpoint) == before {
            assert!(
                child.try_wait().unwrap().is_none(),
                "attempt {attempt} ended early"
            );
            assert!(
                Instant::now() < deadline,
                "attempt {attempt}: no checkpoint"
            );
            std::thread::sleep(Duration::from_millis(1));
        }
        std::thread::sleep(Duration::from_millis(rng.gen_range(0..100)));
        if child.try_wait().unwrap().is_some() {
            let out = child.wait_with_output().unwrap();
            panic!(
                "attempt {attempt}: the run ended ({}) before it was killed: {}",
                out.status,
                String::from_utf8_lossy(&out.stderr)
            );
        }
        child.kill().unwrap(); // SIGKILL
        child.wait().unwrap();
        in_writes += usize::from(part.exists());
        assert_consistent(&killed);
    }
    // A kill during a checkpoint write leaves part of the new checkpoint; the random kills
    // above hit one only by chance (counted below), so one is left here for certain.
    let whole = std::fs::read(&checkpoint).unwrap();
    std::fs::write(&part, &whole[..whole.len() / 3]).unwrap();
    let out = finish(sph(2, &resume));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    println!("{in_writes} of the 5 kills hit a checkpoint write");
    assert_same_files(&reference, &killed);
    std::fs::remove_dir_all(&root).ok();
}

#[test]
fn a_checkpoint_that_is_not_the_runs_is_refused_and_changes_nothing() {
    let root = temp_dir("refuse");
    let dir = root.join("run");
    let d = dir.to_str().unwrap();
    let out = finish(sph(
        2,
        &["run", "taylor_green", "--end-time", "0.01", "--out", d],
    ));
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = |o: &Output| String::from_utf8_lossy(&o.stderr).into_owned();

    // A second run into the folder is refused and told about --resume.
    let again = finish(sph(2, &["run", "taylor_green", "--out", d]));
    assert_eq!(again.status.code(), Some(2));
    assert!(
        stderr(&again).contains(&format!("--resume {d}")),
        "{}",
        stderr(&again)
    );

    // Another scene than the checkpoint's.
    let before = files(&dir);
    let other = finish(sph(2, &["run", "dam_break", "--resume", d]));
    assert_eq!(other.status.code(), Some(2), "{}", stderr(&other));
    assert!(
        stderr(&other).contains("the scene changed"),
        "{}",
        stderr(&other)
    );
    assert_eq!(files(&dir), before, "a refusal changes nothing");

    // A damaged checkpoint.
    let path = dir.join("checkpoint.bin");
    let mut bytes = std::fs::read(&path).unwrap();
    let k = bytes.len() - 100;
    bytes[k] ^= 1;
    std::fs::write(&path, &bytes).unwrap();
    let before = files(&dir);
    let damaged = finish(sph(2, &["run", "--resume", d]));
    assert_eq!(damaged.status.code(), Some(2), "{}", stderr(&damaged));
    let message = stderr(&damaged);
    assert!(
        message.contains("checkpoint.bin") && message.contains("checksum mismatch"),
        "{message}"
    );
    assert_eq!(files(&dir), before, "a refusal changes nothing");
    bytes[k] ^= 1;
    std::fs::write(&path, &bytes).unwrap();

    // The run's flags are the checkpoint's.
    let flag = finish(sph(2, &["run", "--resume", d, "--scheme", "edac"]));
    assert_eq!(flag.status.code(), Some(2), "{}", stderr(&flag));

    // A folder without a checkpoint.
    let empty = root.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let none = finish(sph(2, &["run", "--resume", empty.to_str().unwrap()]));
    assert_eq!(none.status.code(), Some(2));
    assert!(
        stderr(&none).contains("does not exist"),
        "{}",
        stderr(&none)
    );
    std::fs::remove_dir_all(&root).ok();
}

/// A full disk while a checkpoint is written (its `.part` is `/dev/full`): the run stops
/// with the path and the reason, and resumes from the checkpoint before, to what a run
/// without the fault writes. The run is a finished one extended with `--end-time`, which
/// is, to the byte, the run made that long from the start.
#[cfg(unix)]
#[test]
fn a_full_disk_during_a_checkpoint_leaves_the_previous_one_to_resume_from() {
    let root = temp_dir("full");
    let (first, second) = (root.join("first"), root.join("second"));
    let short = |dir: &Path, end: &str| -> Output {
        finish(sph(
            2,
            &[
                "run",
                "taylor_green",
                "--end-time",
                end,
                "--out",
                dir.to_str().unwrap(),
            ],
        ))
    };
    // Ends on output times (every 0.05): a run extended from its end time is the longer run.
    assert!(short(&first, "0.1").status.success());
    assert!(short(&second, "0.05").status.success());
    // `second` goes on to 0.1, first through a full disk.
    let d = second.to_str().unwrap();
    std::os::unix::fs::symlink("/dev/full", second.join("checkpoint.bin.part")).unwrap();
    let full = finish(sph(2, &["run", "--resume", d, "--end-time", "0.1"]));
    let message = String::from_utf8_lossy(&full.stderr);
    assert_eq!(full.status.code(), Some(1), "{message}");
    assert!(
        message.contains("checkpoint.bin.part") && message.contains("No space left"),
        "{message}"
    );
    let resumed = finish(sph(2, &["run", "--resume", d, "--end-time", "0.1"]));
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    assert_same_files(&first, &second);
    std::fs::remove_dir_all(&root).ok();
}

/// With shifting the particles move after the pair list is made, and the next step's
/// density rate uses that list: the checkpoint holds it. The free disc (surface-aware
/// shifting) run to t = 0.5 and extended to 1 with `--resume` writes, to the byte, what the
/// run to 1 writes.
#[test]
fn a_shifted_run_resumes_to_the_bit() {
    let root = temp_dir("shifted");
    let (whole, halves) = (root.join("whole"), root.join("halves"));
    let run = |dir: &Path, end: &str| -> Output {
        finish(sph(
            2,
            &[
                "run",
                "rotating_free_disc",
                "--end-time",
                end,
                "--out",
                dir.to_str().unwrap(),
            ],
        ))
    };
    assert!(run(&whole, "1").status.success());
    assert!(run(&halves, "0.5").status.success());
    let d = halves.to_str().unwrap();
    let resumed = finish(sph(1, &["run", "--resume", d, "--end-time", "1"]));
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    assert_same_files(&whole, &halves);
    std::fs::remove_dir_all(&root).ok();
}
