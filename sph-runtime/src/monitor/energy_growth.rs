//! Energy growth: the fluid's total mechanical energy ([`crate::energy`]: kinetic, potential
//! in the body force, and the equation of state's elastic energy) must not rise above its
//! reference value by more than a fraction of it. Viscosity and density diffusion only remove
//! energy, so growth is energy the discretisation made: the sign of an instability.
//!
//! The reference is taken at the first check once the body force is fully ramped in (a ramp
//! does work on the fluid), at the full body force. Growth is relative to `|E_ref|`; with
//! `E_ref = 0` (fluid at rest, no body force) there is no scale and the check is skipped.
//! The particles named are those whose kinetic plus potential energy rose most since the
//! reference (the elastic part counts only in the total).

use super::finding::{worst_first, Candidate, Finding};
use super::report::{sig, Check};
use crate::energy::{mechanical_energy, Potential};
use crate::particles::Particles;
use crate::scheme::Scheme;

/// The energy a run is compared with.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct EnergyReference {
    pub total: f64,
    /// Kinetic plus potential energy of each fluid particle.
    pub per_particle: Vec<f64>,
    pub step: u64,
}

/// Kinetic plus potential energy of each fluid particle.
fn particle_energies<const D: usize>(p: &Particles<D>, potential: &Potential<'_, D>) -> Vec<f64> {
    p.fluid()
        .map(|i| p.m[i] * (0.5 * p.u[i].norm_squared() + potential.at(&p.x[i]).unwrap_or(0.0)))
        .collect()
}

impl EnergyReference {
    /// The reference at the current state.
    pub fn new<const D: usize>(
        p: &Particles<D>,
        scheme: &dyn Scheme<D>,
        potential: &Potential<'_, D>,
        step: u64,
    ) -> Self {
        Self {
            total: mechanical_energy(p, scheme, potential).total(),
            per_particle: particle_energies(p, potential),
            step,
        }
    }
}

/// A rise of the total above `reference` by more than `max_growth |E_ref|`.
pub(crate) fn find<const D: usize>(
    p: &Particles<D>,
    scheme: &dyn Scheme<D>,
    potential: &Potential<'_, D>,
    reference: &EnergyReference,
    max_growth: f64,
    cap: usize,
) -> Option<Finding> {
    if reference.total == 0.0 {
        return None;
    }
    let e = mechanical_energy(p, scheme, potential);
    let growth = (e.total() - reference.total) / reference.total.abs();
    // `!(growth <= max)` also catches a NaN total.
    if growth <= max_growth {
        return None;
    }
    let now = particle_energies(p, potential);
    let found: Vec<(f64, Candidate)> = now
        .iter()
        .zip(&reference.per_particle)
        .enumerate()
        // A NaN energy counts as a gain.
        .filter(|(_, (n, r))| n > r || n.is_nan())
        .map(|(i, (n, r))| {
            let gain = n - r;
            (
                gain,
                Candidate {
                    index: i,
                    field: "energy",
                    value: gain,
                    partner: None,
                },
            )
        })
        .collect();
    let (candidates, offending) = worst_first(found, cap);
    Some(Finding {
        check: Check::EnergyGrowth,
        field: "energy",
        value: growth,
        reason: format!(
            "total mechanical energy {} (kinetic {}, potential {}, elastic {}) rose above the reference {} of step {} by more than {max_growth} of it; particles: largest kinetic + potential gain",
            sig(e.total(), 7),
            sig(e.kinetic, 7),
            sig(e.potential, 7),
            sig(e.elastic, 7),
            sig(reference.total, 7),
            reference.step
        ),
        candidates,
        offending,
    })
}
