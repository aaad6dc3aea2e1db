//! `mpirun -np P sph run SCENE` against `sph run SCENE`, for P = 2 and 4: the dam break, the
//! hydrostatic tank with pressure probes, the rotating disc (a moving wall, a probe), the
//! lid-driven cavity with density-corrected shifting (a sliding lid, surface classes in the
//! frames), and a run the monitor stops; then a run over 2 ranks resumed on 4 ranks and in
//! one process.

use super::mpirun;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use vtkio::model::{Attribute, DataSet, Piece};

const SPH: &str = env!("CARGO_BIN_EXE_sph");

/// A fresh folder for the case `name`.
fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("mpi")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `sph run args` in one process.
fn one(args: &[&str]) -> Output {
    Command::new(SPH)
        .arg("run")
        .args(args)
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .expect("sph runs")
}

/// `sph run args` on `np` ranks.
fn ranks(np: usize, args: &[&str]) -> Output {
    let mut all = vec!["run"];
    all.extend(args);
    mpirun(np, Path::new(SPH), &all, &[])
}

/// The point-data arrays a frame's particles are compared by (besides position and
/// velocity).
const FRAME: [&str; 4] = ["density", "pressure", "lambda", "surface"];

/// Every particle of `path` (a `.vtu`, or a `.pvtu` and its pieces) by id: the bits of its
/// position, velocity and the scalar arrays `scalars`.
fn frame(path: &Path, scalars: &[&str]) -> BTreeMap<u64, Vec<u64>> {
    let files: Vec<PathBuf> = if path.extension().is_some_and(|e| e == "pvtu") {
        let text = std::fs::read_to_string(path).unwrap();
        let dir = path.parent().unwrap();
        (sph_runtime::output::pvtu::pieces(&text).iter())
            .map(|p| dir.join(p))
            .collect()
    } else {
        vec![path.to_owned()]
    };
    let mut out = BTreeMap::new();
    for file in files {
        let vtk = sph_runtime::output::read_vtu(&file).unwrap();
        let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
            panic!("{}: not an unstructured grid", file.display())
        };
        let Piece::Inline(piece) = &pieces[0] else {
            panic!("{}: not inline", file.display())
        };
        let array = |name: &str| -> Vec<f64> {
            (piece.data.point.iter())
                .find_map(|a| match a {
                    Attribute::DataArray(d) if d.name == name => Some(d.data.clone()),
                    _ => None,
                })
                .unwrap_or_else(|| panic!("{}: no {name}", file.display()))
                .cast_into::<f64>()
                .unwrap_or_else(|| panic!("{}: {name} is not numbers", file.display()))
        };
        let ids: Vec<u64> = (piece.data.point.iter())
            .find_map(|a| match a {
                Attribute::DataArray(d) if d.name == "id" => d.data.clone().cast_into(),
                _ => None,
            })
            .unwrap();
        let x: Vec<f64> = piece.points.clone().cast_into().unwrap();
        let columns: Vec<Vec<f64>> = (["velocity"].iter().chain(scalars))
            .map(|n| array(n))
            .collect();
        for (k, id) in ids.iter().enumerate() {
            let mut bits: Vec<u64> = x[3 * k..3 * k + 3].iter().map(|v| v.to_bits()).collect();
            bits.extend(columns[0][3 * k..3 * k + 3].iter().map(|v| v.to_bits()));
            bits.extend(columns[1..].iter().map(|c| c[k].to_bits()));
            assert!(out.insert(*id, bits).is_none(), "particle {id} twice");
        }
    }
    out
}

/// The last frame a run's `.pvd` lists.
fn last_frame(dir: &Path) -> PathBuf {
    let pvd = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.extension().is_some_and(|e| e == "pvd"))
        .expect("a .pvd");
    let text = std::fs::read_to_string(&pvd).unwrap();
    let file = text
        .rsplit("file=\"")
        .next()
        .unwrap()
        .split('"')
        .next()
        .unwrap();
    dir.join(file)
}

