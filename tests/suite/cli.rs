//! The `sph` program end to end: a bad scene is refused before anything is written, a short
//! Taylor–Green run writes every output file, `sph study recommend` reads a study and
//! `sph study --plan` names the plan.

use std::path::PathBuf;
use std::process::{Command, Output};

/// A fresh, empty folder under the system's temporary folder.
fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sph-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn sph(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sph"))
        .args(args)
        .output()
        .expect("sph runs")
}

#[test]
fn a_misspelt_key_is_refused_and_nothing_is_written() {
    let dir = temp_dir("bad");
    let text = sph::scenes::builtin::builtin("taylor_green")
        .unwrap()
        .replace("resolution =", "resolutoin =");
    let line = text
        .lines()
        .position(|l| l.starts_with("resolutoin"))
        .unwrap()
        + 1;
    let scene = dir.join("bad.toml");
    std::fs::write(&scene, &text).unwrap();
    let out = dir.join("out");

    let run = sph(&[
        "run",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("resolutoin"), "{stderr}");
    assert!(stderr.contains(&format!("bad.toml:{line}:")), "{stderr}");
    assert!(
        !out.exists(),
        "the output folder must not be created for an invalid scene"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_short_taylor_green_run_writes_its_output() {
    let dir = temp_dir("tgv");
    let out = dir.join("out");
    let run = sph(&[
        "run",
        "taylor_green",
        "--end-time",
        "0.02",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(
        run.status.code(),
        Some(0),
        "stderr: {stderr}\nstdout: {}",
        String::from_utf8_lossy(&run.stdout)
    );

    let csv = std::fs::read_to_string(out.join("diagnostics.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert!(
        header.contains(&"t") && header.contains(&"kinetic_energy"),
        "{header:?}"
    );
    let rows: Vec<&str> = lines.collect();
    assert!(rows.len() >= 2, "{csv}");
    let t_col = header.iter().position(|h| *h == "t").unwrap();
    let t_last: f64 = rows
        .last()
        .unwrap()
        .split(',')
        .nth(t_col)
        .unwrap()
        .parse()
        .unwrap();
    assert!(t_last >= 0.02, "the last row is at the end time: {csv}");

    let names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().any(|n| n.ends_with(".pvd")), "{names:?}");
    assert!(
        names
            .iter()
            .any(|n| n.starts_with("frame_") && n.ends_with(".vtu")),
        "{names:?}"
    );
    for picture in ["frame.png", "diagnostics.png"] {
        let png = std::fs::read(out.join(picture)).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{picture}");
    }

    // A second run into the same folder is refused and changes nothing; `--force` replaces
    // the run's files and leaves the user's own.
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    std::fs::write(out.join("frame_00099.vtu.part"), "killed").unwrap();
    let listing = |dir: &std::path::Path| {
        let mut v: Vec<(String, u64)> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| {
                let e = e.unwrap();
                (
                    e.file_name().to_string_lossy().into_owned(),
                    e.metadata().unwrap().len(),
                )
            })
            .collect();
        v.sort();
        v
    };
    let before = listing(&out);
    let again = [
        "run",
        "taylor_green",
        "--end-time",
        "0.01",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ];
    let refused = sph(&again);
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("holds an earlier run") && stderr.contains("--force"),
        "{stderr}"
    );
    assert_eq!(listing(&out), before, "a refused run changes nothing");
    let forced = sph(&[&again[..], &["--force"]].concat());
    assert!(
        forced.status.success(),
        "{}",
        String::from_utf8_lossy(&forced.stderr)
    );
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    // The CSV is the new run's: it ends at its end time, 0.01, not the first run's 0.02.
    let csv = std::fs::read_to_string(out.join("diagnostics.csv")).unwrap();
    let last: f64 = csv
        .lines()
        .last()
        .unwrap()
        .split(',')
        .nth(t_col)
        .unwrap()
        .parse()
        .unwrap();
    assert!((0.01..0.015).contains(&last), "{csv}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn study_recommend_reads_a_study_and_refuses_bad_arguments() {
    let study = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/study");
    let text = |o: &Output| {
        format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    };
    let reached = sph(&[
        "study",
        "recommend",
        "--case",
        "taylor_green",
        "--error",
        "0.5",
        "--out",
        study,
    ]);
    assert_eq!(reached.status.code(), Some(0), "{}", text(&reached));
    assert!(
        text(&reached).contains("cheapest that reached it: "),
        "{}",
        text(&reached)
    );
    let missed = sph(&[
        "study",
        "recommend",
        "--case",
        "taylor_green",
        "--error",
        "1e-9",
        "--out",
        study,
    ]);
    assert_eq!(missed.status.code(), Some(0), "{}", text(&missed));
    assert!(
        text(&missed).contains("no measured configuration reached it")
            && text(&missed).contains("most accurate measured: "),
        "{}",
        text(&missed)
    );
    let unknown = sph(&[
        "study",
        "recommend",
        "--case",
        "taylor_gren",
        "--error",
        "0.01",
        "--out",
        study,
    ]);
    assert_eq!(unknown.status.code(), Some(2));
    assert!(
        text(&unknown).contains("unknown case `taylor_gren`")
            && text(&unknown).contains("taylor_green"),
        "{}",
        text(&unknown)
    );
    let negative = sph(&[
        "study",
        "recommend",
        "--case",
        "poiseuille",
        "--error",
        "-1",
        "--out",
        study,
    ]);
    assert_eq!(negative.status.code(), Some(2));
    assert!(
        text(&negative).contains("--error: must be a positive"),
        "{}",
        text(&negative)
    );

    // A study of an unknown case is refused before anything is written.
    let dir = temp_dir("study");
    let out = dir.join("out");
    let bad = sph(&[
        "study",
        "--quick",
        "--cases",
        "dam_brake",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2), "{}", text(&bad));
    assert!(
        text(&bad).contains("unknown case `dam_brake`; did you mean `dam_break`?"),
        "{}",
        text(&bad)
    );
    assert!(!out.exists(), "nothing may be written for a bad --cases");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn study_plans_are_chosen_by_name_and_an_unknown_one_is_refused() {
    let text = |o: &Output| {
        format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    };
    let dir = temp_dir("study-plan");
    let out = dir.join("out");
    let out = out.to_str().unwrap();
    let unknown = sph(&["study", "--plan", "3D", "--out", out]);
    assert_eq!(unknown.status.code(), Some(2), "{}", text(&unknown));
    assert!(
        text(&unknown).contains("unknown plan `3D`; did you mean `3d`? (known: quick, full, 3d)"),
        "{}",
        text(&unknown)
    );
    // The 3d plan has the 3D cases only; --quick with --plan names two plans.
    let two_d = sph(&[
        "study",
        "--plan",
        "3d",
        "--cases",
        "dam_break",
        "--out",
        out,
    ]);
    assert_eq!(two_d.status.code(), Some(2), "{}", text(&two_d));
    assert!(
        text(&two_d).contains("unknown case `dam_break`")
            && text(&two_d).contains(
                "(known: taylor_green_3d, poiseuille_3d, hydrostatic_tank_3d, dam_break_3d)"
            ),
        "{}",
        text(&two_d)
    );
    let both = sph(&["study", "--quick", "--plan", "3d", "--out", out]);
    assert_eq!(both.status.code(), Some(2), "{}", text(&both));
    assert!(
        !dir.join("out").exists(),
        "nothing may be written for a bad plan"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn plan_prints_the_active_effects_passes_and_costs_of_a_scene() {
    let tgv = sph(&["plan", "taylor_green"]);
    let text = String::from_utf8_lossy(&tgv.stdout);
    assert_eq!(
        tgv.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&tgv.stderr)
    );
    assert!(
        text.contains("active effects: continuity, diffusion, pressure, viscosity\n"),
        "{text}"
    );
    assert!(
        text.contains("pass `density`") && text.contains("pass `momentum`"),
        "{text}"
    );
    assert!(text.contains("per pair (estimate):"), "{text}");
    // No walls and no gravity in the periodic box: nothing about them in the plan.
    assert!(!text.contains("gravity"), "{text}");
    // Its `[shifting]` (anti-clumping on, no surface in a periodic box) is said; the
    // channel has none.
    assert!(
        text.contains("shifting after each step: δ⁺ (Sun et al. 2017), beta 4, anti-clumping R = 0.2, n = 4, free-surface detection off"),
        "{text}"
    );
    let poiseuille = String::from_utf8_lossy(&sph(&["plan", "poiseuille"]).stdout).to_string();
    assert!(
        poiseuille.contains("sums of: pressure, viscosity_morris"),
        "{poiseuille}"
    );
    assert!(!poiseuille.contains("diffusion"), "{poiseuille}");
    assert!(!poiseuille.contains("shifting"), "{poiseuille}");

    // A scene with an unused parameter plans, and warns with the file and line.
    let dir = temp_dir("plan");
    let scene = dir.join("tank.toml");
    let text = sph::scenes::builtin::builtin("hydrostatic_tank")
        .unwrap()
        .replace(
            "effects = [\"diffusion\", \"viscosity\", \"gravity\"]",
            "effects = [\"diffusion\", \"gravity\"]",
        );
    std::fs::write(&scene, &text).unwrap();
    let run = sph(&["plan", scene.to_str().unwrap()]);
    let (out, err) = (
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr),
    );
    assert_eq!(run.status.code(), Some(0), "{err}");
    let line = text
        .lines()
        .position(|l| l.starts_with("params =") && l.contains("alpha = 0.05"))
        .unwrap()
        + 1;
    assert!(
        err.contains("warning: key `scheme.params.alpha`")
            && err.contains(&format!("--> {}:{line}:", scene.display())),
        "{err}"
    );
    assert!(
        err.contains("key `scheme.params.alpha`: unused: `alpha` sets `nu`, which is read only by `viscosity`"),
        "{err}"
    );
    assert!(!out.contains("ug_j"), "{out}");
    assert!(out.contains("viscous not applied"), "{out}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn scheme_flag_runs_another_library_scheme_and_refuses_an_unknown_one() {
    let dir = temp_dir("scheme");
    let out = dir.join("out");
    let bad = sph(&[
        "run",
        "dam_break",
        "--scheme",
        "edak",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert_eq!(bad.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("did you mean `edac`"), "{stderr}");
    assert!(!out.exists(), "nothing is written for an unknown scheme");
    let run = sph(&[
        "run",
        "dam_break",
        "--scheme",
        "edac",
        "--end-time",
        "0.01",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    // The run's diagnostics exist, and the mapped scene switched EDAC's damping on.
    assert!(out.join("diagnostics.csv").is_file());
    let spec = sph::scenes::spec::SceneSpec::builtin("dam_break").unwrap();
    let edac = sph::schemes::find_scheme("edac").unwrap();
    let mapped = sph::scenes::variant::with_scheme(&spec, &edac);
    assert!(mapped.scheme.effects.iter().any(|e| e == "damping"));
    assert!(!mapped.scheme.effects.iter().any(|e| e == "diffusion"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sph_new_writes_a_scene_that_plans_and_never_overwrites() {
    let dir = temp_dir("new");
    let file = dir.join("my_case.toml");
    let path = file.to_str().unwrap();
    let made = sph(&["new", path]);
    assert!(
        made.status.success(),
        "{}",
        String::from_utf8_lossy(&made.stderr)
    );
    let text = std::fs::read_to_string(&file).unwrap();
    assert_eq!(
        text,
        sph::scenes::builtin::builtin("hydrostatic_probes").unwrap()
    );
    // The written file is a case of bodies that `sph plan` reads: its bodies and probes.
    let plan = sph(&["plan", path]);
    let shown = String::from_utf8_lossy(&plan.stdout);
    assert!(
        plan.status.success(),
        "{}",
        String::from_utf8_lossy(&plan.stderr)
    );
    assert!(
        shown.contains("body `water` (Fluid): 800 particles"),
        "{shown}"
    );
    assert!(shown.contains("probe `surface`: Elevation"), "{shown}");
    // A second `new` refuses to overwrite (even an edited file), and an unknown scene is named.
    std::fs::write(&file, "edited").unwrap();
    let again = sph(&["new", path]);
    assert_eq!(again.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "edited");
    let unknown = sph(&[
        "new",
        dir.join("b.toml").to_str().unwrap(),
        "--from",
        "nope",
    ]);
    assert_eq!(unknown.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("no built-in scene `nope`"));
    assert!(!dir.join("b.toml").exists());
}

#[test]
fn explain_prints_each_stage_of_a_library_schemes_compilation() {
    let stage = |s: &str| {
        let out = sph(&["explain", "sun2017", "--stage", s]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    // `syntax` is the block with `extends mueller2024` resolved: the parent's items are in it.
    let syntax = stage("syntax");
    assert!(syntax.contains("scheme Sun2017 {"), "{syntax}");
    assert!(syntax.contains("effect pressure:"), "{syntax}");
    assert!(!syntax.contains("extends"), "{syntax}");
    assert!(stage("checked").contains("limit viscous"));
    assert!(stage("graph").contains("[shifting] after_step x +="));
    assert!(stage("plan").contains("pair pass `Momentum`"));
    assert!(stage("emit").contains("impl < const D : usize >"));
    let bad = sph(&["explain", "sun2017", "--stage", "typed"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("possible values"));
}

/// `sph bench` measures a scene's steps: the split of the step covers the whole of it, the
/// pair evaluations are the stored pairs times the two rate passes of a kick-drift-kick step
/// (the paper's scheme on the Poiseuille channel, a Verlet list whose pairs do not change in
/// five steps), and bad counts are refused before anything runs.
#[test]
fn bench_reports_the_split_of_a_step_and_refuses_bad_counts() {
    let run = sph(&[
        "bench",
        "poiseuille",
        "--threads",
        "1",
        "--steps",
        "5",
        "--warmup",
        "1",
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert_eq!(
        run.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let line = |key: &str| {
        stdout
            .lines()
            .find(|l| l.starts_with(key))
            .unwrap_or_else(|| panic!("no `{key}` line in:\n{stdout}"))
            .to_string()
    };
    assert!(line("threads:").contains("serial"), "{stdout}");
    let shares: f64 = line("split:")
        .split('%')
        .filter_map(|part| part.rsplit(' ').next()?.parse::<f64>().ok())
        .sum();
    assert!(
        (shares - 100.0).abs() < 0.6,
        "the shares sum to {shares}: {stdout}"
    );
    let number_before = |l: &str, end: &str| -> f64 {
        let head = &l[..l.find(end).unwrap_or_else(|| panic!("{end} in {l}"))];
        head.rsplit(['(', ' ', ':'])
            .find(|s| !s.is_empty())
            .unwrap()
            .parse()
            .unwrap()
    };
    let pairs = number_before(&line("particles:"), " (");
    let per_step = number_before(&line("pair evaluations"), " per step");
    assert_eq!(per_step, 2.0 * pairs, "{stdout}");
    // The plain baseline is the dam break's: not printed for another scene.
    assert!(!stdout.contains("plain baseline"), "{stdout}");

    for (flag, value) in [("--steps", "0"), ("--threads", "0"), ("--resolution", "0")] {
        let bad = sph(&["bench", "poiseuille", flag, value]);
        let stderr = String::from_utf8_lossy(&bad.stderr);
        assert_eq!(bad.status.code(), Some(2), "{flag} {value}: {stderr}");
        assert!(stderr.contains(flag), "{flag} {value}: {stderr}");
        assert!(bad.stdout.is_empty(), "{flag} {value}: nothing measured");
    }
}

/// `sph bench` on the built-in dam break also times the plain hand-written dam break at the
/// same resolution and prints the ratios: the per-step one is this scene's median over the
/// baseline's.
#[test]
fn bench_of_the_dam_break_compares_it_with_the_plain_baseline() {
    let run = sph(&[
        "bench",
        "dam_break",
        "--threads",
        "1",
        "--resolution",
        "10",
        "--steps",
        "20",
        "--warmup",
        "2",
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert_eq!(run.status.code(), Some(0), "{stdout}");
    let number_after = |l: &str, start: &str| -> f64 {
        let tail = &l[l.find(start).unwrap_or_else(|| panic!("{start} in {l}")) + start.len()..];
        let end = tail.find([' ', ',']).unwrap_or(tail.len());
        tail[..end].parse().unwrap()
    };
    let line = |key: &str| {
        (stdout.lines())
            .find(|l| l.starts_with(key))
            .unwrap_or_else(|| panic!("no `{key}` line in:\n{stdout}"))
    };
    let generated = number_after(line("time per step:"), "median ");
    let baseline = line("plain baseline");
    assert!(baseline.contains("a/dx = 10"), "{baseline}");
    let plain = number_after(baseline, "): median ");
    let ratio = number_after(baseline, "this scene / plain: ");
    assert!(plain > 0.0, "{baseline}");
    // The printed figures are rounded (3 decimals of ms, 2 of the ratio).
    let expected = generated / plain;
    assert!(
        (ratio - expected).abs() <= 0.01 + expected * 2e-3 / plain.min(generated),
        "ratio {ratio}, {generated} / {plain} = {expected}: {stdout}"
    );
}

/// Output piped into a reader that stops early ends the program quietly: no panic message.
#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_the_program_without_a_panic() {
    use std::io::Read;
    let mut child = Command::new(env!("CARGO_BIN_EXE_sph"))
        .args(["explain", "mueller2024", "--stage", "emit"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("sph runs");
    let mut first = [0u8; 16];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // The reading end is closed here: the program's next writes fail.
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_ne!(out.status.code(), Some(101), "{stderr}");
}

/// `sph explain` lists the schemes `--scheme` takes apart from the effect sets only `sph
/// explain` and `sph check` take, and every name of the first list runs with `--scheme`.
#[test]
fn explain_lists_as_schemes_only_what_scheme_takes() {
    let out = sph(&["explain"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    let (schemes, sets) = stdout
        .split_once("effect sets of those")
        .expect("two lists");
    let mut listed: Vec<&str> = schemes
        .lines()
        .skip(1)
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    let mut library = sph::schemes::scheme_names();
    listed.sort_unstable();
    library.sort_unstable();
    assert_eq!(listed, library, "{stdout}");
    let set_names: Vec<&str> = sets
        .lines()
        .skip(1)
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(set_names.contains(&"mueller2024_morris"), "{stdout}");
    for name in set_names {
        assert!(
            sph::schemes::find_scheme(name).is_none(),
            "{name} is a scheme"
        );
        let explained = sph(&["explain", name]);
        assert_eq!(explained.status.code(), Some(0), "sph explain {name}");
    }
}

/// A folder given as the scene, and a negative `--end-time` written without `=`, are each
/// refused with a message that says what is wrong.
#[test]
fn a_folder_as_the_scene_and_a_negative_end_time_are_named_as_such() {
    let dir = temp_dir("folder");
    let run = sph(&["run", dir.to_str().unwrap(), "--quiet"]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("is a folder, not a scene file"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();

    let run = sph(&["run", "poiseuille", "--end-time", "-1", "--quiet"]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("error: --end-time: must be a positive number, got -1"),
        "{stderr}"
    );
}

/// `--max-particles` bounds the scene's size: below the dam break's count the run is refused
/// at the resolution, naming the flag's limit, and writes nothing; at twice the count it runs.
#[test]
fn max_particles_refuses_a_scene_above_it_and_writes_nothing() {
    let dir = temp_dir("max-particles");
    let out = dir.join("out");
    let run = sph(&[
        "run",
        "dam_break",
        "--max-particles",
        "1000",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("discretisation.resolution"), "{stderr}");
    assert!(
        stderr.contains("above the limit of 1000 particles"),
        "{stderr}"
    );
    assert!(!out.exists(), "nothing is written for a refused scene");

    let run = sph(&[
        "run",
        "dam_break",
        "--max-particles",
        "6000",
        "--end-time",
        "0.001",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(0), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}

/// A program built without the `mpi` feature, started by `mpirun` as one of several ranks
/// (Open MPI's and MPICH's environment say so), refuses to run rather than run the whole
/// scene on every rank: exit 2, the flag that builds it with MPI named, nothing written.
#[test]
fn without_the_mpi_feature_a_rank_of_several_is_refused_and_writes_nothing() {
    let dir = temp_dir("mpi");
    let out = dir.join("out");
    for var in ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE"] {
        let run = Command::new(env!("CARGO_BIN_EXE_sph"))
            .args(["run", "taylor_green", "--quiet", "--out"])
            .arg(&out)
            .env(var, "2")
            .output()
            .expect("sph runs");
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{var}: {stderr}");
        assert!(
            stderr.contains("one of 2 ranks") && stderr.contains("--features mpi"),
            "{var}: {stderr}"
        );
        assert!(!out.exists(), "{var}: the output folder was created");
    }
    // One rank is one process: the run goes on.
    let run = Command::new(env!("CARGO_BIN_EXE_sph"))
        .args([
            "run",
            "taylor_green",
            "--quiet",
            "--end-time",
            "0.01",
            "--out",
        ])
        .arg(&out)
        .env("OMPI_COMM_WORLD_SIZE", "1")
        .output()
        .expect("sph runs");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    std::fs::remove_dir_all(&dir).ok();
}
