//! CFL violations: the time step taken exceeds the stability limit of the state it started
//! from ([`crate::timestep`]). An adaptive step never does (it is the limit); a fixed step
//! does as soon as the flow speeds up or a force grows beyond what it was chosen for, and a
//! scene whose fixed step is above the limit of its initial state is refused before it runs
//! (with this module's message).

use super::finding::{Candidate, Finding};
use super::report::Check;
use crate::timestep::{DtLimits, TimestepConfig};
use std::fmt;

/// Which of the three limits is the smallest.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Limit {
    /// `C_cfl h / (c0 + max|u|)`.
    Acoustic,
    /// `C_f sqrt(h / max|a|)`.
    Force,
    /// `C_visc h^2 / nu`.
    Viscous,
}

impl Limit {
    /// The binding limit of `limits`.
    pub fn binding(limits: &DtLimits) -> Self {
        if limits.acoustic <= limits.force && limits.acoustic <= limits.viscous {
            Limit::Acoustic
        } else if limits.force <= limits.viscous {
            Limit::Force
        } else {
            Limit::Viscous
        }
    }
}

/// What set the limits: the inputs of [`TimestepConfig::limits`] and the particles with the
/// largest speed and acceleration.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LimitInputs {
    pub h: f64,
    pub c0: f64,
    pub nu: f64,
    pub max_speed: f64,
    pub max_accel: f64,
    /// Index of the fastest fluid particle (`None` without fluid).
    pub fastest: Option<usize>,
    /// Index of the fluid particle with the largest acceleration.
    pub most_accelerated: Option<usize>,
}

/// A time step above the stable limit.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CflViolation {
    /// The step taken.
    pub dt: f64,
    /// The limits of the state the step started from.
    pub limits: DtLimits,
    /// The constants of the limits.
    pub config: TimestepConfig,
    pub inputs: LimitInputs,
    /// Simulated time of that state.
    pub time: f64,
    /// The step that took it (0 for a check before the run).
    pub step: u64,
}

impl CflViolation {
    /// `dt` over the smallest limit.
    pub fn ratio(&self) -> f64 {
        self.dt / self.limits.min()
    }

    /// The binding limit.
    pub fn limit(&self) -> Limit {
        Limit::binding(&self.limits)
    }

    /// The binding limit's formula with its values.
    pub fn formula(&self) -> String {
        let c = &self.config;
        let i = &self.inputs;
        match self.limit() {
            Limit::Acoustic => format!(
                "acoustic CFL: {} h / (c0 + max|u|) with h = {}, c0 = {}, max|u| = {}",
                c.cfl,
                short(i.h),
                short(i.c0),
                short(i.max_speed)
            ),
            Limit::Force => format!(
                "force: {} sqrt(h / max|a|) with h = {}, max|a| = {}",
                c.force,
                short(i.h),
                short(i.max_accel)
            ),
            Limit::Viscous => format!(
                "viscous: {} h^2 / nu with h = {}, nu = {}",
                c.viscous,
                short(i.h),
                short(i.nu)
            ),
        }
    }

    /// The monitor's finding: the particle that set the binding limit, if any.
    pub(crate) fn finding(&self) -> Finding {
        let candidate = match self.limit() {
            Limit::Acoustic => self.inputs.fastest.map(|i| Candidate {
                index: i,
                field: "u",
                value: self.inputs.max_speed,
                partner: None,
            }),
            Limit::Force => self.inputs.most_accelerated.map(|i| Candidate {
                index: i,
                field: "a",
                value: self.inputs.max_accel,
                partner: None,
            }),
            Limit::Viscous => None,
        };
        let offending = usize::from(candidate.is_some());
        Finding {
            check: Check::Cfl,
            field: "dt",
            value: self.dt,
            reason: format!(
                "the step of {} (from t = {}) exceeds the stable limit {} ({}), {:.3} times over",
                self.step,
                short(self.time),
                short(self.limits.min()),
                self.formula(),
                self.ratio()
            ),
            candidates: candidate.into_iter().collect(),
            offending,
        }
    }
}

/// The refusal of a fixed step before the run, e.g. "fixed dt = 1e-3 exceeds the stable
/// limit 4.1e-4 (acoustic CFL: 0.25 h / (c0 + max|u|) with ...) at t = 0".
impl fmt::Display for CflViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "fixed dt = {} exceeds the stable limit {} ({}) at t = {}; use at most {} or leave `fixed_dt` out for the adaptive step",
            short(self.dt),
            short(self.limits.min()),
            self.formula(),
            short(self.time),
            short(self.limits.min())
        )
    }
}

impl std::error::Error for CflViolation {}

/// `v` with four significant digits.
pub fn short(v: f64) -> String {
    super::report::sig(v, 4)
}

/// True when `dt` exceeds the smallest of `limits` (by more than rounding).
pub fn exceeds(dt: f64, limits: &DtLimits) -> bool {
    dt > limits.min() * (1.0 + 1e-12)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_binding_limit_and_its_formula_are_named() {
        let config = TimestepConfig::default();
        let inputs = LimitInputs {
            h: 0.01,
            c0: 10.0,
            nu: 0.0,
            max_speed: 0.0,
            max_accel: 1.0,
            fastest: Some(3),
            most_accelerated: Some(4),
        };
        let limits = config.limits(inputs.h, inputs.c0, inputs.nu, 0.0, 1.0);
        let v = CflViolation {
            dt: 1e-3,
            limits,
            config,
            inputs,
            time: 0.0,
            step: 0,
        };
        assert_eq!(v.limit(), Limit::Acoustic);
        assert!(exceeds(v.dt, &limits));
        assert!(!exceeds(limits.min(), &limits));
        let text = v.to_string();
        assert!(text.starts_with("fixed dt = 0.001 exceeds the stable limit 2.500e-4 (acoustic CFL: 0.25 h / (c0 + max|u|)"), "{text}");
        let f = v.finding();
        assert_eq!(f.candidates[0].index, 3);
        assert_eq!(f.field, "dt");
    }

    #[test]
    fn short_numbers_keep_four_digits() {
        assert_eq!(short(3.2500000000000003e-3), "0.00325");
        assert_eq!(short(20.0), "20");
        assert_eq!(short(0.0), "0");
        assert_eq!(short(1234.5678), "1235");
        assert_eq!(short(4.0631e-5), "4.063e-5");
        assert_eq!(short(-0.5), "-0.5");
    }
}
