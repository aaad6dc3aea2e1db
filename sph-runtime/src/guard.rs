//! A guard that stops a run at the first non-finite value or out-of-band density.
//!
//! After each step every owned particle's position, velocity, density and pressure must be
//! finite and `|rho / rho0 - 1| <= density_band`. The first violation is reported with the
//! step, time, particle (index and id), its kind and position, the field and the value.

use crate::particles::{Kind, Particles};
use crate::vector::Vector;
use std::fmt;

/// Bounds the guard enforces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Guard {
    /// Largest allowed `|rho/rho0 - 1|`.
    pub density_band: f64,
}

impl Default for Guard {
    fn default() -> Self {
        Self { density_band: 0.2 }
    }
}

/// What the guard found.
#[derive(Clone, Debug, PartialEq)]
pub struct GuardReport {
    pub step: u64,
    pub time: f64,
    pub particle: usize,
    pub id: u64,
    pub kind: Kind,
    pub position: Vec<f64>,
    pub field: &'static str,
    pub value: f64,
    pub reason: String,
}

impl fmt::Display for GuardReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "step {} (t = {:.6e}): {:?} particle {} (id {}) at {:?}: {} = {:e}: {}",
            self.step,
            self.time,
            self.kind,
            self.particle,
            self.id,
            self.position,
            self.field,
            self.value,
            self.reason
        )
    }
}

impl std::error::Error for GuardReport {}

impl Guard {
    /// Checks every owned particle; `Err` names the first violation.
    pub fn check<const D: usize>(
        &self,
        p: &Particles<D>,
        rho0: f64,
        step: u64,
        time: f64,
    ) -> Result<(), Box<GuardReport>> {
        let report = |i: usize, field: &'static str, value: f64, reason: String| {
            Box::new(GuardReport {
                step,
                time,
                particle: i,
                id: p.id[i],
                kind: p.kind(i),
                position: p.x[i].iter().copied().collect(),
                field,
                value,
                reason,
            })
        };
        let first_bad = |v: &Vector<D>| v.iter().copied().find(|c| !c.is_finite());
        for i in p.owned() {
            if let Some(c) = first_bad(&p.x[i]) {
                return Err(report(i, "x", c, "position is not finite".into()));
            }
            if let Some(c) = first_bad(&p.u[i]) {
                return Err(report(i, "u", c, "velocity is not finite".into()));
            }
            if !p.p[i].is_finite() {
                return Err(report(i, "p", p.p[i], "pressure is not finite".into()));
            }
            let r = p.rho[i];
            if !r.is_finite() {
                return Err(report(i, "rho", r, "density is not finite".into()));
            }
            if (r / rho0 - 1.0).abs() > self.density_band {
                let reason = format!(
                    "density left the band rho0 * (1 +- {}) = [{}, {}]",
                    self.density_band,
                    rho0 * (1.0 - self.density_band),
                    rho0 * (1.0 + self.density_band)
                );
                return Err(report(i, "rho", r, reason));
            }
        }
        Ok(())
    }
}
