//! Everything a [`crate::Simulation`] needs to go on exactly as if it had never stopped: what
//! a checkpoint holds.
//!
//! A simulation's future depends on its particles (all columns, auxiliary ones included), the
//! rates of its last evaluation (kick-drift-kick opens each step with the momentum rates the
//! previous step closed with, whose viscous part saw the half-step velocities, so the rates
//! cannot be recomputed from the state), the time and step, the
//! wall accelerations of the moving walls, the surface classes the last shift saw, and the
//! monitor (its energy reference, open episodes, recorded reports and pending CFL note), with
//! the last good state it would fall back to. The time step has no memory (it is taken from
//! the limits at the current state). The pair list is a function of the positions (its rows
//! sorted, the same for every search kind), so it is rebuilt at the first evaluation after a
//! restore. (After shifting or the scheme's position corrections the list is brought up to
//! date at once, so between steps it is always the one of the current positions.)
//!
//! The configuration (scheme, walls, forces, integrator) is not part of the state: a restore
//! goes into a simulation built from the same scene, and [`crate::Simulation::restore`]
//! refuses a state whose particles are not that scene's (count and ids).
//!
//! **Over several ranks** each rank's state holds the rows of the particles it owns
//! ([`SimulationState::owned_rows`], what one rank's checkpoint holds), and
//! [`SimulationState::merge`] puts the ranks' states together into the state of the one
//! process run: the rows sorted by kind (fluid first) and global id, which is the order one
//! process keeps. Because a run on any number of ranks equals the single-process run bit for
//! bit, the merged state can be restored into one process or distributed over any number of
//! ranks, and the run goes on as it would have.

use crate::error::Error;
use crate::free_surface::SurfaceClass;
use crate::monitor::Monitor;
use crate::particles::Particles;
use crate::scheme::Rates;
use crate::vector::Vector;
use serde::{Deserialize, Serialize};

/// The state of a simulation between two steps (see the module docs).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SimulationState<const D: usize> {
    pub particles: Particles<D>,
    pub rates: Rates<D>,
    pub time: f64,
    pub step: u64,
    pub last_good: Particles<D>,
    pub last_good_step: u64,
    pub wall_acceleration: Vec<Vector<D>>,
    pub surface_classes: Vec<SurfaceClass>,
    pub monitor: Monitor<D>,
}

impl<const D: usize> SimulationState<D> {
    /// The rows of the particles `owned` marks (halo copies left out), with their rates,
    /// surface classes and last good values.
    pub fn owned_rows(self, owned: &[bool]) -> Self {
        let rows: Vec<(usize, usize)> = (0..owned.len())
            .filter(|&i| owned[i])
            .map(|i| (0, i))
            .collect();
        let last_good = if same_ids(&self.last_good, &self.particles) {
            Particles::take_rows(&[&self.last_good], &rows)
        } else {
            self.last_good.clone()
        };
        let n_fluid = self.particles.n_fluid();
        let wall_acceleration = (self.wall_acceleration.iter().enumerate())
            .filter(|&(k, _)| owned[n_fluid + k])
            .map(|(_, a)| *a)
            .collect();
        Self {
            wall_acceleration,
            particles: Particles::take_rows(&[&self.particles], &rows),
            rates: take_rates(&[(&self.rates, self.particles.len())], &rows),
            surface_classes: take_classes(&[(&self.surface_classes, &self.particles)], &rows),
            last_good,
            ..self
        }
    }

