//! Taylor–Green vortex in a periodic box of side `L` (the analytic solution used by PySPH and
//! TrixiParticles.jl):
//!
//! ```text
//! u = -U e^{bt} cos(2 pi x/L) sin(2 pi y/L),   v = U e^{bt} sin(2 pi x/L) cos(2 pi y/L),
//! p = -rho0 U^2 e^{2bt} (cos(4 pi x/L) + cos(4 pi y/L)) / 4,     b = -8 pi^2 nu / L^2
//! ```
//!
//! The scene (`scenes/taylor_green.toml`) is a fluid body filling the periodic box, with the
//! analytic velocity and pressure as its initial fields and `mass = "density"` (so every
//! volume is `dx^2`); no background pressure is added. The measure `taylor_green` (`length`,
//! `u0`; `nu` from the scheme) gives at time `t`: `max |u| / (U e^{bt})` and the relative L2
//! error of the velocity field at the particles' current positions,
//! `sqrt(sum_i |u_i - u_exact(x_i, t)|^2 / sum_i |u_exact(x_i, t)|^2)`.
//!
//! In 3D the vortex is extruded along a periodic `z`: the same field in `(x, y)`, `w = 0`.

use super::{Panel, Reference, SceneMeasure};
use sph_runtime::{Particles, Simulation, Vector};
use std::f64::consts::PI;

/// The analytic Taylor–Green solution.
#[derive(Clone, Copy, Debug)]
pub struct TaylorGreen {
    pub length: f64,
    pub u0: f64,
    pub nu: f64,
    pub rho0: f64,
}

impl TaylorGreen {
    /// Decay rate `b = -8 pi^2 nu / L^2`.
    pub fn decay_rate(&self) -> f64 {
        -8.0 * PI * PI * self.nu / (self.length * self.length)
    }

    /// Velocity at `x`, time `t`.
    pub fn velocity<const D: usize>(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        let k = 2.0 * PI / self.length;
        let a = self.u0 * (self.decay_rate() * t).exp();
        let mut u = Vector::<D>::zeros();
        u[0] = -a * (k * x[0]).cos() * (k * x[1]).sin();
        u[1] = a * (k * x[0]).sin() * (k * x[1]).cos();
        u
    }

    /// Pressure at `x`, time `t`.
    pub fn pressure<const D: usize>(&self, x: &Vector<D>, t: f64) -> f64 {
        let k = 4.0 * PI / self.length;
        let a = self.u0 * (self.decay_rate() * t).exp();
        -self.rho0 * a * a * ((k * x[0]).cos() + (k * x[1]).cos()) / 4.0
    }

    /// `max |u|` of the exact field, `U e^{bt}`.
    pub fn max_speed(&self, t: f64) -> f64 {
        self.u0 * (self.decay_rate() * t).exp()
    }

    /// `max_i |u_i| / (U e^{bt})`.
    pub fn max_speed_ratio<const D: usize>(&self, p: &Particles<D>, t: f64) -> f64 {
        p.max_speed() / self.max_speed(t)
    }

    /// Relative L2 error of the velocity at the particles.
    pub fn l2_error<const D: usize>(&self, p: &Particles<D>, t: f64) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for i in p.fluid() {
            let e = self.velocity(&p.x[i], t);
            num += (p.u[i] - e).norm_squared();
            den += e.norm_squared();
        }
        (num / den).sqrt()
    }
}

impl<const D: usize> SceneMeasure<D> for TaylorGreen {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn names(&self) -> Vec<String> {
        vec!["max_speed_ratio".into(), "velocity_l2_error".into()]
    }
    fn values(&self, sim: &Simulation<D>) -> Vec<f64> {
        vec![
            self.max_speed_ratio(&sim.particles, sim.time()),
            self.l2_error(&sim.particles, sim.time()),
        ]
    }
    fn panels(&self) -> Vec<Panel> {
        let tg = *self;
        vec![
            Panel {
                title: "largest speed against the analytic decay".into(),
                x: ("t".into(), "t [s]".into()),
                y: ("max_speed".into(), "max |u| [m/s]".into()),
                reference: Some(Reference::Curve {
                    label: "exact: U exp(-8 π² ν t / L²)".into(),
                    y: Box::new(move |t| tg.max_speed(t)),
                }),
                log_y: false,
            },
            Panel {
                title: "velocity error against the analytic field".into(),
                x: ("t".into(), "t [s]".into()),
                y: ("velocity_l2_error".into(), "relative L2 error of u".into()),
                reference: None,
                log_y: true,
            },
        ]
    }
}
