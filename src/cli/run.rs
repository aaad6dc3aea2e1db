//! `sph run`: builds a scene, runs it to its end time and writes its output.
//!
//! Into the output folder (default `out/<scene name>`), only once the scene is valid. A
//! folder that holds an earlier run is refused (exit 2) unless `--force`, which removes that
//! run's files first and nothing else; `.part` files left by a killed run are removed (see
//! [`super::output_folder`]). The run writes:
//!
//! - `frame_NNNNN.vtu` every `run.output_interval` (and the final state), listed by time in
//!   `<name>.pvd`, which is rewritten after every frame once the frame and its `diagnostics.csv`
//!   row are written (so the collection never lists a frame that is not complete);
//! - `diagnostics.csv`: one row per frame, columns
//!   `step,t,dt,kinetic_energy,max_speed,min_rho,max_rho,pairs` and the scene measure's own;
//! - `frame.png`: the final frame (or the frame closest to `--png-at`), fluid coloured by
//!   speed (or `--png-field`) on the viridis map with a colour bar, walls grey, the scene,
//!   field, unit and time in the title (see [`crate::plot::frame`]);
//! - `diagnostics.png`: the scene's measure against its reference over the run, from the
//!   rows of `diagnostics.csv` (see [`crate::plot::diagnostics`]);
//! - when the monitor stops the run: `report.txt` (the report as printed, then any warnings),
//!   `report.json` (the same as structured fields: `scene`, `stopped`, `warnings`),
//!   `last_good.vtu` (the last state that passed the checks) and `failed.vtu` (the state
//!   that broke them, with a point-data array `flagged`: 1 for the particles the report
//!   names, 2 for the worst);
//! - when the monitor only warned: the warnings, printed as they happen and written to
//!   `report.txt` and `report.json` at the end;
//! - `checkpoint.bin` ([`super::checkpoint`]) after the first frame, every
//!   `run.checkpoint_steps` steps and `run.checkpoint_seconds` of wall time, and at the end.
//!
//! `--resume DIR` continues the run in `DIR` from its checkpoint: the CSV files are cut back
//! to their length then, the `.pvd` rewritten with its entries then, later frames removed,
//! and the run goes on bit for bit as the uninterrupted run would.

use super::checkpoint::{self, Checkpoint, OutputCursor, ProbeCursor, Progress, SceneIdentity};
use super::ranks::World;
use crate::scenes::builtin::{builtin, builtin_names};
use crate::scenes::load::{build_parsed_in, located_warnings, parse_scene};
use crate::scenes::probes::Probes;
use crate::scenes::spec::SceneSpec;
use crate::scenes::{Scene, SceneMeasure};
use crate::Error;
use anyhow::{Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use sph::format::csv_number;
use sph::plot::diagnostics::draw_diagnostics;
use sph::plot::frame::{draw_frame, FrameField, FrameLabel};
use sph::scenes::variant::with_scheme;
use sph::schemes::{find_scheme, scheme_names};
use sph_runtime::halo_exchange::RankHalo;
use sph_runtime::monitor::MonitorReport;
use sph_runtime::output::{
    write_pvtu, write_vtu, write_vtu_flagged, write_vtu_with, PvdCollection,
};
use sph_runtime::{Particles, Simulation, SimulationState};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// The scene run when none is named.
pub const DEFAULT_SCENE: &str = "dam_break";

/// Arguments of `sph run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// A scene file (`.toml`) or the name of a built-in scene (default: `dam_break`).
    pub scene: Option<String>,
    /// Output folder (default: `out/<scene name>`).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace an earlier run in the output folder: its run files (frames, `.pvd`, CSV,
    /// plots, reports) are removed first, nothing else. Without it such a folder is refused.
    #[arg(long)]
    pub force: bool,
    /// End time, replacing the scene's `run.end_time`.
    // A negative value is taken as the value (and refused with its own message), not as an
    // unknown flag: `--end-time -1` says what is wrong with -1.
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub end_time: Option<f64>,
    /// Draw `frame.png` from the output frame closest to this time (default: the last).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub png_at: Option<f64>,
    /// The field `frame.png` colours the fluid by (default: speed).
    #[arg(long, value_enum)]
    pub png_field: Option<FrameField>,
    /// No progress bar and no start-up line; errors and the summary are still printed.
    #[arg(long)]
    pub quiet: bool,
    /// Run the scene with another library scheme (its effects and parameters mapped onto the
    /// scheme's, see `sph::scenes::variant`), e.g. `--scheme edac`.
    #[arg(long, value_name = "NAME")]
    pub scheme: Option<String>,
    /// The most particles the scene may build, replacing `run.max_particles` (default:
    /// those that fill half of this machine's memory at about 1.3 kB each in 2D, 2.1 kB in 3D).
    #[arg(long, value_name = "N")]
    pub max_particles: Option<u64>,
    /// Go on with the run in DIR from its checkpoint (`DIR/checkpoint.bin`): its files are cut
    /// back to the checkpoint and the run continues bit for bit as if it had not stopped. The
    /// scene and the flags are the checkpoint's; `--end-time` may extend the run.
    #[arg(
        long,
        value_name = "DIR",
        conflicts_with_all = ["out", "force", "scheme", "max_particles", "png_at", "png_field"]
    )]
    pub resume: Option<PathBuf>,
    /// Write a checkpoint every N steps, replacing `run.checkpoint_steps`.
    #[arg(long, value_name = "N")]
    pub checkpoint_steps: Option<u64>,
    /// Write a checkpoint every S seconds of wall time, replacing `run.checkpoint_seconds`
    /// (default 600).
    #[arg(long, value_name = "S")]
    pub checkpoint_seconds: Option<f64>,
}

/// How a run goes: the scene it runs and what it writes.
struct Settings {
    identity: SceneIdentity,
    name: String,
    quiet: bool,
    png_field: FrameField,
    checkpoints: CheckpointPolicy,
}

impl Settings {
    /// The settings of a run of `scene`, its checkpoint policy from the scene and `identity`'s
    /// command-line changes (`Err` for a count or time that is not positive).
    fn new<const D: usize>(
        scene: &Scene<D>,
        identity: SceneIdentity,
        name: String,
        png_field: FrameField,
        quiet: bool,
    ) -> Result<Self, Error> {
        Ok(Self {
            checkpoints: CheckpointPolicy::of(&scene.spec, &identity)?,
            identity,
            name,
            quiet,
            png_field,
        })
    }
}

