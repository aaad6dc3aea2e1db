//! `sph bench [SCENE] [--threads N] [--steps N] [--resolution R] [--scheme NAME]
//! [--reorder-every N] [--shuffle]`: what a scene's step costs.
//!
//! Builds the scene, takes `--warmup` steps, then `--steps` more with the simulation's
//! [`StepProfile`] on, and prints the time per step (median and quartiles of the steps),
//! particle-steps and pair evaluations per second, the split of the step between the
//! neighbour search, the rate passes and the rest, and the memory (peak resident set, and per
//! particle above the program's own). Nothing is written.
//!
//! On the built-in dam break (with its own scheme) it then times the plain hand-written dam
//! break at the same resolution ([`crate::reference::plain_dam_break`], serial) for as many
//! steps, and prints this scene's median step and time per simulated second over the
//! baseline's (run after it, not interleaved: `cargo bench --bench baseline` interleaves).
//!
//! `--threads 1` runs the serial code path of the passes, and the rest (the neighbour search)
//! in a pool of one thread; `--threads N` the parallel code in a pool of `N` threads; without
//! it, the scene's own setting (parallel on every core by default).
//!
//! The counts of pair evaluations are the stored pairs times the density and momentum passes
//! each rate evaluation runs, from the scheme's plan (`sph plan` lists the passes); passes of
//! fields defined by sums and after-step passes are timed in their own parts of the split.

use super::checkpoint::{self, Checkpoint, CheckpointError, OutputCursor, SceneIdentity};
use super::run::{print_warnings, scene_source, with_scheme_named, DEFAULT_SCENE};
use crate::reference::plain_dam_break::PlainDamBreak;
use crate::scenes::load::{build_parsed_in, parse_scene};
use crate::scenes::spec::{SceneSpec, ThreadsSpec};
use crate::scenes::Scene;
use crate::Error;
use clap::Args;
use sph_runtime::StepProfile;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// Arguments of `sph bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// A scene file (`.toml`) or the name of a built-in scene (default: `dam_break`).
    pub scene: Option<String>,
    /// Threads: 1 runs the serial code; N > 1 the parallel code on N threads (default: the
    /// scene's setting).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Steps measured.
    #[arg(long, default_value_t = 100, value_name = "N")]
    pub steps: u64,
    /// Steps taken before measuring.
    #[arg(long, default_value_t = 10, value_name = "N")]
    pub warmup: u64,
    /// The scene's `discretisation.resolution` instead of its own.
    #[arg(long, value_name = "R")]
    pub resolution: Option<usize>,
    /// Run the scene with another library scheme, as `sph run --scheme` does.
    #[arg(long, value_name = "NAME")]
    pub scheme: Option<String>,
    /// The most particles the scene may build, replacing `run.max_particles` (default:
    /// those that fill half of this machine's memory at about 1.3 kB each in 2D, 2.1 kB in 3D).
    #[arg(long, value_name = "N")]
    pub max_particles: Option<u64>,
    /// Renumber the fluid particles in cell order every N steps, replacing the scene's
    /// `discretisation.reorder_every` (0: never).
    #[arg(long, value_name = "N")]
    pub reorder_every: Option<u64>,
    /// Store the fluid particles in a random order (a fixed seed) before the warm-up: the
    /// state a long run's mixing tends to, which `--reorder-every` undoes.
    #[arg(long)]
    pub shuffle: bool,
}

/// Runs `sph bench`: exit code 0; 1 when the monitor stops the run before the steps are
/// done; an error when the command line or the scene is invalid.
pub fn bench(args: &BenchArgs) -> Result<ExitCode, Error> {
    if args.steps == 0 {
        return Err(Error::argument("--steps", "must be at least 1, got 0"));
    }
    let pool = match args.threads {
        Some(0) => return Err(Error::argument("--threads", "must be at least 1, got 0")),
        Some(n) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| Error::argument("--threads", format!("{n}: {e}")))?,
        ),
        None => None,
    };
    let start_rss = memory().map(|m| m.rss);
    let (spec, text, origin) = prepare(args)?;
    match spec.dimension {
        3 => bench_in::<3>(&spec, &text, origin, args, pool, start_rss),
        _ => bench_in::<2>(&spec, &text, origin, args, pool, start_rss),
    }
}

/// Builds the `D`-dimensional scene of `spec` and measures it (in `pool` if given).
fn bench_in<const D: usize>(
    spec: &SceneSpec,
    text: &str,
    origin: String,
    args: &BenchArgs,
    pool: Option<rayon::ThreadPool>,
    start_rss: Option<u64>,
) -> Result<ExitCode, Error> {
    let scene = build_parsed_in::<D>(spec, text, &origin)?;
    print_warnings(&scene, text, &origin);
    let scene = (scene, origin);
    Ok(match pool {
        Some(pool) => pool.install(|| measure(scene, args, start_rss)),
        None => measure(scene, args, start_rss),
    })
}

