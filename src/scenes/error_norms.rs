//! Error norms of a particle velocity field against an exact field `u_e(x)`, over the fluid
//! particles (all of equal volume on the initial lattice, so unweighted sums):
//!
//! ```text
//! relative L2 of u      sqrt( sum_i |u_i - u_e(x_i)|^2 / sum_i |u_e(x_i)|^2 )
//! relative L-inf of u   max_i |u_i - u_e(x_i)| / max_i |u_e(x_i)|
//! relative L1 of |u|    sum_i | |u_i| - |u_e(x_i)| | / sum_i |u_e(x_i)|
//! ```
//!
//! The first two compare the vectors (direction included); the third compares speeds only,
//! as a decay measure does.

use sph_runtime::{Particles, Vector};

/// The three norms of [the module](self).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityErrors {
    pub l2: f64,
    pub linf: f64,
    pub speed_l1: f64,
}

/// The norms of `p`'s fluid velocities against `exact` at the particles' positions; NaN
/// where the exact field is zero everywhere.
pub fn velocity_errors<const D: usize>(
    p: &Particles<D>,
    exact: impl Fn(&Vector<D>) -> Vector<D>,
) -> VelocityErrors {
    let (mut d2, mut e2, mut dmax, mut emax, mut ds, mut es) = (0.0, 0.0, 0.0f64, 0.0f64, 0.0, 0.0);
    for i in p.fluid() {
        let e = exact(&p.x[i]);
        let d = (p.u[i] - e).norm();
        let speed = e.norm();
        d2 += d * d;
        e2 += speed * speed;
        dmax = dmax.max(d);
        emax = emax.max(speed);
        ds += (p.u[i].norm() - speed).abs();
        es += speed;
    }
    let ratio = |a: f64, b: f64| if b > 0.0 { a / b } else { f64::NAN };
    VelocityErrors {
        l2: ratio(d2, e2).sqrt(),
        linf: ratio(dmax, emax),
        speed_l1: ratio(ds, es),
    }
}
