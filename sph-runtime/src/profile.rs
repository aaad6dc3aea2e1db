//! Where a simulation's wall time goes: [`StepProfile`] accumulates, per step, the time spent
//! in each part of [`crate::Simulation::step`] and counts the pair evaluations of the rate
//! passes, so that `sph bench` can print time per step, particle-steps and pair evaluations
//! per second, and the split between the neighbour search, the passes and the rest.
//!
//! Each part is timed with two [`Instant`] reads (tens of nanoseconds against a step of
//! milliseconds); nothing here changes what a step computes.

use std::time::{Duration, Instant};

/// Wall time per part of the steps taken since the profile was last reset, and the work done.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepProfile {
    /// Steps taken.
    pub steps: u64,
    /// The whole of [`crate::Simulation::step`].
    pub total: Duration,
    /// Updating the pair list (the neighbour search: a rebuild, or a Verlet check and refill).
    pub neighbours: Duration,
    /// The scheme's rate passes over the pair list (`Scheme::rates`).
    pub rates: Duration,
    /// Fields defined by sums (`Scheme::update_fields`) and the equation of state.
    pub fields: Duration,
    /// The wall model (wall pressure and velocity from the fluid).
    pub walls: Duration,
    /// Particle shifting and the scheme's after-step updates.
    pub after_step: Duration,
    /// The monitor's checks and its copy of the last good state.
    pub monitor: Duration,
    /// Times the pair list was updated.
    pub searches: u64,
    /// Pairs visited by the rate passes: the stored pairs times the passes run, summed.
    pub pair_evaluations: u64,
}

impl StepProfile {
    /// The time not in any named part: kick, drift, density update, time-step limits.
    pub fn rest(&self) -> Duration {
        self.total.saturating_sub(
            self.neighbours
                + self.rates
                + self.fields
                + self.walls
                + self.after_step
                + self.monitor,
        )
    }

    /// Mean wall time per step.
    pub fn per_step(&self) -> Duration {
        if self.steps == 0 {
            Duration::ZERO
        } else {
            self.total / self.steps as u32
        }
    }

    /// Pair evaluations per second of the rate passes (0 before any).
    pub fn pair_rate(&self) -> f64 {
        let s = self.rates.as_secs_f64();
        if s > 0.0 {
            self.pair_evaluations as f64 / s
        } else {
            0.0
        }
    }
}

/// Adds the time since its creation to a [`Duration`] when asked.
pub(crate) struct Stopwatch(Instant);

impl Stopwatch {
    pub(crate) fn start() -> Self {
        Stopwatch(Instant::now())
    }

    /// Adds the elapsed time to `into`.
    pub(crate) fn stop(self, into: &mut Duration) {
        *into += self.0.elapsed();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rest_is_what_no_part_took() {
        let p = StepProfile {
            steps: 4,
            total: Duration::from_millis(100),
            neighbours: Duration::from_millis(30),
            rates: Duration::from_millis(50),
            walls: Duration::from_millis(5),
            pair_evaluations: 1_000_000,
            ..StepProfile::default()
        };
        assert_eq!(p.rest(), Duration::from_millis(15));
        assert_eq!(p.per_step(), Duration::from_millis(25));
        assert!((p.pair_rate() - 2e7).abs() < 1e-6);
        assert_eq!(StepProfile::default().pair_rate(), 0.0);
    }
}
