//! Body-force driven Poiseuille flow between walls at `y = 0` and `y = L`, periodic in `x`
//! (Morris, Fox & Zhu 1997). Starting from rest, the series solution is
//!
//! ```text
//! u(y, t) = F/(2 nu) y (L - y)
//!           - sum_{n>=0} 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L) exp(-(2n+1)^2 pi^2 nu t / L^2)
//! ```
//!
//! with steady maximum `F L^2 / (8 nu)`. The measure (`[[measures]] type =
//! "poiseuille_profile"`, `width = L`; `F` is the x component of `fluid.gravity`, `nu` the
//! scheme's): the mean `u_x` of each lattice layer compared with the series at the layer's
//! centre, as a relative L2 error `sqrt(sum_k (u_k - u(y_k, t))^2 / sum_k u(y_k, t)^2)`, and
//! the centre-line velocity. In 3D the channel lies between the planes `y = 0` and `y = L`,
//! periodic in `x` and `z`, and the solution is the same.

use super::{Panel, Reference, SceneMeasure};
use sph_runtime::{Particles, Simulation};
use std::f64::consts::PI;

/// The series solution and the layer-averaged profile.
#[derive(Clone, Copy, Debug)]
pub struct PoiseuilleSeries {
    pub width: f64,
    pub force: f64,
    pub nu: f64,
    pub dx: f64,
    pub layers: usize,
}

impl PoiseuilleSeries {
    /// `u(y, t)` from the series, summed to 200 terms.
    pub fn velocity(&self, y: f64, t: f64) -> f64 {
        let (l, f, nu) = (self.width, self.force, self.nu);
        let steady = f / (2.0 * nu) * y * (l - y);
        let transient: f64 = (0..200)
            .map(|n| {
                let k = (2 * n + 1) as f64;
                4.0 * f * l * l / (nu * PI.powi(3) * k.powi(3))
                    * (k * PI * y / l).sin()
                    * (-(k * k) * PI * PI * nu * t / (l * l)).exp()
            })
            .sum();
        steady - transient
    }

    /// `(y_k, mean u_x of layer k)` for each lattice layer.
    pub fn profile<const D: usize>(&self, p: &Particles<D>) -> Vec<(f64, f64)> {
        let mut sum = vec![0.0; self.layers];
        let mut count = vec![0usize; self.layers];
        for i in p.fluid() {
            let k = ((p.x[i][1] / self.dx).floor().max(0.0) as usize).min(self.layers - 1);
            sum[k] += p.u[i][0];
            count[k] += 1;
        }
        (0..self.layers)
            .map(|k| {
                (
                    (k as f64 + 0.5) * self.dx,
                    if count[k] > 0 {
                        sum[k] / count[k] as f64
                    } else {
                        0.0
                    },
                )
            })
            .collect()
    }

    /// `u_x` on the centre line `y = L/2`: the layer means of [`Self::profile`] interpolated
    /// linearly between the two layers whose centres straddle it (with an odd number of
    /// layers, the middle layer's mean). Against the parabola the interpolation reads low by
    /// `u_max (dx / L)^2`, 0.25% at `L/dx = 20`.
    pub fn centre_velocity<const D: usize>(&self, p: &Particles<D>) -> f64 {
        let profile = self.profile(p);
        let s = (0.5 * self.width / self.dx - 0.5).max(0.0);
        let k = (s.floor() as usize).min(self.layers - 1);
        let w = s - k as f64;
        match profile.get(k + 1) {
            Some(&(_, above)) => (1.0 - w) * profile[k].1 + w * above,
            None => profile[k].1,
        }
    }

    /// Relative L2 error of the layer profile against the series at time `t`.
    pub fn l2_error<const D: usize>(&self, p: &Particles<D>, t: f64) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for (y, u) in self.profile(p) {
            let e = self.velocity(y, t);
            num += (u - e).powi(2);
            den += e * e;
        }
        (num / den).sqrt()
    }
}

impl<const D: usize> SceneMeasure<D> for PoiseuilleSeries {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn names(&self) -> Vec<String> {
        vec!["profile_l2_error".into(), "centre_velocity".into()]
    }
    fn values(&self, sim: &Simulation<D>) -> Vec<f64> {
        vec![
            self.l2_error(&sim.particles, sim.time()),
            self.centre_velocity(&sim.particles),
        ]
    }
    fn panels(&self) -> Vec<Panel> {
        let series = *self;
        vec![
            Panel {
                title: "centre-line velocity against the series solution".into(),
                x: ("t".into(), "t [s]".into()),
                y: ("centre_velocity".into(), "u at y = L/2 [m/s]".into()),
                reference: Some(Reference::Curve {
                    label: "series (Morris et al. 1997)".into(),
                    y: Box::new(move |t| series.velocity(0.5 * series.width, t)),
                }),
                log_y: false,
            },
            Panel {
                title: "velocity profile error against the series solution".into(),
                x: ("t".into(), "t [s]".into()),
                y: (
                    "profile_l2_error".into(),
                    "relative L2 error of the profile".into(),
                ),
                reference: None,
                log_y: true,
            },
        ]
    }
}
