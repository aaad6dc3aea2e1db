//! Adaptive time step from the usual explicit-SPH stability limits.
//!
//! ```text
//! dt = min( C_cfl  h / (c0 + max|u|),          acoustic CFL (Monaghan 1992)
//!           C_f    sqrt(h / max|a|),            body/pressure force limit
//!           C_visc h^2 / nu )                   viscous diffusion limit (Morris et al. 1997)
//! ```
//!
//! Defaults `C_cfl = 0.25`, `C_f = 0.25`, `C_visc = 0.125` (Morris et al. 1997; DualSPHysics
//! uses a CFL number of 0.2 on a combined limit). A fixed `dt` may be given instead, and a
//! `max_dt` caps the adaptive one.

/// The constants of the time-step limits.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TimestepConfig {
    pub cfl: f64,
    pub force: f64,
    pub viscous: f64,
    /// Use this step instead of the adaptive one.
    pub fixed: Option<f64>,
    /// Upper bound on the adaptive step.
    pub max_dt: Option<f64>,
}

impl Default for TimestepConfig {
    fn default() -> Self {
        Self {
            cfl: 0.25,
            force: 0.25,
            viscous: 0.125,
            fixed: None,
            max_dt: None,
        }
    }
}

/// The three limits, for reports.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DtLimits {
    pub acoustic: f64,
    pub force: f64,
    pub viscous: f64,
}

impl DtLimits {
    /// The smallest limit.
    pub fn min(&self) -> f64 {
        self.acoustic.min(self.force).min(self.viscous)
    }
}

impl TimestepConfig {
    /// The limits for smoothing length `h`, sound speed `c0`, kinematic viscosity `nu`, and the
    /// current largest speed and acceleration.
    pub fn limits(&self, h: f64, c0: f64, nu: f64, max_speed: f64, max_accel: f64) -> DtLimits {
        DtLimits {
            acoustic: self.cfl * h / (c0 + max_speed),
            force: if max_accel > 0.0 {
                self.force * (h / max_accel).sqrt()
            } else {
                f64::INFINITY
            },
            viscous: if nu > 0.0 {
                self.viscous * h * h / nu
            } else {
                f64::INFINITY
            },
        }
    }

    /// The step to take.
    pub fn dt(&self, limits: &DtLimits) -> f64 {
        match self.fixed {
            Some(dt) => dt,
            None => {
                let dt = limits.min();
                self.max_dt.map_or(dt, |m| dt.min(m))
            }
        }
    }
}