/// The files two runs must hold byte for byte, the one-process run's first.
fn same_files(a: &Path, b: &Path, names: &[&str]) -> Result<(), String> {
    for name in names {
        let (x, y) = (a.join(name), b.join(name));
        if !x.exists() {
            continue;
        }
        if std::fs::read(&x).ok() != std::fs::read(&y).ok() {
            return Err(format!("{} differs from {}", y.display(), x.display()));
        }
    }
    Ok(())
}

/// Runs `scene` to `end` in one process and on 2 and 4 ranks; `Err` names what differs.
fn compare(case: &str, scene: &str, end: &str) -> Result<String, String> {
    let dir = folder(case);
    let single = dir.join("one");
    let run = one(&[
        scene,
        "--end-time",
        end,
        "--quiet",
        "--out",
        single.to_str().unwrap(),
    ]);
    if !run.status.success() {
        return Err(format!(
            "one process: {}",
            String::from_utf8_lossy(&run.stderr)
        ));
    }
    let reference = frame(&last_frame(&single), &FRAME);
    for np in [2, 4] {
        let out = dir.join(format!("ranks{np}"));
        let run = ranks(
            np,
            &[
                scene,
                "--end-time",
                end,
                "--quiet",
                "--out",
                out.to_str().unwrap(),
            ],
        );
        if !run.status.success() {
            return Err(format!(
                "{np} ranks: {}",
                String::from_utf8_lossy(&run.stderr)
            ));
        }
        same_files(&single, &out, &["diagnostics.csv", "probes.csv"])?;
        let last = last_frame(&out);
        if last.extension().is_none_or(|e| e != "pvtu") {
            return Err(format!("{np} ranks: the last frame is {}", last.display()));
        }
        let got = frame(&last, &FRAME);
        if got != reference {
            let differ: Vec<(&u64, &Vec<u64>)> = (reference.iter())
                .filter(|(id, bits)| got.get(id) != Some(bits))
                .collect();
            // Which of position (0..3), velocity (3..6) and the scalars differ first.
            let columns: Vec<usize> = differ.first().map_or(Vec::new(), |(id, bits)| {
                let mine = got.get(id).cloned().unwrap_or_default();
                (0..bits.len())
                    .filter(|&c| mine.get(c) != Some(&bits[c]))
                    .collect()
            });
            return Err(format!(
                "{np} ranks: {} of {} particles of {} differ from one process's (columns {columns:?} of position, velocity, {FRAME:?})",
                differ.len(),
                reference.len(),
                last.display()
            ));
        }
    }
    Ok(format!("{} particles", reference.len()))
}

/// Every case; the names of those that failed.
pub fn cases() -> Vec<String> {
    let cavity = folder("cavity_scene").join("cavity.toml");
    let text = sph::scenes::builtin::builtin("lid_driven_cavity")
        .unwrap()
        .replace("[shifting]\n", "[shifting]\ncorrect_density = true\n");
    std::fs::write(&cavity, text).unwrap();
    let cavity = cavity.to_str().unwrap().to_owned();
    let mut failed = Vec::new();
    for (case, scene, end) in [
        ("dam_break", "dam_break", "0.02"),
        ("hydrostatic_probes", "hydrostatic_probes", "0.2"),
        ("rotating_disc", "rotating_disc", "0.3"),
        ("cavity_corrected_shifting", cavity.as_str(), "0.2"),
    ] {
        let result = compare(case, scene, end);
        report(
            &format!("sph run {case} on 2 and 4 ranks"),
            result,
            &mut failed,
        );
    }
    report("a run the monitor stops", stopped(), &mut failed);
    report("resumed on other rank counts", resumed(), &mut failed);
    failed
}

