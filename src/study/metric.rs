//! The errors a study records, one [`Metric`] each: a column of `study.csv`.
//!
//! Every error is relative and dimensionless, so 0.01 reads as 1%; see [`super::case`] for
//! which case records which and against what exact answer.

use std::collections::BTreeMap;

/// One error a case may record.
pub struct Metric {
    /// Its column in `study.csv`.
    pub name: &'static str,
    /// What it measures, for the README and the plots' axis labels.
    pub about: &'static str,
}

/// Every error column, in the order of `study.csv`.
pub const METRICS: &[Metric] = &[
    Metric {
        name: "speed_l1",
        about: "relative L1 error of |u| against the exact field",
    },
    Metric {
        name: "u_l2",
        about: "relative L2 error of the velocity vector against the exact field",
    },
    Metric {
        name: "u_linf",
        about:
            "relative L∞ error of the velocity (tank: max |u| / sqrt(g H), the exact field being 0)",
    },
    Metric {
        name: "decay_rate_error",
        about: "fitted decay rate of the kinetic energy over the exact one, minus 1",
    },
    Metric {
        name: "profile_l2",
        about: "relative L2 error of the layer-averaged velocity profile",
    },
    Metric {
        name: "pressure_rms",
        about: "RMS error of the centre-line pressure, relative to rho g H",
    },
    Metric {
        name: "front_mean",
        about: "mean relative error of the surge front against Martin & Moyce",
    },
    Metric {
        name: "front_max",
        about: "largest relative error of the surge front",
    },
    Metric {
        name: "front_bias",
        about: "signed mean relative error of the surge front (positive: ahead)",
    },
];

/// The metric called `name`.
pub fn metric(name: &str) -> Option<&'static Metric> {
    METRICS.iter().find(|m| m.name == name)
}

/// The errors one run measured, by metric name.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Errors(BTreeMap<&'static str, f64>);

impl Errors {
    pub fn new() -> Self {
        Self::default()
    }

    /// Records `value` as the metric `name`, which must be one of [`METRICS`].
    pub fn set(&mut self, name: &'static str, value: f64) {
        assert!(metric(name).is_some(), "no metric `{name}` in METRICS");
        self.0.insert(name, value);
    }

    /// The value of `name`, if this run recorded it.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.0.get(name).copied()
    }

    /// Every recorded value.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, f64)> + '_ {
        self.0.iter().map(|(k, v)| (*k, *v))
    }

    /// True when both have the same metrics with bitwise equal values (NaN equals NaN).
    pub fn identical(&self, other: &Errors) -> bool {
        self.0.len() == other.0.len()
            && self
                .0
                .iter()
                .zip(&other.0)
                .all(|((a, x), (b, y))| a == b && x.to_bits() == y.to_bits())
    }
}
