//! Time per step and halo traffic of a built-in scene on the ranks `mpirun` starts:
//!
//! ```text
//! mpirun -np P target/release/examples/mpi_scaling SCENE RESOLUTION STEPS [WARM_UP]
//! ```
//!
//! One rank runs the plain single-process simulation (no halo), the baseline; more ranks
//! run it distributed. After `WARM_UP` single-process steps (default 0) it times `STEPS`
//! steps in five blocks between barriers and prints, on rank 0, one line of `key=value`:
//! the median time per step over the blocks, pair interactions per second (pairs of owned
//! rows), each rank's halo copies over its owned particles, and per step per rank the halo
//! exchanges, their messages and bytes (mean and largest over ranks), the bytes the same
//! exchanges would send if they shipped whole particles, the rebuilds' bytes, and the
//! largest resident memory of a rank, and the all-gathers per step. Strong scaling: the same scene on more ranks; weak: a
//! resolution that grows with the ranks (`RESOLUTION ∝ P^(1/D)`).

use sph::distributed::{distribute, halo_config};
use sph::scenes::spec::SceneSpec;
use sph_mpi::{MpiTransport, Transport};
use sph_runtime::Simulation;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 4 {
        eprintln!("usage: mpi_scaling SCENE RESOLUTION STEPS [WARM_UP]");
        std::process::exit(2);
    }
    let number = |k: usize, what: &str| -> u64 {
        args[k].parse().unwrap_or_else(|_| {
            eprintln!(
                "mpi_scaling: {what} must be a whole number, not `{}`",
                args[k]
            );
            std::process::exit(2)
        })
    };
    let (resolution, steps) = (number(2, "RESOLUTION"), number(3, "STEPS"));
    let warm_up = if args.len() > 4 {
        number(4, "WARM_UP")
    } else {
        0
    };
    let mut spec = SceneSpec::builtin(&args[1]).unwrap_or_else(|e| {
        eprintln!("mpi_scaling: {e}");
        std::process::exit(2)
    });
    spec.discretisation.resolution = resolution as usize;
    let (_universe, world) = MpiTransport::initialize().expect("MPI initialises");
    match spec.dimension {
        3 => measure::<3>(&spec, steps, warm_up, world),
        _ => measure::<2>(&spec, steps, warm_up, world),
    }
}

fn measure<const D: usize>(spec: &SceneSpec, steps: u64, warm_up: u64, world: MpiTransport) {
    let mut sim: Simulation<D> = spec.build_in::<D>().expect("the scene builds").sim;
    for _ in 0..warm_up {
        sim.step().expect("the warm-up passes its checks");
    }
    let total = sim.particles.len();
    let ranks = world.size();
    if ranks > 1 {
        let config = halo_config(&sim);
        sim = distribute(sim, Box::new(world.duplicate()), config).expect("the scene distributes");
    }
    let start = sim.halo().map(|h| h.stats()).unwrap_or_default();
    let blocks = 5;
    let mut per_step = Vec::new();
    let mut owned_pairs = 0u64;
    for b in 0..blocks {
        let n = steps / blocks + u64::from(b < steps % blocks);
        world.barrier();
        let t = Instant::now();
        for _ in 0..n {
            sim.step().expect("the run passes its checks");
        }
        world.barrier();
        per_step.push(t.elapsed().as_secs_f64() / n.max(1) as f64);
        // The block's pairs, sampled at its end (outside the timing).
        owned_pairs += n * pairs_of_owned_rows(&sim);
    }
    per_step.sort_by(f64::total_cmp);
    let median = per_step[per_step.len() / 2];
    let end = sim.halo().map(|h| h.stats()).unwrap_or_default();
    let s = steps as f64;
    let mine = [
        owned_pairs as f64,
        end.halo as f64 / end.owned.max(1) as f64,
        (end.exchanges - start.exchanges) as f64 / s,
        (end.exchange_messages - start.exchange_messages) as f64 / s,
        (end.exchange_bytes - start.exchange_bytes) as f64 / s,
        // The same exchanges shipping every shared copy whole.
        (end.exchanges - start.exchanges) as f64 * (end.shared * end.record_bytes) as f64 / s,
        (end.rebuild_bytes - start.rebuild_bytes) as f64 / s,
        (end.rebuilds - start.rebuilds) as f64,
        max_resident_mib(),
        (end.reductions - start.reductions) as f64 / s,
    ];
    let mut gather = world.duplicate();
    let all = gather.all_gather(&mine);
    if gather.rank() != 0 {
        return;
    }
    let column = |k: usize| all.iter().map(move |r| r[k]);
    let mean = |k: usize| column(k).sum::<f64>() / ranks as f64;
    let max = |k: usize| column(k).fold(0.0, f64::max);
    let pairs_per_step = column(0).sum::<f64>() / s;
    println!(
        "scene={} dim={D} ranks={ranks} threads={} particles={total} steps={steps} \
         s_per_step={median:.6} pair_interactions_per_s={:.4e} halo_over_owned_mean={:.3} \
         halo_over_owned_max={:.3} exchanges_per_step={:.2} messages_per_step_rank={:.2} \
         exchange_bytes_per_step_rank_mean={:.0} exchange_bytes_per_step_rank_max={:.0} \
         whole_particle_bytes_per_step_rank_mean={:.0} rebuild_bytes_per_step_rank_mean={:.0} \
         rebuilds={} max_rss_mib={:.1} reductions_per_step={:.2}",
        spec.name,
        rayon::current_num_threads(),
        pairs_per_step / median,
        mean(1),
        max(1),
        mean(2),
        mean(3),
        mean(4),
        max(4),
        mean(5),
        mean(6),
        all[0][7],
        max(8),
        mean(9),
    );
}

/// Pairs whose row is a particle this rank owns (all of them in one process).
fn pairs_of_owned_rows<const D: usize>(sim: &Simulation<D>) -> u64 {
    let pairs = &sim.pairs;
    let owned = sim.owned();
    (0..pairs.n_rows())
        .filter(|&i| owned[i])
        .map(|i| pairs.row(i).len() as u64)
        .sum()
}

/// This process's largest resident set so far (`VmHWM`), in MiB (0 where `/proc` has none).
fn max_resident_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map_or(0.0, |kib| kib / 1024.0)
}