/// When checkpoints are written (besides after the first frame and at the end).
#[derive(Clone, Copy, Debug)]
struct CheckpointPolicy {
    steps: Option<u64>,
    seconds: f64,
}

impl CheckpointPolicy {
    /// The scene's `run.checkpoint_*` keys with the command line's flags over them; `Err`
    /// names a count or time that is not positive.
    fn of(spec: &SceneSpec, identity: &SceneIdentity) -> Result<Self, Error> {
        let steps = identity.checkpoint_steps.or(spec.run.checkpoint_steps);
        if steps == Some(0) {
            return Err(Error::argument(
                "--checkpoint-steps",
                "must be at least 1, got 0",
            ));
        }
        let seconds = identity
            .checkpoint_seconds
            .or(spec.run.checkpoint_seconds)
            .unwrap_or(600.0);
        if !(seconds.is_finite() && seconds > 0.0) {
            return Err(Error::argument(
                "--checkpoint-seconds",
                format!("must be a positive number, got {seconds}"),
            ));
        }
        Ok(Self { steps, seconds })
    }

    #[allow(clippy::manual_is_multiple_of)] // `is_multiple_of` is newer than the MSRV (1.83)
    fn due(&self, step: u64, since_last: Duration) -> bool {
        self.steps.is_some_and(|n| step % n == 0) || since_last.as_secs_f64() >= self.seconds
    }
}

/// A run ready to go: its scene built (and restored, on `--resume`), its settings, its folder.
struct Started<const D: usize> {
    scene: Scene<D>,
    settings: Settings,
    dir: PathBuf,
    resume: Option<Checkpoint<D>>,
}

/// Runs `sph run`; see the module documentation for exit codes and files. A run the
/// monitor stopped is exit code 1, its report already printed. Under `mpirun` this process
/// is one rank of the run ([`super::ranks`]).
pub fn run(args: &RunArgs) -> Result<ExitCode, Error> {
    let mut world = World::start()?;
    let text = match &args.resume {
        Some(dir) => {
            checkpoint::read_scene(&dir.join(checkpoint::FILE)).map(|s| (s.text, s.origin))
        }
        None => Ok(scene_source(
            args.scene.as_deref().unwrap_or(DEFAULT_SCENE),
        )?),
    };
    // The scene's dimension picks the code that runs it; a scene or checkpoint that cannot
    // be read is reported by that code.
    let dimension = text
        .ok()
        .and_then(|(text, origin)| parse_scene(&text, &origin).ok())
        .map_or(2, |spec| spec.dimension);
    match dimension {
        3 => run_in::<3>(args, &mut world),
        _ => run_in::<2>(args, &mut world),
    }
}

/// [`run`] for a scene of `D` dimensions.
fn run_in<const D: usize>(args: &RunArgs, world: &mut World) -> Result<ExitCode, Error> {
    let rank = world.rank();
    let started = match &args.resume {
        Some(dir) => resume::<D>(args, dir, rank),
        None => start::<D>(args, rank),
    };
    // Every rank builds the same scene and fails alike; rank 0 alone prepares the folder.
    // Rank 0 reports what failed, the others end with it.
    if !world.all(started.is_ok()) {
        return match started {
            Err(e) if rank == 0 => Err(e),
            Err(e) => Ok(ExitCode::from(e.exit_code())),
            Ok(_) => Ok(ExitCode::from(2)),
        };
    }
    let Started {
        mut scene,
        settings,
        dir,
        resume,
    } = started?;
    let mut view = None;
    if let Some(transport) = world.transport.take() {
        // Rank 0 measures and writes what one process would from the ranks' merged state,
        // in a simulation of its own.
        if rank == 0 {
            let mut one = prepare::<D>(&settings.identity)?.0.sim;
            if let Some(c) = &resume {
                one.restore(c.state.clone())?;
            }
            view = Some(one);
        }
        let config = crate::distributed::halo_config(&scene.sim);
        let halo = RankHalo::new(transport, scene.sim.domain.clone(), config);
        let distributed = scene.sim.distribute_here(Box::new(halo));
        if let Err(e) = distributed {
            // The same on every rank (the scene's configuration).
            return match rank {
                0 => Err(e.into()),
                _ => Ok(ExitCode::from(1)),
            };
        }
    }
    let ranks = scene.sim.rank().1;
    match execute(&settings, &mut scene, &dir, resume, view) {
        Ok(Outcome::Finished) => Ok(ExitCode::SUCCESS),
        Ok(Outcome::Stopped) => Ok(ExitCode::from(1)),
        Err(e) if ranks > 1 => {
            // The other ranks may wait for this one in a collective call: ending the process
            // without finalising MPI makes mpirun end the job.
            eprintln!("rank {rank}: {}", Error::from(e).render());
            std::process::exit(1)
        }
        Err(e) => Err(e.into()),
    }
}

/// A new run: the scene built with the command line's changes, its folder made ready (see
/// [`super::output_folder`]).
fn start<const D: usize>(args: &RunArgs, rank: usize) -> Result<Started<D>, Error> {
    let (text, origin) = scene_source(args.scene.as_deref().unwrap_or(DEFAULT_SCENE))?;
    let identity = SceneIdentity {
        origin,
        text,
        end_time: args.end_time,
        scheme: args.scheme.clone(),
        max_particles: args.max_particles,
        png_at: args.png_at,
        png_field: field_name(args.png_field.unwrap_or(FrameField::Speed)),
        checkpoint_steps: args.checkpoint_steps,
        checkpoint_seconds: args.checkpoint_seconds,
    };
    let (scene, name) = prepare(&identity)?;
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| Path::new("out").join(&name));
    if rank == 0 {
        super::output_folder::prepare(&dir, args.force)?;
        // Every rank writes its frames' pieces into it.
        std::fs::create_dir_all(&dir)
            .map_err(|e| Error::io(&dir, "cannot create the output folder", e))?;
    }
    let png_field = args.png_field.unwrap_or(FrameField::Speed);
    let settings = Settings::new(&scene, identity, name, png_field, args.quiet)?;
    Ok(Started {
        scene,
        settings,
        dir,
        resume: None,
    })
}