    /// The single-process state of the ranks' `pieces` (each [`Self::owned_rows`] of one
    /// rank, in rank order): rows sorted by kind and storage key (one process's order,
    /// [`crate::particles`]), the monitors' records merged
    /// ([`Monitor::merge`]). `Err` when the pieces are not of one step or hold a particle
    /// twice.
    pub fn merge(pieces: Vec<Self>) -> Result<Self, Error> {
        let Some(first) = pieces.first() else {
            return Err(Error::StateMismatch("no rank's state to merge".into()));
        };
        let (time, step, last_good_step) = (first.time, first.step, first.last_good_step);
        if let Some(k) = pieces
            .iter()
            .position(|s| (s.time, s.step, s.last_good_step) != (time, step, last_good_step))
        {
            return Err(Error::StateMismatch(format!(
                "rank {k}'s state is of step {} (t = {}) and rank 0's of step {step} (t = {time})",
                pieces[k].step, pieces[k].time
            )));
        }
        let mut rows: Vec<(usize, usize)> = (pieces.iter().enumerate())
            .flat_map(|(k, s)| (0..s.particles.len()).map(move |i| (k, i)))
            .collect();
        let key = |&(k, i): &(usize, usize)| {
            let p = &pieces[k].particles;
            (i >= p.n_fluid(), p.sort_key(i))
        };
        rows.sort_by_key(key);
        // Twice by id, whatever storage keys the two copies carry.
        let mut ids: Vec<u64> = (pieces.iter())
            .flat_map(|s| s.particles.id.iter().copied())
            .collect();
        ids.sort_unstable();
        if let Some(w) = ids.windows(2).find(|w| w[0] == w[1]) {
            return Err(Error::StateMismatch(format!(
                "particle {} is in the states of two ranks",
                w[0]
            )));
        }
        let particles: Vec<&Particles<D>> = pieces.iter().map(|s| &s.particles).collect();
        let last_good: Vec<&Particles<D>> = pieces.iter().map(|s| &s.last_good).collect();
        let rates: Vec<(&Rates<D>, usize)> = (pieces.iter())
            .map(|s| (&s.rates, s.particles.len()))
            .collect();
        let classes: Vec<(&Vec<SurfaceClass>, &Particles<D>)> = (pieces.iter())
            .map(|s| (&s.surface_classes, &s.particles))
            .collect();
        if !pieces.iter().all(|s| same_ids(&s.last_good, &s.particles)) {
            return Err(Error::StateMismatch(
                "a rank's last good state is not of its particles (a state between a \
                 migration and the next check)"
                    .into(),
            ));
        }
        let merged = Self {
            particles: Particles::take_rows(&particles, &rows),
            rates: take_rates(&rates, &rows),
            surface_classes: take_classes(&classes, &rows),
            last_good: Particles::take_rows(&last_good, &rows),
            time,
            step,
            last_good_step,
            wall_acceleration: if pieces.iter().all(|s| s.wall_acceleration.is_empty()) {
                Vec::new()
            } else {
                (rows.iter())
                    .filter(|&&(k, i)| i >= pieces[k].particles.n_fluid())
                    .map(|&(k, i)| {
                        let s = &pieces[k];
                        s.wall_acceleration
                            .get(i - s.particles.n_fluid())
                            .copied()
                            .unwrap_or_else(Vector::<D>::zeros)
                    })
                    .collect()
            },
            monitor: Monitor::merge(pieces.iter().map(|s| &s.monitor)),
        };
        let mut merged = merged;
        merged.monitor.renumber(&merged.particles.index_of_ids());
        Ok(merged)
    }
}

/// True when `a` and `b` hold the same particles in the same order.
fn same_ids<const D: usize>(a: &Particles<D>, b: &Particles<D>) -> bool {
    a.id == b.id && a.n_fluid() == b.n_fluid()
}

/// The rates at `rows` of sources of `(rates, particle count)`; a column a source does not
/// keep for every particle (`dp` of a scheme that does not evolve it, `min_r2` of one that
/// does not fold it) is left empty.
fn take_rates<const D: usize>(sources: &[(&Rates<D>, usize)], rows: &[(usize, usize)]) -> Rates<D> {
    /// The column `of` picks, where every source holds it whole.
    fn column<const D: usize, T: Copy>(
        sources: &[(&Rates<D>, usize)],
        rows: &[(usize, usize)],
        of: impl Fn(&Rates<D>) -> &Vec<T>,
    ) -> Vec<T> {
        if !sources.iter().all(|&(r, n)| of(r).len() == n) {
            return Vec::new();
        }
        rows.iter().map(|&(k, i)| of(sources[k].0)[i]).collect()
    }
    Rates {
        drho: column(sources, rows, |r| &r.drho),
        du: column(sources, rows, |r| &r.du),
        dp: column(sources, rows, |r| &r.dp),
        min_r2: column(sources, rows, |r| &r.min_r2),
        // The values belong to the pair list of the particles they were computed for.
        kernel_cache: Default::default(),
    }
}

/// The surface classes (kept for fluid rows, or none) at `rows`.
fn take_classes<const D: usize>(
    sources: &[(&Vec<SurfaceClass>, &Particles<D>)],
    rows: &[(usize, usize)],
) -> Vec<SurfaceClass> {
    if sources.iter().any(|(c, p)| c.len() != p.n_fluid())
        || sources.iter().all(|(c, _)| c.is_empty())
    {
        return Vec::new();
    }
    rows.iter()
        .filter(|&&(k, i)| i < sources[k].1.n_fluid())
        .map(|&(k, i)| sources[k].0[i])
        .collect()
}
