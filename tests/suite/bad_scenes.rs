//! The corpus of broken scenes, `tests/data/bad_scenes/*.toml`: every subcommand that reads a
//! scene (`sph run`, `sph plan`, `sph bench`) must refuse each of them with exit code 2, no
//! panic, nothing written, and a message located at the offending line.
//!
//! Each file is a small variation of one valid scene (water at rest in a tank, with probes
//! and a measure) with one realistic mistake. Its first line is `# <what is wrong>`, the
//! description the README's troubleshooting table shows; the line the error must point at
//! ends with the comment `# <- error` (on the first line itself when the error is there). A
//! file whose name starts with `syntax_` is not TOML, so its message has no key to name;
//! every other message names the dotted key at fault. The `.csv` files beside them are the
//! particle files some scenes read.
//!
//! The README's section between `<!-- troubleshooting:begin -->` and
//! `<!-- troubleshooting:end -->` is the table of what `sph` says to each file, generated
//! here: the test fails when it differs, and `SPH_UPDATE_README=1` rewrites it instead.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
/// The comment that marks the line an error must point at.
const MARK: &str = "# <- error";
const BEGIN: &str = "<!-- troubleshooting:begin -->";
const END: &str = "<!-- troubleshooting:end -->";
/// A refusal takes milliseconds; a scene that is not refused would run its whole course.
const DEADLINE: Duration = Duration::from_secs(60);

/// One file of the corpus.
struct BadScene {
    path: PathBuf,
    /// The file's name, `x.toml`.
    file: String,
    /// Its first comment: what is wrong with it.
    what: String,
    /// The 1-based line the error must point at.
    line: usize,
    /// Not TOML at all: the message names no key.
    syntax: bool,
}

fn corpus_dir() -> PathBuf {
    Path::new(ROOT).join("tests/data/bad_scenes")
}

fn corpus() -> Vec<BadScene> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(corpus_dir()).expect("tests/data/bad_scenes") {
        let path = entry.unwrap().path();
        if path.extension().and_then(|e| e.to_str()) != Some("toml") {
            continue;
        }
        let file = path.file_name().unwrap().to_str().unwrap().to_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        let first = text.lines().next().unwrap_or_default();
        let what = first
            .strip_prefix("# ")
            .unwrap_or_else(|| panic!("{file}: the first line must be `# <what is wrong>`"))
            .replace(MARK, "")
            .trim()
            .to_owned();
        assert!(!what.is_empty(), "{file}: the first comment is empty");
        let marked: Vec<usize> = (text.lines().enumerate())
            .filter(|(_, l)| l.contains(MARK))
            .map(|(k, _)| k + 1)
            .collect();
        assert_eq!(
            marked.len(),
            1,
            "{file}: exactly one line must end with `{MARK}`, found lines {marked:?}"
        );
        out.push(BadScene {
            syntax: file.starts_with("syntax_"),
            path,
            file,
            what,
            line: marked[0],
        });
    }
    out.sort_by(|a, b| a.file.cmp(&b.file));
    out
}

/// A folder of this test's own under the system's temporary folder, empty.
fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sph-bad-scenes-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// What one subcommand did with one scene.
struct Outcome {
    code: Option<i32>,
    stderr: String,
}

/// Runs `sph args`, its output into files under `scratch` (a pipe that fills would block a
/// program that is never read), killed after [`DEADLINE`].
fn sph(args: &[&str], scratch: &Path) -> Outcome {
    let out = std::fs::File::create(scratch.join("stdout")).unwrap();
    let err_path = scratch.join("stderr");
    let err = std::fs::File::create(&err_path).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_sph"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(out)
        .stderr(err)
        .spawn()
        .expect("sph starts");
    let started = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break Some(status);
        }
        if started.elapsed() > DEADLINE {
            child.kill().ok();
            child.wait().ok();
            break None;
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let mut stderr = std::fs::read_to_string(&err_path).unwrap_or_default();
    if status.is_none() {
        stderr.push_str(&format!("\n(still running after {DEADLINE:?}: killed)"));
    }
    Outcome {
        code: status.and_then(|s| s.code()),
        stderr,
    }
}