/// `--resume DIR`: the checkpoint read, the scene it names built again and restored to it;
/// `Err` names the checkpoint and what is wrong (missing, damaged, another version, a scene
/// that changed or no longer builds the same particles). Writes nothing.
fn resume<const D: usize>(args: &RunArgs, dir: &Path, rank: usize) -> Result<Started<D>, Error> {
    let path = dir.join(checkpoint::FILE);
    if !path.exists() {
        return Err(Error::input(
            &path,
            "does not exist, so there is nothing to `--resume` (a run writes it after its first \
             frame; one killed before that must be started again, with `--force` into the same \
             folder)",
        ));
    }
    let checkpoint = checkpoint::read::<D>(&path)?;
    let mut identity = checkpoint.scene.clone();
    if let Some(scene) = &args.scene {
        let (text, origin) = scene_source(scene)?;
        if text != identity.text {
            return Err(Error::input(
                &path,
                format!(
                    "was written for the scene {}, and {origin} is not that scene: the scene \
                     changed since the run started",
                    identity.origin
                ),
            ));
        }
    }
    if args.end_time.is_some() {
        identity.end_time = args.end_time;
    }
    if args.checkpoint_steps.is_some() {
        identity.checkpoint_steps = args.checkpoint_steps;
    }
    if args.checkpoint_seconds.is_some() {
        identity.checkpoint_seconds = args.checkpoint_seconds;
    }
    let png_field = identity.png_field().ok_or_else(|| {
        Error::input(
            &path,
            format!("unknown frame field `{}`", identity.png_field),
        )
    })?;
    let (mut scene, name) = prepare(&identity)?;
    scene.sim.restore(checkpoint.state.clone()).map_err(|e| {
        Error::input(
            &path,
            format!(
                "does not match the scene {} as it builds now: {e}",
                identity.origin
            ),
        )
    })?;
    if rank == 0 {
        super::output_folder::remove_parts(dir)?;
    }
    let settings = Settings::new(&scene, identity, name, png_field, args.quiet)?;
    Ok(Started {
        scene,
        settings,
        dir: dir.to_owned(),
        resume: Some(checkpoint),
    })
}

/// The command-line name of a frame field.
fn field_name(field: FrameField) -> String {
    clap::ValueEnum::to_possible_value(&field)
        .map(|v| v.get_name().to_owned())
        .unwrap_or_default()
}

/// Parses and builds the scene `identity` names, with its changes. Writes nothing.
fn prepare<const D: usize>(identity: &SceneIdentity) -> Result<(Scene<D>, String), Error> {
    let (text, origin) = (&identity.text, &identity.origin);
    let mut spec = parse_scene(text, origin)?;
    if let Some(t) = identity.end_time {
        if !(t.is_finite() && t > 0.0) {
            return Err(Error::argument(
                "--end-time",
                format!("must be a positive number, got {t}"),
            ));
        }
        spec.run.end_time = t;
    }
    if let Some(t) = identity.png_at {
        if !(t.is_finite() && t >= 0.0) {
            return Err(Error::argument(
                "--png-at",
                format!("must be a time of zero or more, got {t}"),
            ));
        }
    }
    if let Some(name) = &identity.scheme {
        spec = with_scheme_named(&spec, name)?;
    }
    if identity.max_particles.is_some() {
        spec.run.max_particles = identity.max_particles;
    }
    let scene = build_parsed_in::<D>(&spec, text, origin)?;
    print_warnings(&scene, text, origin);
    let name = file_name_safe(&scene.spec.name);
    Ok((scene, name))
}

/// `spec` run with the library scheme `name` (`--scheme NAME`); `Err` names the unknown
/// scheme with a suggestion.
pub(crate) fn with_scheme_named(spec: &SceneSpec, name: &str) -> Result<SceneSpec, Error> {
    let Some(scheme) = find_scheme(name) else {
        return Err(Error::unknown("library scheme", name, scheme_names()));
    };
    Ok(with_scheme(spec, &scheme))
}

/// Prints the scene's warnings to stderr, each with its place in the file.
pub(crate) fn print_warnings<const D: usize>(scene: &Scene<D>, text: &str, origin: &str) {
    for w in located_warnings(scene, text, origin) {
        eprintln!("{}", w.render_warning());
    }
}

/// The text of the scene `arg` (a file, or else a built-in scene) and its name for errors.
pub fn scene_source(arg: &str) -> Result<(String, String), Error> {
    let path = Path::new(arg);
    if path.is_dir() {
        return Err(Error::input(
            path,
            format!(
                "is a folder, not a scene file (give a `.toml` file or a built-in scene: {})",
                builtin_names().join(", ")
            ),
        ));
    }
    if path.is_file() {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::input(path, format!("cannot read the scene file: {e}")))?;
        return Ok((text, arg.to_owned()));
    }
    if let Some(text) = builtin(arg) {
        return Ok((text.to_owned(), format!("builtin:{arg}")));
    }
    let looks_like_path = arg.contains(['/', '\\']) || arg.ends_with(".toml");
    Err(if looks_like_path {
        Error::input(path, "cannot read the scene file: no such file")
    } else {
        Error::unknown("scene file or built-in scene", arg, builtin_names())
    })
}

/// `name` with anything but letters, digits, `-`, `_` and `.` replaced by `_`.
pub fn file_name_safe(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with('.') {
        format!("scene{s}")
    } else {
        s
    }
}

enum Outcome {
    Finished,
    Stopped,
}

/// The frames, the collection and the diagnostics of a run.
struct Output<const D: usize> {
    dir: PathBuf,
    pvd: PvdCollection,
    csv: csv::Writer<std::fs::File>,
    frames: usize,
    last_frame_time: f64,
    time: Duration,
    /// `diagnostics.csv`'s header and rows, for `diagnostics.png`.
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
    /// The frame `frame.png` will show: wanted time, then `(distance, time, particles)`.
    png_at: Option<f64>,
    png_frame: Option<(f64, f64, Particles<D>)>,
}

