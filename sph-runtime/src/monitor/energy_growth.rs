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
//!
//! Over several ranks the total is the sum of the ranks' totals of the particles they own
//! (in rank order: the same on every rank, so every rank takes the same decision; it differs
//! from one process's sum by round-off, about 1e-16 of the total per rank); each rank keeps
//! the reference energies of the particles it owned when the reference was taken, by global
//! id, and names its own particles (a particle that migrated since has no reference there
//! and is not named).

use super::finding::{worst_first, Candidate, Finding};
use super::report::{sig, Check};
use crate::energy::{mechanical_energy, Energy, Potential};
use crate::particles::Particles;
use crate::scheme::Scheme;

/// The energy a run is compared with.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct EnergyReference {
    pub total: f64,
    /// Kinetic plus potential energy of each fluid particle, by global id (NaN for one this
    /// rank did not own at the reference; in one process, fluid ids are the fluid indices).
    pub per_particle: Vec<f64>,
    pub step: u64,
}

/// Kinetic plus potential energy of fluid particle `i`.
fn particle_energy<const D: usize>(
    p: &Particles<D>,
    potential: &Potential<'_, D>,
    i: usize,
) -> f64 {
    p.m[i] * (0.5 * p.u[i].norm_squared() + potential.at(&p.x[i]).unwrap_or(0.0))
}

/// The fluid particles counted: those `owned` marks (all with `None`).
fn counted<'a, const D: usize>(
    p: &'a Particles<D>,
    owned: Option<&'a [bool]>,
) -> impl Iterator<Item = usize> + 'a {
    p.fluid().filter(move |&i| owned.is_none_or(|o| o[i]))
}

impl EnergyReference {
    /// The reference at the current state: its total `total` (the ranks' sum over several
    /// ranks, this set's with `None`), and the energies of the fluid particles `owned` marks.
    pub fn new<const D: usize>(
        p: &Particles<D>,
        scheme: &dyn Scheme<D>,
        potential: &Potential<'_, D>,
        step: u64,
        owned: Option<&[bool]>,
        total: Option<Energy>,
    ) -> Self {
        let len = counted(p, owned)
            .map(|i| p.id[i] as usize + 1)
            .max()
            .unwrap_or(0);
        let mut per_particle = vec![f64::NAN; len];
        for i in counted(p, owned) {
            per_particle[p.id[i] as usize] = particle_energy(p, potential, i);
        }
        Self {
            total: total
                .unwrap_or_else(|| mechanical_energy(p, scheme, potential))
                .total(),
            per_particle,
            step,
        }
    }

    /// The ranks' references as one: each particle's energy from the rank that has it.
    pub fn merge<'a>(refs: impl IntoIterator<Item = &'a EnergyReference>) -> Option<Self> {
        let mut refs = refs.into_iter();
        let mut merged = refs.next()?.clone();
        for r in refs {
            if r.per_particle.len() > merged.per_particle.len() {
                merged.per_particle.resize(r.per_particle.len(), f64::NAN);
            }
            for (m, v) in merged.per_particle.iter_mut().zip(&r.per_particle) {
                if m.is_nan() {
                    *m = *v;
                }
            }
        }
        Some(merged)
    }
}

/// A rise of the total above `reference` by more than `max_growth |E_ref|`; the total is
/// `total` (the ranks' sum over several ranks) or this set's, and the particles named are
/// among those `owned` marks.
#[allow(clippy::too_many_arguments)]
pub(crate) fn find<const D: usize>(
    p: &Particles<D>,
    scheme: &dyn Scheme<D>,
    potential: &Potential<'_, D>,
    reference: &EnergyReference,
    max_growth: f64,
    cap: usize,
    owned: Option<&[bool]>,
    total: Option<Energy>,
) -> Option<Finding> {
    if reference.total == 0.0 {
        return None;
    }
    let e = total.unwrap_or_else(|| mechanical_energy(p, scheme, potential));
    let growth = (e.total() - reference.total) / reference.total.abs();
    // `!(growth <= max)` also catches a NaN total.
    if growth <= max_growth {
        return None;
    }
    let found: Vec<(f64, Candidate)> = counted(p, owned)
        .filter_map(|i| {
            let r = *reference.per_particle.get(p.id[i] as usize)?;
            (!r.is_nan()).then(|| (i, (particle_energy(p, potential, i), r)))
        })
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
