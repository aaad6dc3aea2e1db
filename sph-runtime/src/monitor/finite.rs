//! Non-finite values: a NaN or infinity in any owned particle's position, velocity, pressure
//! or density. Nothing after such a value means anything, so this check stops the run even
//! when the monitor is set to warn.

use super::finding::{scan, Candidate, Finding};
use super::report::Check;
use crate::pair_pass::Execution;
use crate::particles::Particles;
use crate::vector::Vector;

/// The first non-finite field of each owned particle, in the order `x`, `u`, `p`, `rho`.
pub(crate) fn find<const D: usize>(
    p: &Particles<D>,
    cap: usize,
    exec: Execution,
) -> Option<Finding> {
    let bad = |v: &Vector<D>| v.iter().copied().find(|c| !c.is_finite());
    let found = scan(exec, p.owned(), |i| {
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
    });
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