/// The scene's text, its name for errors, and its spec with the command line's replacements.
fn prepare(args: &BenchArgs) -> Result<(SceneSpec, String, String), Error> {
    let (text, origin) = scene_source(args.scene.as_deref().unwrap_or(DEFAULT_SCENE))?;
    let mut spec = parse_scene(&text, &origin)?;
    if let Some(r) = args.resolution {
        if r == 0 {
            return Err(Error::argument("--resolution", "must be at least 1, got 0"));
        }
        spec.discretisation.resolution = r;
    }
    if args.max_particles.is_some() {
        spec.run.max_particles = args.max_particles;
    }
    if args.reorder_every.is_some() {
        spec.discretisation.reorder_every = args.reorder_every;
    }
    if let Some(name) = &args.scheme {
        spec = with_scheme_named(&spec, name)?;
    }
    match args.threads {
        Some(1) => spec.run.threads = ThreadsSpec::Serial,
        Some(_) => spec.run.threads = ThreadsSpec::Parallel,
        None => {}
    }
    Ok((spec, text, origin))
}

fn measure<const D: usize>(
    (mut scene, origin): (Scene<D>, String),
    args: &BenchArgs,
    start_rss: Option<u64>,
) -> ExitCode {
    let sim = &mut scene.sim;
    let threads = match scene.spec.run.threads {
        ThreadsSpec::Serial => format!("{} (serial code)", rayon::current_num_threads()),
        ThreadsSpec::Parallel => format!("{} (parallel code)", rayon::current_num_threads()),
    };
    if args.shuffle {
        use rand::seq::SliceRandom;
        use rand::SeedableRng;
        let mut perm: Vec<usize> = sim.particles.fluid().collect();
        perm.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(1));
        let keys: Vec<u64> = (0..perm.len() as u64).collect();
        sim.renumber_fluid(&perm, &keys);
    }
    for _ in 0..args.warmup {
        if let Err(report) = sim.step() {
            eprintln!("the monitor stopped the run during the warm-up:\n{report}");
            return ExitCode::from(1);
        }
    }
    sim.reset_profile();
    let t0 = sim.time();
    let mut per_step = Vec::with_capacity(args.steps as usize);
    for _ in 0..args.steps {
        let started = Instant::now();
        if let Err(report) = sim.step() {
            eprintln!("the monitor stopped the run:\n{report}");
            return ExitCode::from(1);
        }
        per_step.push(started.elapsed());
    }
    let profile = *sim.profile();
    let median_step = median(&mut per_step);
    let generated_wall: f64 = per_step.iter().map(Duration::as_secs_f64).sum();
    let simulated = sim.time() - t0;
    let p = &sim.particles;
    let n = p.len();
    println!(
        "scene: {} ({origin}), scheme {}",
        scene.spec.name, scene.spec.scheme.name
    );
    println!(
        "particles: {} fluid, {} wall; pairs stored: {} ({:.1} per particle)",
        p.n_fluid(),
        p.walls().len(),
        sim.pairs.len(),
        sim.pairs.len() as f64 / n.max(1) as f64
    );
    println!("threads: {threads}");
    println!(
        "steps: {} after {} warm-up, t = {t0:.4} to {:.4}",
        args.steps,
        args.warmup,
        sim.time()
    );
    print!("{}", report(&profile, &mut per_step, n));
    match (start_rss, memory()) {
        (Some(start), Some(m)) => println!(
            "memory: peak resident {:.1} MB; {:.0} B per particle above the {:.1} MB before the scene was built ({:.0} B per particle resident after the last step)",
            mb(m.peak),
            m.peak.saturating_sub(start) as f64 / n.max(1) as f64,
            mb(start),
            m.rss.saturating_sub(start) as f64 / n.max(1) as f64,
        ),
        _ => println!("memory: not measured (no /proc/self/status)"),
    }
    println!(
        "memory by part (in use): {}",
        sim.memory_use().summary(n, sim.pairs.len())
    );
    // After the memory line: a checkpoint holds a copy of the state while it is written.
    match checkpoint_cost(&scene, &origin) {
        Ok((bytes, mut times)) => {
            let write = median(&mut times);
            println!(
                "checkpoint: {:.0} kB written in {:.2} ms (median of {}: state copy, CBOR, checksum, write, fsync, rename) = {:.2} median steps",
                bytes as f64 / 1e3,
                write * 1e3,
                times.len(),
                write / median_step.max(1e-12)
            );
        }
        Err(e) => println!("checkpoint: not measured ({e})"),
    }
    if origin == "builtin:dam_break" && args.scheme.is_none() {
        let resolution = scene.spec.discretisation.resolution;
        let (plain_step, plain_per_second) = plain_baseline(resolution, args);
        println!(
            "plain baseline (sph::reference::plain_dam_break at a/dx = {resolution}, serial, run \
             after this scene; `cargo bench --bench baseline` interleaves them): median {:.3} \
             ms per step; this scene / plain: {:.2} per step, {:.2} per simulated second",
            plain_step * 1e3,
            median_step / plain_step,
            (generated_wall / simulated) / plain_per_second
        );
    }
    if let (Some(start), Some(m)) = (start_rss, memory()) {
        println!(
            "memory with a checkpoint being written: peak resident {:.1} MB; {:.0} B per particle",
            mb(m.peak),
            m.peak.saturating_sub(start) as f64 / n.max(1) as f64,
        );
    }
    ExitCode::SUCCESS
}