/// `diagnostics.csv`'s header: the run's columns, then the scene measure's.
fn diagnostics_header<const D: usize>(measure: &dyn SceneMeasure<D>) -> Vec<String> {
    let mut header: Vec<String> = [
        "step",
        "t",
        "dt",
        "kinetic_energy",
        "max_speed",
        "min_rho",
        "max_rho",
        "pairs",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    header.extend(measure.names());
    header
}

/// `path` cut back to its first `bytes` bytes, opened to append; `Err` when it is missing or
/// shorter (the folder is not the checkpoint's run).
fn cut_back(path: &Path, bytes: u64) -> Result<std::fs::File> {
    let file = std::fs::OpenOptions::new()
        .append(true)
        .open(path)
        .with_context(|| format!("--resume: cannot open {}", path.display()))?;
    let len = file.metadata()?.len();
    if len < bytes {
        anyhow::bail!(
            "--resume: {} holds {len} bytes, fewer than the {bytes} it held at the checkpoint",
            path.display()
        );
    }
    file.set_len(bytes)
        .with_context(|| format!("--resume: cannot cut back {}", path.display()))?;
    Ok(file)
}

/// The length in bytes of what `csv` has written (flushed first).
fn written(csv: &mut csv::Writer<std::fs::File>) -> Result<u64> {
    csv.flush()?;
    Ok(csv.get_ref().metadata()?.len())
}

impl<const D: usize> Output<D> {
    fn create(
        dir: &Path,
        name: &str,
        measure: &dyn SceneMeasure<D>,
        png_at: Option<f64>,
    ) -> Result<Self> {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create the output folder {}", dir.display()))?;
        let csv_path = dir.join("diagnostics.csv");
        let mut csv = csv::Writer::from_path(&csv_path)
            .with_context(|| format!("cannot create {}", csv_path.display()))?;
        let header = diagnostics_header(measure);
        csv.write_record(&header)?;
        csv.flush()?;
        Ok(Self {
            dir: dir.to_owned(),
            pvd: PvdCollection::new(dir.join(format!("{name}.pvd"))),
            csv,
            frames: 0,
            last_frame_time: f64::NAN,
            time: Duration::ZERO,
            header,
            rows: Vec::new(),
            png_at,
            png_frame: None,
        })
    }

    /// The output as the checkpoint `cursor` left it: `diagnostics.csv` cut back to its length
    /// then, the `.pvd` rewritten with its entries then, later frames removed.
    fn resume(
        dir: &Path,
        name: &str,
        measure: &dyn SceneMeasure<D>,
        png_at: Option<f64>,
        cursor: OutputCursor<D>,
    ) -> Result<Self> {
        let csv = csv::Writer::from_writer(cut_back(
            &dir.join("diagnostics.csv"),
            cursor.diagnostics_bytes,
        )?);
        let pvd = PvdCollection::with_entries(dir.join(format!("{name}.pvd")), cursor.pvd);
        pvd.write()
            .with_context(|| format!("--resume: cannot write {}", pvd.path().display()))?;
        // Later frames, written in one process or over ranks (pieces and `.pvtu`).
        for entry in std::fs::read_dir(dir)? {
            let name = entry?.file_name();
            let Some(name) = name.to_str() else { continue };
            let later =
                super::output_folder::frame_number(name).is_some_and(|k| k >= cursor.frames);
            if later {
                let frame = dir.join(name);
                std::fs::remove_file(&frame)
                    .with_context(|| format!("--resume: cannot remove {}", frame.display()))?;
            }
        }
        Ok(Self {
            dir: dir.to_owned(),
            pvd,
            csv,
            frames: cursor.frames,
            last_frame_time: cursor.last_frame_time,
            time: Duration::ZERO,
            header: diagnostics_header(measure),
            rows: cursor.rows,
            png_at,
            png_frame: cursor.png_frame,
        })
    }

    /// Where the output stands, for a checkpoint.
    fn cursor(&mut self, progress: Progress) -> Result<OutputCursor<D>> {
        Ok(OutputCursor {
            frames: self.frames,
            pvd: self.pvd.entries().to_vec(),
            diagnostics_bytes: written(&mut self.csv)?,
            rows: self.rows.clone(),
            last_frame_time: self.last_frame_time,
            png_frame: self.png_frame.clone(),
            progress,
        })
    }

    /// Records frame `self.frames`, whose files every rank has written
    /// ([`write_frame_part`]): over `ranks > 1` its `.pvtu`, then its diagnostics row, then its
    /// `.pvd` entry, in that order. `sim` holds every particle (the ranks' merged state).
    fn record(
        &mut self,
        sim: &Simulation<D>,
        measure: &dyn SceneMeasure<D>,
        dt: f64,
        ranks: usize,
    ) -> Result<()> {
        let start = Instant::now();
        let file = if ranks > 1 {
            let file = format!("frame_{:05}.pvtu", self.frames);
            let pieces: Vec<String> = (0..ranks).map(|r| piece_file(self.frames, r)).collect();
            let path = self.dir.join(&file);
            write_pvtu(&path, &pieces, &FRAME_ARRAYS)
                .with_context(|| format!("cannot write {}", path.display()))?;
            file
        } else {
            frame_file(self.frames)
        };
        let p = &sim.particles;
        let (min_rho, max_rho) = p.fluid().fold((f64::NAN, f64::NAN), |(lo, hi), i| {
            (lo.min(p.rho[i]), hi.max(p.rho[i]))
        });
        let mut values = vec![
            sim.steps() as f64,
            sim.time(),
            dt,
            p.kinetic_energy(),
            p.max_speed(),
            min_rho,
            max_rho,
            sim.pairs.len() as f64,
        ];
        values.extend(measure.values(sim));
        let mut row = vec![sim.steps().to_string()];
        row.extend(values[1..7].iter().map(|v| csv_number(*v)));
        row.push(sim.pairs.len().to_string());
        row.extend(values[8..].iter().map(|v| csv_number(*v)));
        self.csv.write_record(&row)?;
        self.csv.flush()?;
        self.rows.push(values);
        // The collection last: a kill at any moment leaves every frame it lists written, with
        // its diagnostics row (a frame or a row beyond it is what `--resume` cuts back).
        self.pvd
            .push(sim.time(), file)
            .with_context(|| format!("cannot write {}", self.pvd.path().display()))?;
        self.frames += 1;
        self.last_frame_time = sim.time();

        if let Some(want) = self.png_at {
            let distance = (sim.time() - want).abs();
            let closer = match &self.png_frame {
                Some((d, _, _)) => distance < *d,
                None => true,
            };
            if closer {
                self.png_frame = Some((distance, sim.time(), p.clone()));
            }
        }
        self.time += start.elapsed();
        Ok(())
    }
}

/// The extra point-data arrays of a frame: the free-surface field (walls: lambda 1, class
/// 0), for a user to see what shifting treats as surface.
const FRAME_ARRAYS: [&str; 2] = ["lambda", "surface"];

/// The file of frame `k` in one process.
fn frame_file(k: usize) -> String {
    format!("frame_{k:05}.vtu")
}

/// Rank `rank`'s piece of frame `k` in a run over several ranks.
fn piece_file(k: usize, rank: usize) -> String {
    format!("frame_{k:05}.rank{rank:04}.vtu")
}

/// Writes this rank's part of frame `k`: the frame itself in one process, the piece of the
/// particles it owns over several ranks (with [`FRAME_ARRAYS`]).
fn write_frame_part<const D: usize>(dir: &Path, k: usize, sim: &mut Simulation<D>) -> Result<()> {
    let (rank, ranks) = sim.rank();
    let path = dir.join(if ranks > 1 {
        piece_file(k, rank)
    } else {
        frame_file(k)
    });
    let owned = sim.owned();
    let field = sim.free_surface();
    let n = sim.particles.len();
    let column =
        |f: &dyn Fn(usize) -> f64| -> Vec<f64> { (0..n).filter(|&i| owned[i]).map(f).collect() };
    let lambda = column(&|i| field.points.get(i).map_or(1.0, |s| s.lambda));
    let class = column(&|i| field.points.get(i).map_or(0.0, |s| s.class.code().into()));
    let particles = if ranks > 1 {
        std::borrow::Cow::Owned(sim.particles.select(&owned))
    } else {
        std::borrow::Cow::Borrowed(&sim.particles)
    };
    let arrays = [(FRAME_ARRAYS[0], lambda), (FRAME_ARRAYS[1], class)];
    write_vtu_with(&path, &particles, &arrays)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// `probes.csv`: the scene's probes every `interval`, and its rows for `probes.png`.
struct ProbeLog {
    csv: csv::Writer<std::fs::File>,
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
    interval: f64,
    next: u64,
}

impl ProbeLog {
    /// The log, or `None` for a scene without probes.
    fn create<const D: usize>(
        dir: &Path,
        probes: &Probes<D>,
        interval: f64,
    ) -> Result<Option<Self>> {
        if probes.is_empty() {
            return Ok(None);
        }
        let path = dir.join("probes.csv");
        let mut csv = csv::Writer::from_path(&path)
            .with_context(|| format!("cannot create {}", path.display()))?;
        let mut header = vec!["t".to_string()];
        header.extend(probes.names());
        csv.write_record(&header)?;
        Ok(Some(Self {
            csv,
            header,
            rows: Vec::new(),
            interval,
            next: 0,
        }))
    }

    /// The log as the checkpoint `cursor` left it (`probes.csv` cut back to its length then).
    fn resume<const D: usize>(
        dir: &Path,
        probes: &Probes<D>,
        interval: f64,
        cursor: ProbeCursor,
    ) -> Result<Self> {
        let csv = csv::Writer::from_writer(cut_back(&dir.join("probes.csv"), cursor.bytes)?);
        let mut header = vec!["t".to_string()];
        header.extend(probes.names());
        Ok(Self {
            csv,
            header,
            rows: cursor.rows,
            interval,
            next: cursor.next,
        })
    }

    /// Where the log stands, for a checkpoint.
    fn cursor(&mut self) -> Result<ProbeCursor> {
        Ok(ProbeCursor {
            bytes: written(&mut self.csv)?,
            rows: self.rows.clone(),
            next: self.next,
        })
    }

    /// Whether the simulation at time `t` has reached the next probe time.
    fn due(&self, t: f64) -> bool {
        t >= self.next as f64 * self.interval * (1.0 - 1e-12)
    }

    /// Writes a row when the simulation has reached the next probe time (or `force`).
    fn sample<const D: usize>(
        &mut self,
        sim: &Simulation<D>,
        probes: &Probes<D>,
        force: bool,
    ) -> Result<()> {
        let t = sim.time();
        if !(self.due(t) || force) || self.rows.last().is_some_and(|r| r[0] == t) {
            return Ok(());
        }
        let mut values = vec![t];
        values.extend(probes.values(sim));
        self.csv
            .write_record(values.iter().map(|v| csv_number(*v)))?;
        self.csv.flush()?;
        self.rows.push(values);
        self.next = ((t / self.interval) * (1.0 + 1e-12)).floor() as u64 + 1;
        Ok(())
    }
}

fn progress_bar(quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(10_000);
    if let Ok(style) =
        ProgressStyle::with_template("[{bar:30.cyan/blue}] {percent:>3}% {msg} (ETA {eta})")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Rank 0's files: the frames' record and the probe log (`None` on the other ranks).
struct Files<const D: usize> {
    out: Output<D>,
    probes: Option<ProbeLog>,
}

/// What is due after a step, as rank 0 decides it for every rank.
const FRAME: u64 = 1;
const PROBE: u64 = 2;
const CHECKPOINT: u64 = 4;

/// Rank 0's `due` flags and frame count on every rank (as they are in one process).
fn agree<const D: usize>(sim: &mut Simulation<D>, due: u64, frames: usize) -> (u64, usize) {
    if sim.rank().1 == 1 {
        return (due, frames);
    }
    let code = sim.rank_zero_value((frames as u64 * 8 + due) as f64) as u64;
    (code % 8, (code / 8) as usize)
}

/// The one-process state of the run now, for rank 0 to measure and write: `sim` itself in
/// one process; over several ranks every rank sends the state of the particles it owns and
/// rank 0 merges them into `view` (see [`super::ranks`]). `None` on the other ranks. Every
/// rank must call it.
fn gather<'a, const D: usize>(
    sim: &'a mut Simulation<D>,
    view: &'a mut Option<Simulation<D>>,
) -> Result<Option<&'a Simulation<D>>> {
    if sim.rank().1 == 1 {
        return Ok(Some(sim));
    }
    let mut bytes = Vec::new();
    ciborium::into_writer(&sim.owned_state(), &mut bytes)
        .context("cannot encode this rank's state")?;
    let Some(parts) = sim.gather_bytes(&bytes) else {
        return Ok(None);
    };
    let states = parts
        .iter()
        .map(|b| ciborium::from_reader(&b[..]))
        .collect::<Result<Vec<SimulationState<D>>, _>>()
        .context("cannot decode a rank's state")?;
    let merged = SimulationState::merge(states)?;
    let one = view.as_mut().context("rank 0 holds the one-process view")?;
    one.restore(merged)?;
    one.refresh_pairs();
    Ok(Some(one))
}

/// The sum of every rank's `value`, at rank 0 (`value` on the others and in one process).
fn sum_over_ranks<const D: usize>(sim: &mut Simulation<D>, value: u64) -> u64 {
    match sim.gather_bytes(&value.to_le_bytes()) {
        Some(all) if sim.rank().1 > 1 => all
            .iter()
            .map(|b| u64::from_le_bytes(b[..8].try_into().unwrap_or([0; 8])))
            .sum(),
        _ => value,
    }
}

fn execute<const D: usize>(
    settings: &Settings,
    scene: &mut Scene<D>,
    dir: &Path,
    resume: Option<Checkpoint<D>>,
    mut view: Option<Simulation<D>>,
) -> Result<Outcome> {
    let name = settings.name.as_str();
    let end = scene.spec.run.end_time;
    let interval = scene.spec.run.output_interval;
    let (rank, ranks) = scene.sim.rank();
    let quiet = settings.quiet || rank > 0;
    // Every particle of the run (rank 0's view holds them all).
    let whole = view.as_ref().map_or(&scene.sim.particles, |v| &v.particles);
    let n = whole.len();
    if !quiet {
        let from = match &resume {
            Some(_) => format!(
                "from step {} (t = {:.6e}) of {}",
                scene.sim.steps(),
                scene.sim.time(),
                dir.join(checkpoint::FILE).display()
            ),
            None => "writing".to_owned(),
        };
        let over = if ranks > 1 {
            format!(" over {ranks} MPI ranks")
        } else {
            String::new()
        };
        println!(
            "{name}: {} particles ({} fluid, {} wall), dx = {}, to t = {end}{over}, {from} to {}",
            n,
            whole.n_fluid(),
            whole.walls().len(),
            scene.dx,
            dir.display()
        );
    }
    let probe_interval = scene.spec.run.probe_interval.unwrap_or(interval);
    let probes = &scene.probes;
    let sim = &mut scene.sim;
    let measure = scene.measure.as_ref();
    let png_at = settings.identity.png_at;
    let mut files: Option<Files<D>> = None;
    let mut last_saved: Option<u64>;
    let mut progress = match resume {
        None => {
            write_frame_part(dir, 0, sim)?;
            if let Some(one) = gather(sim, &mut view)? {
                let mut out = Output::create(dir, name, measure, png_at)?;
                out.record(one, measure, 0.0, ranks)?;
                let mut log = ProbeLog::create(dir, probes, probe_interval)?;
                if let Some(log) = log.as_mut() {
                    log.sample(one, probes, true)?;
                }
                files = Some(Files { out, probes: log });
            }
            let progress = Progress {
                next_frame: 1,
                ..Progress::default()
            };
            save(settings, sim, dir, files.as_mut(), progress)?;
            last_saved = Some(sim.steps());
            progress
        }
        Some(checkpoint) => {
            let mut progress = checkpoint.output.progress;
            if rank == 0 {
                let out = Output::resume(dir, name, measure, png_at, checkpoint.output)?;
                let log = match checkpoint.probes {
                    Some(cursor) => Some(ProbeLog::resume(dir, probes, probe_interval, cursor)?),
                    None => None,
                };
                files = Some(Files { out, probes: log });
            }
            // Every report the checkpoint holds was printed (a checkpoint over ranks holds
            // every rank's, merged).
            progress.warned = sim.monitor().reports().len();
            last_saved = Some(sim.steps());
            progress
        }
    };

    let bar = progress_bar(quiet);
    bar.set_message(format!(
        "step {} t = {:.4e} n = {n}",
        sim.steps(),
        sim.time()
    ));
    let started = Instant::now();
    let mut last_draw = started;
    let mut last_checkpoint = started;
    let steps_before = sim.steps();
    let pairs_before = progress.pair_sum;
    let prefix = if ranks > 1 {
        format!("rank {rank}: ")
    } else {
        String::new()
    };
    while sim.time() < end {
        let result = sim.step();
        let reports = sim.monitor().reports();
        for w in reports[progress.warned.min(reports.len())..]
            .iter()
            .filter(|r| !r.stopped)
        {
            bar.suspend(|| eprintln!("{prefix}warning: {w}"));
        }
        progress.warned = reports.len();
        match result {
            Ok(info) => {
                progress.pair_sum += info.pairs as u64;
                progress.dt = info.dt;
            }
            Err(report) => {
                bar.abandon();
                let pairs = sum_over_ranks(sim, progress.pair_sum - pairs_before);
                let rate = Rate {
                    steps: sim.steps() - steps_before,
                    pairs,
                    particles: n,
                };
                stop(
                    dir,
                    name,
                    sim,
                    &mut view,
                    *report,
                    rate,
                    started,
                    files.as_ref(),
                )?;
                return Ok(Outcome::Stopped);
            }
        }
        let t = sim.time();
        let mut due = 0;
        if let Some(f) = &files {
            if f.probes.as_ref().is_some_and(|log| log.due(t)) {
                due |= PROBE;
            }
            if settings
                .checkpoints
                .due(sim.steps(), last_checkpoint.elapsed())
            {
                due |= CHECKPOINT;
            }
        }
        if t >= progress.next_frame as f64 * interval * (1.0 - 1e-12) {
            due |= FRAME;
        }
        let (due, frames) = agree(sim, due, files.as_ref().map_or(0, |f| f.out.frames));
        if due & FRAME != 0 {
            write_frame_part(dir, frames, sim)?;
        }
        if due & (FRAME | PROBE) != 0 {
            if let (Some(one), Some(f)) = (gather(sim, &mut view)?, files.as_mut()) {
                if let Some(log) = f.probes.as_mut() {
                    log.sample(one, probes, false)?;
                }
                if due & FRAME != 0 {
                    f.out.record(one, measure, progress.dt, ranks)?;
                }
            }
            // A step longer than the interval passes several output times: skip those.
            if due & FRAME != 0 {
                progress.next_frame = ((t / interval) * (1.0 + 1e-12)).floor() as u64 + 1;
            }
        }
        if due & CHECKPOINT != 0 {
            save(settings, sim, dir, files.as_mut(), progress)?;
            last_saved = Some(sim.steps());
            last_checkpoint = Instant::now();
        }
        if last_draw.elapsed() > Duration::from_millis(50) {
            last_draw = Instant::now();
            bar.set_message(format!("step {} t = {t:.4e} n = {n}", sim.steps()));
            bar.set_position(((t / end).min(1.0) * 10_000.0) as u64);
        }
    }
    let last_frame = files
        .as_ref()
        .is_some_and(|f| f.out.last_frame_time != sim.time());
    let (due, frames) = agree(
        sim,
        u64::from(last_frame) * FRAME,
        files.as_ref().map_or(0, |f| f.out.frames),
    );
    if due & FRAME != 0 {
        write_frame_part(dir, frames, sim)?;
    }
    if let (Some(one), Some(f)) = (gather(sim, &mut view)?, files.as_mut()) {
        if due & FRAME != 0 {
            f.out.record(one, measure, progress.dt, ranks)?;
        }
        if let Some(log) = f.probes.as_mut() {
            log.sample(one, probes, true)?;
        }
    }
    // The finished state: `--resume` with a later `--end-time` goes on from here (a resumed
    // run that took no step has it already).
    if last_saved != Some(sim.steps()) {
        save(settings, sim, dir, files.as_mut(), progress)?;
    }
    let pairs = sum_over_ranks(sim, progress.pair_sum - pairs_before);
    let rate = Rate {
        steps: sim.steps() - steps_before,
        pairs,
        particles: n,
    };
    let wall = started.elapsed();
    bar.finish_and_clear();
    let (Some(f), Some(one)) = (files.as_ref(), view.as_ref().or(Some(&*sim))) else {
        return Ok(Outcome::Finished);
    };
    let out = &f.out;
    if let Some(log) = f.probes.as_ref() {
        let path = dir.join("probes.png");
        let title = format!("{}: probes", scene.spec.name);
        draw_diagnostics(&path, &title, &log.header, &log.rows, &probes.panels())
            .with_context(|| format!("cannot write {}", path.display()))?;
        if !settings.quiet {
            println!(
                "probes: {} rows of {} columns in probes.csv, drawn in probes.png",
                log.rows.len(),
                log.header.len() - 1
            );
        }
    }

    let png = dir.join("frame.png");
    let (png_time, particles) = match &out.png_frame {
        Some((_, t, p)) => (*t, p),
        None => (one.time(), &one.particles),
    };
    let label = FrameLabel {
        scene: &scene.spec.name,
        time: png_time,
        field: settings.png_field,
    };
    draw_frame(&png, particles, scene.dx, &label)
        .with_context(|| format!("cannot write {}", png.display()))?;
    let panels = measure.panels();
    if !panels.is_empty() {
        let path = dir.join("diagnostics.png");
        let title = format!("{}: {}", scene.spec.name, scene.spec.description);
        draw_diagnostics(&path, &title, &out.header, &out.rows, &panels)
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    summary(one, wall, out.time, rate, out, Some(png_time));
    let warnings = one.monitor().warnings().count();
    if warnings > 0 {
        write_report(dir, name, one, None)?;
        eprintln!(
            "the monitor warned {warnings} time{}: see {}",
            if warnings == 1 { "" } else { "s" },
            dir.join("report.txt").display()
        );
    }
    Ok(Outcome::Finished)
}

/// The run stopped by the monitor's `report` (on every rank: the ranks stop together): rank
/// 0 prints the report of the rank that found the breach and writes `report.txt`,
/// `report.json`, `last_good.vtu` and `failed.vtu` from the merged state.
#[allow(clippy::too_many_arguments)]
fn stop<const D: usize>(
    dir: &Path,
    name: &str,
    sim: &mut Simulation<D>,
    view: &mut Option<Simulation<D>>,
    report: MonitorReport,
    rate: Rate,
    started: Instant,
    files: Option<&Files<D>>,
) -> Result<()> {
    // A rank whose particles passed says which rank's did not; that rank's report names them.
    let report = if sim.rank().1 > 1 {
        let mine = serde_json::to_vec(&report)?;
        sim.gather_bytes(&mine).map(|all| {
            all.iter()
                .filter_map(|b| serde_json::from_slice::<MonitorReport>(b).ok())
                .find(|r| r.field != "rank")
                .unwrap_or(report)
        })
    } else {
        Some(report)
    };
    let (Some(one), Some(mut report), Some(files)) = (gather(sim, view)?, report, files) else {
        return Ok(());
    };
    report.renumber(&one.particles.index_of_ids());
    eprintln!("{report}");
    write_report(dir, name, one, Some(&report))?;
    let good = dir.join("last_good.vtu");
    let failed = dir.join("failed.vtu");
    write_vtu(&good, one.last_good())
        .with_context(|| format!("cannot write {}", good.display()))?;
    write_vtu_flagged(&failed, &one.particles, &flags(one, &report))
        .with_context(|| format!("cannot write {}", failed.display()))?;
    eprintln!(
        "wrote {}/report.txt, report.json, last_good.vtu (the state after step {}) and failed.vtu (after step {}, offending particles flagged)",
        dir.display(),
        one.last_good_step(),
        report.step,
    );
    summary(
        one,
        started.elapsed(),
        files.out.time,
        rate,
        &files.out,
        None,
    );
    Ok(())
}

/// Writes the run's checkpoint (see [`checkpoint`]): the simulation's state and where the
/// output files stand now; over several ranks each rank's part, then rank 0's manifest (see
/// [`super::ranks`]). Every rank must call it. Its time counts as output time.
fn save<const D: usize>(
    settings: &Settings,
    sim: &mut Simulation<D>,
    dir: &Path,
    files: Option<&mut Files<D>>,
    progress: Progress,
) -> Result<()> {
    let start = Instant::now();
    let (rank, ranks) = sim.rank();
    let step = sim.steps();
    let program = format!("sph {}", env!("CARGO_PKG_VERSION"));
    let Some(files) = files else {
        // A rank's part, then its word to rank 0, then rank 0's verdict.
        let piece = Checkpoint {
            program,
            scene: settings.identity.clone(),
            state: sim.owned_state(),
            output: OutputCursor::default(),
            probes: None,
            pieces: Vec::new(),
        };
        let path = dir.join(checkpoint::piece_name(rank, step));
        let status = checkpoint::write(&path, &piece)
            .err()
            .map_or(String::new(), |e| e.to_string());
        sim.gather_bytes(status.as_bytes());
        if sim.rank_zero_value(0.0) > 0.0 {
            anyhow::bail!("the checkpoint at step {step} could not be written (rank 0 says why)");
        }
        return Ok(());
    };
    let failure = match sim.gather_bytes(b"") {
        Some(words) if ranks > 1 => words
            .into_iter()
            .find(|w| !w.is_empty())
            .map(|w| String::from_utf8_lossy(&w).into_owned()),
        _ => None,
    };
    let pieces: Vec<String> = (1..ranks)
        .map(|r| checkpoint::piece_name(r, step))
        .collect();
    let written = match failure {
        Some(why) => Err(anyhow::anyhow!(why)),
        None => (|| -> Result<()> {
            let checkpoint = Checkpoint {
                program,
                scene: settings.identity.clone(),
                state: sim.owned_state(),
                output: files.out.cursor(progress)?,
                probes: files.probes.as_mut().map(ProbeLog::cursor).transpose()?,
                pieces: pieces.clone(),
            };
            checkpoint::write(&dir.join(checkpoint::FILE), &checkpoint)?;
            Ok(())
        })(),
    };
    if ranks > 1 {
        sim.rank_zero_value(f64::from(u8::from(written.is_err())));
    }
    written?;
    // The parts of earlier checkpoints (and of an earlier run over ranks) are no longer named.
    for entry in std::fs::read_dir(dir)? {
        let name = entry?.file_name();
        let Some(name) = name.to_str() else { continue };
        if super::output_folder::is_checkpoint_piece(name) && !pieces.iter().any(|p| p == name) {
            let path = dir.join(name);
            std::fs::remove_file(&path)
                .with_context(|| format!("cannot remove {}", path.display()))?;
        }
    }
    files.out.time += start.elapsed();
    Ok(())
}

/// The steps and pair evaluations of this run (all ranks; a resumed run counts from its
/// checkpoint), and its particles, for the summary's rates.
struct Rate {
    steps: u64,
    pairs: u64,
    particles: usize,
}

/// `flagged` values for the owned particles: 2 for the report's worst offender, 1 for the
/// others it lists and their pair partners.
fn flags<const D: usize>(sim: &Simulation<D>, report: &MonitorReport) -> Vec<u8> {
    let p = &sim.particles;
    let mut flags = vec![0u8; p.owned().len()];
    let ids = report.flagged_ids();
    for i in p.owned() {
        if ids.binary_search(&p.id[i]).is_ok() {
            flags[i] = 1;
        }
    }
    // By id: over several ranks an offender's index is the one on its rank.
    if let Some(worst) = report.offenders.first() {
        if let Some(i) = p.owned().find(|&i| p.id[i] == worst.id) {
            flags[i] = 2;
        }
    }
    flags
}

/// Writes `report.txt` (the stopping report, then the warnings) and `report.json`.
fn write_report<const D: usize>(
    dir: &Path,
    name: &str,
    sim: &Simulation<D>,
    stopped: Option<&MonitorReport>,
) -> Result<()> {
    let warnings: Vec<&MonitorReport> = sim.monitor().warnings().collect();
    let mut text = String::new();
    if let Some(r) = stopped {
        text.push_str(&format!("{r}\n"));
    } else {
        text.push_str(&format!(
            "the run finished (step {}, t = {:.6e}); the monitor warned:\n",
            sim.steps(),
            sim.time()
        ));
    }
    if !warnings.is_empty() {
        if stopped.is_some() {
            text.push_str(&format!("\nwarnings before it ({}):\n", warnings.len()));
        }
        for w in &warnings {
            text.push_str(&format!("{w}\n"));
        }
    }
    let txt = dir.join("report.txt");
    std::fs::write(&txt, text).with_context(|| format!("cannot write {}", txt.display()))?;
    let json = serde_json::json!({
        "scene": name,
        "stopped": stopped,
        "warnings": warnings,
    });
    let path = dir.join("report.json");
    let body = serde_json::to_string_pretty(&json)?;
    std::fs::write(&path, body + "\n")
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

fn summary<const D: usize>(
    sim: &Simulation<D>,
    wall: Duration,
    output: Duration,
    rate: Rate,
    out: &Output<D>,
    png: Option<f64>,
) {
    let s = wall.as_secs_f64().max(1e-9);
    let steps = rate.steps;
    let n = rate.particles as f64;
    println!(
        "{steps} steps to t = {:.6} in {:.3} s (of which output {:.3} s): {:.3e} particle-steps/s, {:.3e} pair interactions/s",
        sim.time(),
        wall.as_secs_f64(),
        output.as_secs_f64(),
        n * steps as f64 / s,
        rate.pairs as f64 / s,
    );
    let png = png.map_or(String::new(), |t| {
        format!(", frame.png (t = {t:.6}), diagnostics.png")
    });
    println!(
        "wrote {}: {} frame{}, {}, diagnostics.csv{png}",
        out.dir.display(),
        out.frames,
        if out.frames == 1 { "" } else { "s" },
        out.pvd
            .path()
            .file_name()
            .map_or(String::new(), |f| f.to_string_lossy().into_owned()),
    );
}
