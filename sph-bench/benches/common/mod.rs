//! Helpers shared by the benchmarks: a state to step from again and again, and quantiles of
//! per-sample ratios (the machine is shared, so comparisons are timed interleaved and
//! summarised by the median of per-sample ratios).
#![allow(dead_code)]

use sph_runtime::neighbours::PairList;
use sph_runtime::{Particles, Rates, Simulation};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Sorts `values` and returns their quantile function (nearest rank).
pub fn quantiles(values: &mut [f64]) -> impl Fn(f64) -> f64 + '_ {
    values.sort_by(f64::total_cmp);
    |f: f64| values[((values.len() - 1) as f64 * f).round() as usize]
}

/// A particle state to step from again and again.
pub struct Snapshot {
    pub particles: Particles<2>,
    pub pairs: PairList,
    pub rates: Rates<2>,
}

impl Snapshot {
    /// The state `sim` is in.
    pub fn of(sim: &Simulation<2>) -> Self {
        Self {
            particles: sim.particles.clone(),
            pairs: sim.pairs.clone(),
            rates: sim.rates.clone(),
        }
    }
}

/// Puts `sim` back into `snap` (untimed) and times one step from there.
pub fn step_from(sim: &mut Simulation<2>, snap: &Snapshot) -> Duration {
    sim.particles.clone_from(&snap.particles);
    sim.pairs.clone_from(&snap.pairs);
    sim.rates.clone_from(&snap.rates);
    let t = Instant::now();
    black_box(sim.step().expect("step"));
    t.elapsed()
}
