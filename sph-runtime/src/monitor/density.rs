//! Density ratio bounds: `|rho / rho0 - 1| <= band` for every owned particle. Weakly
//! compressible SPH assumes density variations of a few per cent (Mach 0.1 gives about 1%);
//! a particle far outside the band is being crushed or torn apart, usually by a term that is
//! wrong for the scene's units or by a time step that is too long.

use super::finding::{scan, Candidate, Finding};
use super::report::Check;
use crate::pair_pass::Execution;
use crate::particles::Particles;

/// Owned particles with a finite density outside `rho0 (1 ± band)`, largest deviation first.
pub(crate) fn find<const D: usize>(
    p: &Particles<D>,
    rho0: f64,
    band: f64,
    cap: usize,
    exec: Execution,
) -> Option<Finding> {
    let found = scan(exec, p.owned(), |i| {
        let r = p.rho[i];
        let deviation = (r / rho0 - 1.0).abs();
        (deviation > band).then_some((
            deviation,
            Candidate {
                index: i,
                field: "rho",
                value: r,
                partner: None,
            },
        ))
    });
    Finding::ranked(Check::DensityBand, found, cap, |_| {
        format!(
            "density left the band rho0 * (1 +- {band}) = [{}, {}]",
            rho0 * (1.0 - band),
            rho0 * (1.0 + band)
        )
    })
}
