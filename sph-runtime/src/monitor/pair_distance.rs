//! Minimum pair distance: two particles closer than a fraction of the initial spacing. In
//! a healthy WCSPH flow neighbours stay near one spacing apart; pairs collapsing towards each
//! other are the tensile instability's clumping (Swegle et al. 1995) or a particle driven
//! through a wall. Checked over the current pair list; pairs of two wall particles (which do
//! not move) are skipped.

use super::finding::{Candidate, Finding};
use super::report::{sig, sig_apart, Check};

/// The pairs of `close` (each `(i, j, r)` once, `i` the fluid particle: what
/// [`super::approach::pairs_within`] finds) closer than `fraction * spacing`, closest first.
/// The candidate is the fluid particle of the pair (the lower index when both are), the
/// other its partner.
pub(crate) fn find(
    close: &[(usize, usize, f64)],
    fraction: f64,
    spacing: f64,
    cap: usize,
) -> Option<Finding> {
    let limit = fraction * spacing;
    let found: Vec<(f64, Candidate)> = close
        .iter()
        .filter(|&&(_, _, r)| r < limit)
        .map(|&(i, j, r)| {
            (
                -r,
                Candidate {
                    index: i,
                    field: "x",
                    value: r,
                    partner: Some(j),
                },
            )
        })
        .collect();
    Finding::ranked(Check::PairDistance, found, cap, |closest| {
        format!(
            "closest pair distance {} dx, below the bound {fraction} dx = {} (dx = {})",
            sig_apart(closest.value / spacing, fraction, 3),
            sig(limit, 4),
            sig(spacing, 4)
        )
    })
}
