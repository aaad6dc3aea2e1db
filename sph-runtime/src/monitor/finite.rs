//! Non-finite values: a NaN or infinity in any owned particle's position, velocity, pressure
//! or density. Nothing after such a value means anything, so this check stops the run even
//! when the monitor is set to warn.

use super::finding::{Candidate, Finding};
use super::report::Check;
use crate::particles::Particles;
use crate::vector::Vector;

/// The first non-finite field of each owned particle, in the order `x`, `u`, `p`, `rho`.
pub(crate) fn find<const D: usize>(p: &Particles<D>, cap: usize) -> Option<Finding> {
    let bad = |v: &Vector<D>| v.iter().copied().find(|c| !c.is_finite());
    let found: Vec<(f64, Candidate)> = p
        .owned()
        .filter_map(|i| {
            let (field, value) = if let Some(c) = bad(&p.x[i]) {
                ("x", c)
            } else if let Some(c) = bad(&p.u[i]) {
                ("u", c)
            } else if !p.p[i].is_finite() {
                ("p", p.p[i])
            } else if !p.rho[i].is_finite() {
                ("rho", p.rho[i])
            } else {
                return None;
            };
            let candidate = Candidate {
                index: i,
                field,
                value,
                partner: None,
            };
            Some((0.0, candidate))
        })
        .collect();
    Finding::ranked(Check::NonFinite, found, cap, |first| {
        let what = match first.field {
            "x" => "position",
            "u" => "velocity",
            "p" => "pressure",
            _ => "density",
        };
        format!("{what} is not finite")
    })
}