/// The median of `times`, in seconds (sorts them).
fn median(times: &mut [Duration]) -> f64 {
    times.sort_unstable();
    times[times.len() / 2].as_secs_f64()
}

/// The plain hand-written dam break at `resolution`, `args.warmup` then `args.steps` steps:
/// the median seconds per step, and seconds per simulated second.
fn plain_baseline(resolution: usize, args: &BenchArgs) -> (f64, f64) {
    let mut plain = PlainDamBreak::new(resolution);
    for _ in 0..args.warmup {
        plain.step();
    }
    let (t0, mut times) = (plain.time, Vec::with_capacity(args.steps as usize));
    for _ in 0..args.steps {
        let started = Instant::now();
        plain.step();
        times.push(started.elapsed().as_secs_f64());
    }
    let per_second = times.iter().sum::<f64>() / (plain.time - t0);
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], per_second)
}

/// The size of the scene's checkpoint and the wall time of five writes (into the system's
/// temporary folder, as `sph run` writes one: see [`super::checkpoint::write`]).
fn checkpoint_cost<const D: usize>(
    scene: &Scene<D>,
    origin: &str,
) -> Result<(usize, Vec<Duration>), CheckpointError> {
    let path = std::env::temp_dir().join(format!("sph-bench-{}.bin", std::process::id()));
    let mut times = Vec::new();
    let mut bytes = 0;
    for _ in 0..5 {
        let start = Instant::now();
        let checkpoint = Checkpoint {
            program: String::new(),
            scene: SceneIdentity {
                origin: origin.to_owned(),
                text: String::new(),
                end_time: None,
                scheme: None,
                max_particles: None,
                png_at: None,
                png_field: String::new(),
                checkpoint_steps: None,
                checkpoint_seconds: None,
            },
            state: scene.sim.state(),
            output: OutputCursor::default(),
            probes: None,
            pieces: Vec::new(),
        };
        checkpoint::write(&path, &checkpoint)?;
        times.push(start.elapsed());
        bytes = std::fs::metadata(&path).map_or(0, |m| m.len() as usize);
    }
    let _ = std::fs::remove_file(&path);
    Ok((bytes, times))
}

/// The time, throughput and split lines of a profile whose steps took `per_step`.
pub fn report(profile: &StepProfile, per_step: &mut [Duration], particles: usize) -> String {
    per_step.sort_unstable();
    let q = |f: f64| per_step[((per_step.len() - 1) as f64 * f).round() as usize];
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let total = profile.total.as_secs_f64().max(f64::MIN_POSITIVE);
    let steps = profile.steps.max(1) as f64;
    let share = |d: Duration| 100.0 * d.as_secs_f64() / total;
    let mut out = format!(
        "time per step: median {:.3} ms (quartiles {:.3} to {:.3} ms)\n",
        ms(q(0.5)),
        ms(q(0.25)),
        ms(q(0.75))
    );
    out += &format!(
        "particle-steps per second (fluid and wall particles): {:.3e}\n",
        particles as f64 * steps / total
    );
    out += &format!(
        "pair evaluations per second in the rate passes: {:.3e} ({:.0} per step)\n",
        profile.pair_rate(),
        profile.pair_evaluations as f64 / steps
    );
    out += &format!(
        "split: neighbours {:.1}% ({} updates), rate passes {:.1}%, fields and EOS {:.1}%, walls {:.1}%, after step {:.1}%, monitor {:.1}%, rest {:.1}%\n",
        share(profile.neighbours),
        profile.searches,
        share(profile.rates),
        share(profile.fields),
        share(profile.walls),
        share(profile.after_step),
        share(profile.monitor),
        share(profile.rest())
    );
    out
}

fn mb(bytes: u64) -> f64 {
    bytes as f64 / 1e6
}

/// The process's resident set now and at its peak, in bytes (Linux's `/proc/self/status`).
struct Memory {
    rss: u64,
    peak: u64,
}

fn memory() -> Option<Memory> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb = |key: &str| -> Option<u64> {
        let line = status.lines().find(|l| l.starts_with(key))?;
        let value = line[key.len()..].trim().trim_end_matches("kB").trim();
        value.parse::<u64>().ok().map(|k| k * 1024)
    };
    Some(Memory {
        rss: kb("VmRSS:")?,
        peak: kb("VmHWM:")?,
    })
}