/// The subcommands that read a scene, each with the flags that keep a run short and its
/// output in `out`.
const SUBCOMMANDS: [&str; 3] = ["run", "plan", "bench"];

fn args<'a>(subcommand: &'a str, scene: &'a str, out: &'a str) -> Vec<&'a str> {
    match subcommand {
        "run" => vec!["run", scene, "--out", out, "--quiet"],
        "plan" => vec!["plan", scene],
        "bench" => vec![
            "bench",
            scene,
            "--steps",
            "1",
            "--warmup",
            "0",
            "--threads",
            "1",
        ],
        other => unreachable!("{other}"),
    }
}

/// Runs every `(scene, subcommand)` of `jobs` on a few threads; the outcomes in `jobs`' order.
fn run_all(jobs: &[(&BadScene, &str)], scratch: &Path) -> Vec<Outcome> {
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get().clamp(2, 8));
    let chunk = jobs.len().div_ceil(threads);
    std::thread::scope(|s| {
        let handles: Vec<_> = (jobs.chunks(chunk).enumerate())
            .map(|(c, part)| {
                s.spawn(move || {
                    part.iter()
                        .enumerate()
                        .map(|(k, (scene, sub))| {
                            let dir = scratch.join(format!("{c}-{k}"));
                            std::fs::create_dir_all(&dir).unwrap();
                            let out = dir.join("out");
                            let scene_path = scene.path.to_str().unwrap();
                            sph(&args(sub, scene_path, out.to_str().unwrap()), &dir)
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    })
}

/// The message as the README shows it, on one line: its place (` --> FILE:LINE:COLUMN`,
/// the second line of stderr) and its text (the first line, without `error: `), the corpus
/// folder taken off the path, and this machine's memory-based size limit (which differs from
/// machine to machine) replaced by words.
fn readme_message(stderr: &str) -> String {
    let dir = format!("{}/", corpus_dir().display());
    let (limit, memory) = sph::scenes::size_limit::default_limit(2);
    let mut lines = stderr.lines();
    let first = lines.next().unwrap_or_default();
    let message = first.strip_prefix("error: ").unwrap_or(first);
    let place = lines.next().unwrap_or_default().trim_start();
    let one_line = match place.strip_prefix("--> ") {
        Some(place) => format!("{place}: {message}"),
        None => message.to_owned(),
    };
    one_line
        .replace(&dir, "")
        .replace(
            &format!("limit of {limit} particles"),
            "limit of N particles",
        )
        .replace(
            &format!("half of this machine's {:.1} GB", memory / 1e9),
            "half of this machine's memory",
        )
}

/// The README table: one row per file, what is wrong and what `sph` answers.
fn table(corpus: &[BadScene], stderrs: &[String]) -> String {
    let mut t = String::from("| what is wrong | what `sph` says |\n| --- | --- |\n");
    for (scene, stderr) in corpus.iter().zip(stderrs) {
        let cell = |s: &str| s.replace('|', "\\|");
        t.push_str(&format!(
            "| {} | {} |\n",
            cell(&scene.what),
            cell(&readme_message(stderr))
        ));
    }
    t
}

#[test]
fn every_subcommand_refuses_every_bad_scene_with_exit_code_2_at_its_line() {
    let corpus = corpus();
    assert!(
        corpus.len() >= 40,
        "the corpus has {} files, fewer than 40",
        corpus.len()
    );
    let scratch = temp_dir("all");
    let jobs: Vec<(&BadScene, &str)> = (corpus.iter())
        .flat_map(|c| SUBCOMMANDS.iter().map(move |s| (c, *s)))
        .collect();
    let started = Instant::now();
    let outcomes = run_all(&jobs, &scratch);
    println!(
        "{} runs of {} scenes in {:.2} s",
        jobs.len(),
        corpus.len(),
        started.elapsed().as_secs_f64()
    );

    let mut failures = Vec::new();
    let mut first_lines: Vec<(String, &str, String)> = Vec::new();
    for ((scene, sub), outcome) in jobs.iter().zip(&outcomes) {
        let mut fail = |why: String| {
            failures.push(format!(
                "sph {sub} {}: {why}\n{}",
                scene.file, outcome.stderr
            ))
        };
        if outcome.code != Some(2) {
            fail(format!("exit code {:?}, expected 2", outcome.code));
        }
        if outcome.stderr.contains("panicked") {
            fail("it panicked".into());
        }
        // `error: MESSAGE`, then ` --> FILE:LINE:COLUMN` and the line itself, as rustc
        // draws an error.
        let mut lines = outcome.stderr.lines();
        let first = lines.next().unwrap_or_default().to_owned();
        let second = lines.next().unwrap_or_default();
        if !first.starts_with("error: ") {
            fail("the first line of stderr does not start with `error: `".into());
        }
        let place = format!("--> {}:{}:", scene.path.display(), scene.line);
        if !second.trim_start().starts_with(&place) {
            fail(format!(
                "the second line of stderr does not start with `{place}`"
            ));
        }
        if !scene.syntax && !first.starts_with("error: key `") {
            fail("the message names no key".into());
        }
        first_lines.push((scene.file.clone(), sub, first));
    }
    // The output folder of no `sph run` was created.
    for entry in walk(&scratch) {
        if entry.file_name().is_some_and(|n| n == "out") {
            failures.push(format!("{} was created", entry.display()));
        }
    }
    // The three subcommands read a scene the same way: they say the same.
    for triple in first_lines.chunks(SUBCOMMANDS.len()) {
        let (file, _, said) = &triple[0];
        for (_, sub, other) in &triple[1..] {
            if other != said {
                failures.push(format!(
                    "{file}: `sph {sub}` says\n  {other}\nbut `sph {}` says\n  {said}",
                    SUBCOMMANDS[0]
                ));
            }
        }
    }
    std::fs::remove_dir_all(&scratch).ok();
    assert!(
        failures.is_empty(),
        "{} failures:\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

/// Every path under `dir`.
fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let path = entry.path();
        if path.is_dir() {
            out.extend(walk(&path));
        }
        out.push(path);
    }
    out
}

#[test]
fn the_readme_troubleshooting_table_is_what_sph_says_to_the_corpus() {
    let corpus = corpus();
    let scratch = temp_dir("readme");
    let jobs: Vec<(&BadScene, &str)> = corpus.iter().map(|c| (c, "plan")).collect();
    let stderrs: Vec<String> = run_all(&jobs, &scratch)
        .into_iter()
        .map(|o| o.stderr)
        .collect();
    std::fs::remove_dir_all(&scratch).ok();
    let expected = table(&corpus, &stderrs);

    let path = Path::new(ROOT).join("README.md");
    let readme = std::fs::read_to_string(&path).unwrap();
    let a = readme
        .find(BEGIN)
        .unwrap_or_else(|| panic!("README has no `{BEGIN}`"));
    let b = a + readme[a..]
        .find(END)
        .unwrap_or_else(|| panic!("README has no `{END}` after `{BEGIN}`"));
    let section = &readme[a + BEGIN.len()..b];
    if section.trim() == expected.trim() {
        return;
    }
    if std::env::var_os("SPH_UPDATE_README").is_some_and(|v| v == "1") {
        let updated = format!("{}{BEGIN}\n{expected}{}", &readme[..a], &readme[b..]);
        std::fs::write(&path, updated).unwrap();
        println!("README.md: the troubleshooting table rewritten from the corpus");
        return;
    }
    panic!(
        "the README's troubleshooting table differs from what sph says to tests/data/bad_scenes/ \
         (rerun with SPH_UPDATE_README=1 to rewrite it); expected:\n{expected}"
    );
}