fn report(what: &str, result: Result<String, String>, failed: &mut Vec<String>) {
    match result {
        Ok(detail) => println!("{what}: the same as one process ({detail})"),
        Err(why) => {
            println!("{what}: FAILED: {why}");
            failed.push(what.to_owned());
        }
    }
}

/// The paper's §1 diffusion as printed blows up within a few steps: on 2 ranks the monitor
/// stops the run with the same report, naming the same particle, as in one process.
fn stopped() -> Result<String, String> {
    let dir = folder("stopped");
    let scene = dir.join("stop.toml");
    let text = sph::scenes::builtin::builtin("dam_break")
        .unwrap()
        .replace("[scheme]\n", "[scheme]\nimplementation = \"loop\"\n")
        .replace("\"diffusion\", ", "\"diffusion_printed\", ")
        .replace("delta = 0.1, ", "");
    std::fs::write(&scene, text).unwrap();
    let scene = scene.to_str().unwrap();
    let (a, b) = (dir.join("one"), dir.join("ranks"));
    let run = one(&[scene, "--quiet", "--out", a.to_str().unwrap()]);
    if run.status.code() != Some(1) {
        return Err(format!("one process: exit {:?}", run.status.code()));
    }
    let run = ranks(2, &[scene, "--quiet", "--out", b.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    if run.status.success() || !stderr.contains("monitor stopped at step") {
        return Err(format!("2 ranks: {:?}: {stderr}", run.status.code()));
    }
    same_files(&a, &b, &["report.json", "report.txt", "diagnostics.csv"])?;
    let failed = ["density", "pressure", "flagged"];
    if frame(&a.join("failed.vtu"), &failed) != frame(&b.join("failed.vtu"), &failed) {
        return Err("failed.vtu differs".into());
    }
    Ok("report.json, report.txt, failed.vtu".into())
}

/// A run over 2 ranks with checkpoints, stopped at half time, resumed on 4 ranks and in one
/// process: `diagnostics.csv` as the one-process run's to the end, byte for byte.
fn resumed() -> Result<String, String> {
    let dir = folder("resumed");
    let single = dir.join("one");
    let run = one(&[
        "dam_break",
        "--end-time",
        "0.02",
        "--quiet",
        "--out",
        single.to_str().unwrap(),
    ]);
    if !run.status.success() {
        return Err("the one-process run failed".into());
    }
    for (np, name) in [(4, "on4"), (1, "in_one")] {
        let out = dir.join(name);
        let o = out.to_str().unwrap();
        let half = ranks(
            2,
            &[
                "dam_break",
                "--end-time",
                "0.01",
                "--quiet",
                "--checkpoint-steps",
                "100",
                "--out",
                o,
            ],
        );
        if !half.status.success() {
            return Err(format!(
                "2 ranks to 0.01: {}",
                String::from_utf8_lossy(&half.stderr)
            ));
        }
        let pieces = std::fs::read_dir(&out)
            .unwrap()
            .filter(|e| {
                e.as_ref().is_ok_and(|e| {
                    e.file_name()
                        .to_string_lossy()
                        .starts_with("checkpoint.rank")
                })
            })
            .count();
        if pieces != 1 {
            return Err(format!(
                "{pieces} checkpoint pieces of rank 1 left (one expected)"
            ));
        }
        let rest = if np > 1 {
            ranks(np, &["--resume", o, "--end-time", "0.02", "--quiet"])
        } else {
            one(&["--resume", o, "--end-time", "0.02", "--quiet"])
        };
        if !rest.status.success() {
            return Err(format!(
                "resumed on {np}: {}",
                String::from_utf8_lossy(&rest.stderr)
            ));
        }
        same_files(&single, &out, &["diagnostics.csv"])?;
        if frame(&last_frame(&single), &FRAME) != frame(&last_frame(&out), &FRAME) {
            return Err(format!("resumed on {np}: the last frame differs"));
        }
    }
    Ok("from 2 ranks on 4 ranks and in one process".into())
}
