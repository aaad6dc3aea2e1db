//! A simulation run over several ranks: the halo a rank is given, and runs whose ranks are
//! threads of this process (what the tests compare with the single-process run; under
//! `mpirun` the ranks are processes, with the `sph-mpi` crate's `MpiTransport`).
//!
//! Every rank builds the scene as one process would, then keeps its own particles and its
//! halo ([`sph_runtime::Simulation::distribute`]); from then on each step of the ranks
//! together equals the single-process step bit for bit ([`sph_runtime::halo`] says why).

use sph_runtime::halo::HaloStats;
use sph_runtime::halo_exchange::{HaloConfig, RankHalo};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::neighbours::SearchKind;
use sph_runtime::transport::{InProcess, Transport};
use sph_runtime::{Error, Simulation, Vector};

/// The halo settings for `sim`: its kernel's support, and a margin of the Verlet skin (half a
/// particle spacing with any other search), past which particles may move a quarter before
/// the halo is rebuilt.
pub fn halo_config<const D: usize>(sim: &Simulation<D>) -> HaloConfig {
    let margin = match sim.config.search {
        SearchKind::Verlet { skin } => skin.max(0.25 * sim.config.spacing),
        _ => 0.5 * sim.config.spacing,
    };
    HaloConfig::new(sim.scheme().kernel().support(), margin)
}

/// Makes `sim` (as built in one process) the rank `transport` is, with `config`.
pub fn distribute<const D: usize>(
    sim: Simulation<D>,
    transport: Box<dyn Transport>,
    config: HaloConfig,
) -> Result<Simulation<D>, Error> {
    let domain = sim.domain.clone();
    sim.distribute(Box::new(RankHalo::new(transport, domain, config)))
}

/// One particle's state, by global id.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleState<const D: usize> {
    pub id: u64,
    pub x: Vector<D>,
    pub u: Vector<D>,
    pub rho: f64,
    pub p: f64,
}

/// The particles `sim` owns (all of them in one process), sorted by id.
pub fn owned_state<const D: usize>(sim: &Simulation<D>) -> Vec<ParticleState<D>> {
    let p = &sim.particles;
    let owned = sim.owned();
    let mut out: Vec<ParticleState<D>> = (0..p.len())
        .filter(|&i| owned[i])
        .map(|i| ParticleState {
            id: p.id[i],
            x: p.x[i],
            u: p.u[i],
            rho: p.rho[i],
            p: p.p[i],
        })
        .collect();
    out.sort_by_key(|s| s.id);
    out
}

/// What a run on threads gives back: every rank's owned particles merged by id, and what
/// each rank's halo did.
pub struct ThreadRun<const D: usize> {
    pub state: Vec<ParticleState<D>>,
    pub stats: Vec<HaloStats>,
    /// The simulated time on each rank.
    pub times: Vec<f64>,
}

/// Runs `then` on `ranks` ranks that are threads of this process, each given its part of the
/// simulation `build` makes (distributed with the halo settings `config` gives): the ranks'
/// results in rank order, or the first rank's set-up error.
pub fn on_threads<const D: usize, T: Send>(
    ranks: usize,
    build: impl Fn() -> Simulation<D> + Sync,
    config: impl Fn(&Simulation<D>) -> HaloConfig + Sync,
    then: impl Fn(Simulation<D>) -> T + Sync,
) -> Result<Vec<T>, String> {
    let transports = InProcess::ranks(ranks);
    let results: Vec<Result<T, String>> = std::thread::scope(|s| {
        let handles: Vec<_> = transports
            .into_iter()
            .map(|t| {
                let (build, config, then) = (&build, &config, &then);
                s.spawn(move || -> Result<T, String> {
                    let sim = build();
                    let cfg = config(&sim);
                    let sim = distribute(sim, Box::new(t), cfg).map_err(|e| e.to_string())?;
                    Ok(then(sim))
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    results.into_iter().collect()
}

/// Runs `steps` steps of the simulation `build` makes on `ranks` ranks that are threads of
/// this process, with the halo settings `config` gives; `Err` is the first rank's error
/// (set-up, or the monitor's report).
pub fn run_on_threads<const D: usize>(
    ranks: usize,
    build: impl Fn() -> Simulation<D> + Sync,
    config: impl Fn(&Simulation<D>) -> HaloConfig + Sync,
    steps: u64,
) -> Result<ThreadRun<D>, String> {
    type Rank<const D: usize> = (Vec<ParticleState<D>>, HaloStats, f64);
    let results = on_threads(ranks, build, config, |mut sim| -> Result<Rank<D>, String> {
        for _ in 0..steps {
            sim.step().map_err(|r| r.to_string())?;
        }
        let stats = sim.halo().map(|h| h.stats()).unwrap_or_default();
        Ok((owned_state(&sim), stats, sim.time()))
    })?;
    let mut run = ThreadRun {
        state: Vec::new(),
        stats: Vec::new(),
        times: Vec::new(),
    };
    for r in results {
        let (state, stats, time) = r?;
        run.state.extend(state);
        run.stats.push(stats);
        run.times.push(time);
    }
    run.state.sort_by_key(|s| s.id);
    Ok(run)
}
