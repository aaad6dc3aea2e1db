//! Runs over MPI equal the single-process run bit for bit: the dam break (Adami walls,
//! gravity; distributed after 1000 steps, while its front runs along the floor) and the
//! Taylor–Green vortex (periodic, shifting), 200 steps on `mpirun -np 2` and
//! `mpirun -np 4 --oversubscribe`, with the halo's own schedule and with a rebuild every 10
//! steps and a recut every second one (so that migration and rebalancing happen).
//!
//! The test's `main` starts itself under `mpirun` with [`RANK_ENV`] set; each rank then runs
//! [`as_rank`]: the single-process reference too, compared with its own particles, and rank
//! 0 reports the cases that differ.

use sph::distributed::{distribute, halo_config, owned_state, ParticleState};
use sph::scenes::spec::SceneSpec;
use sph_mpi::{MpiTransport, Transport};
use sph_runtime::halo_exchange::HaloConfig;
use sph_runtime::Simulation;
use std::process::ExitCode;

/// Set in the ranks' environment: the process is a rank of [`as_rank`]'s runs.
pub const RANK_ENV: &str = "SPH_MPI_TEST_RANK";

/// The built-in scene `name` at `resolution`, after `warm_up` single-process steps.
fn build(name: &str, resolution: usize, warm_up: u64) -> Simulation<2> {
    let mut spec = SceneSpec::builtin(name).expect("a built-in scene");
    spec.discretisation.resolution = resolution;
    let mut sim = spec.build_in::<2>().expect("the scene builds").sim;
    for _ in 0..warm_up {
        sim.step().expect("the warm-up passes its checks");
    }
    sim
}

/// One rank: every case, each checked against the single-process run; the exit code says
/// whether this rank's particles all matched.
pub fn as_rank() -> ExitCode {
    let (_universe, world) = MpiTransport::initialize().expect("MPI initialises");
    let mut failures = 0.0;
    for (name, resolution, warm_up) in [("dam_break", 20, 1000), ("taylor_green", 30, 0)] {
        let steps = 200;
        let mut reference = build(name, resolution, warm_up);
        for _ in 0..steps {
            reference
                .step()
                .expect("the single-process run passes its checks");
        }
        let reference = owned_state(&reference);
        for forced in [false, true] {
            let sim = build(name, resolution, warm_up);
            let mut config: HaloConfig = halo_config(&sim);
            if forced {
                config.rebuild_every = 10;
                config.rebalance_every = 2;
            }
            let mut sim = distribute(sim, Box::new(world.duplicate()), config)
                .expect("the scene distributes");
            for _ in 0..steps {
                sim.step().expect("the distributed run passes its checks");
            }
            let mine = owned_state(&sim);
            let stats = sim.halo().expect("distributed").stats();
            let wrong = differing(&mine, &reference);
            let mut t = world.duplicate();
            let all = t.all_gather(&[
                mine.len() as f64,
                wrong as f64,
                stats.migrated as f64,
                stats.rebalances as f64,
                stats.rebuilds as f64,
            ]);
            let total = |k: usize| all.iter().map(|r| r[k]).sum::<f64>();
            let equal = total(0) as usize == reference.len() && total(1) == 0.0;
            let exercised = !forced || (total(2) > 0.0 && all[0][3] >= all[0][4] / 2.0);
            if !(equal && exercised) {
                failures += 1.0;
            }
            if t.rank() == 0 {
                println!(
                    "{name} on {} MPI ranks{}: {} after {steps} steps ({} of {} particles owned, {} differ); {} rebuilds, {} recuts, {} migrated",
                    t.size(),
                    if forced { ", forced rebuilds" } else { "" },
                    if equal { "equal bit for bit" } else { "DIFFERS" },
                    total(0),
                    reference.len(),
                    total(1),
                    all[0][4],
                    all[0][3],
                    total(2),
                );
            }
        }
    }
    if failures == 0.0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// How many of `mine` differ from (or are missing in) `reference`, which is sorted by id.
fn differing(mine: &[ParticleState<2>], reference: &[ParticleState<2>]) -> usize {
    mine.iter()
        .filter(|a| match reference.binary_search_by_key(&a.id, |r| r.id) {
            Ok(k) => {
                let b = &reference[k];
                !(a.x == b.x
                    && a.u == b.u
                    && a.rho.to_bits() == b.rho.to_bits()
                    && a.p.to_bits() == b.p.to_bits())
            }
            Err(_) => true,
        })
        .count()
}
