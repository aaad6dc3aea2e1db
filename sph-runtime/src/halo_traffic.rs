//! What a rank's halo exchange sends per step, read from the plan: before each pair pass a
//! rank needs, of every particle in its halo ([`Decomposition::halo`]), only the fields that
//! pass gathers at `j`. The compiler reports them per pass
//! ([`crate::plan_info::PassInfo::gathers`]) with their weight
//! ([`crate::plan_info::PassInfo::bytes`]: 8 bytes a scalar, `8 D` a vector,
//! `V_j = m_j / rho_j` two scalars, positions for `dx_ij`, and the 4-byte column index, which
//! is not sent):
//!
//! ```text
//! selected_r = |halo_r| * sum_passes (bytes_pass - 4)
//! whole_r    = |halo_r| * passes * (8 (3 D + 3) + 8 + 8 n_aux)    (x, u, ug; rho, p, m; id; aux)
//! ```
//!
//! `whole_r` is shipping whole particles before each pass instead (the state changes between
//! a step's passes, so either way is an exchange per pass).

use crate::decomposition::Decomposition;
use crate::particles::Particles;
use crate::plan_info::PlanInfo;

/// One rank's halo traffic per step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct HaloTraffic {
    pub rank: usize,
    /// Particles it owns.
    pub owned: usize,
    /// Particles in its halo.
    pub halo: usize,
    /// Bytes received per step with the plan's field selection.
    pub selected_bytes: usize,
    /// Bytes received per step shipping whole particles before each pass.
    pub whole_bytes: usize,
}

/// The bytes of one whole particle as [`Particles`] stores it.
pub fn whole_particle_bytes<const D: usize>(p: &Particles<D>) -> usize {
    8 * (3 * D + 3) + 8 + 8 * p.aux.len()
}

/// The bytes of one halo particle the plan's passes gather, per step.
pub fn selected_particle_bytes(plan: &PlanInfo) -> usize {
    plan.passes
        .iter()
        .map(|pass| pass.bytes.saturating_sub(4) as usize)
        .sum()
}

/// Every rank's halo traffic per step for the particles `p` under `decomposition`.
pub fn halo_traffic<const D: usize>(
    decomposition: &Decomposition<D>,
    p: &Particles<D>,
    plan: &PlanInfo,
) -> Vec<HaloTraffic> {
    let counts = decomposition.counts(&p.x);
    let selected = selected_particle_bytes(plan);
    let whole = whole_particle_bytes(p) * plan.passes.len();
    decomposition
        .halos(&p.x)
        .iter()
        .enumerate()
        .map(|(rank, halo)| HaloTraffic {
            rank,
            owned: counts[rank],
            halo: halo.len(),
            selected_bytes: halo.len() * selected,
            whole_bytes: halo.len() * whole,
        })
        .collect()
}
