//! The hydrostatic measure (`[[measures]] type = "hydrostatic_pressure"`): how far a tank of
//! fluid at rest is from `rho0 f(t) g (H - y)` (Adami et al. 2012, §6, as set up in PySPH's
//! `hydrostatic_tank.py`; `f(t)` is the gravity ramp of `sph_runtime::body_force`).
//!
//! Columns: `t sqrt(g/H)`, the centre-line pressure error
//! `e_p = sqrt(mean_k (p(y_k) - rho0 f(t) g (H - y_k))^2) / (rho0 g H)` at the 19 points
//! `y_k = k H / 20`, `k = 1..19`, on the vertical line at `x` (at `(x, y)` in 3D, where the
//! height is `z`), with `p(y)` the Shepard
//! interpolant `sum_j p_j W_j V_j / sum_j W_j V_j` over fluid particles, and
//! `max |u| / sqrt(g H)`. `H` is the fluid's `depth` above `y = 0`.

use super::{Panel, SceneMeasure};
use sph_runtime::body_force::BodyForce;
use sph_runtime::kernel::Kernel;
use sph_runtime::{Domain, Particles, Simulation, Vector};

/// Pressure along the tank's centre line compared with `rho0 f(t) g (H - y)`.
#[derive(Clone, Copy, Debug)]
pub struct CentreLinePressure<const D: usize = 2> {
    pub x: f64,
    /// The line's `y` in 3D (unused in 2D).
    pub y: f64,
    pub depth: f64,
    pub rho0: f64,
    pub g: f64,
    pub body_force: BodyForce<D>,
    pub kernel: Kernel,
}

impl<const D: usize> CentreLinePressure<D> {
    /// Shepard-interpolated pressure at height `y` on the centre line
    /// ([`super::probes::shepard`]; 0 where no fluid particle is in reach).
    pub fn pressure_at(&self, p: &Particles<D>, y: f64) -> f64 {
        let mut probe = Vector::<D>::repeat(self.y);
        probe[0] = self.x;
        probe[D - 1] = y;
        // The tank has no periodic axis: any box gives plain distances.
        let open = Domain::new(probe, probe);
        let v = super::probes::shepard(p, &open, &self.kernel, probe, |j| p.p[j]);
        if v.is_nan() {
            0.0
        } else {
            v
        }
    }

    /// `(y_k / H, p(y_k) / (rho0 g H), expected)` at the 19 probe points.
    pub fn profile(&self, p: &Particles<D>, t: f64) -> Vec<(f64, f64, f64)> {
        let scale = self.rho0 * self.g * self.depth;
        let f = self.body_force.factor(t);
        (1..20)
            .map(|k| {
                let y = self.depth * k as f64 / 20.0;
                (
                    y / self.depth,
                    self.pressure_at(p, y) / scale,
                    f * (self.depth - y) / self.depth,
                )
            })
            .collect()
    }

    /// RMS pressure error relative to `rho0 g H`.
    pub fn rms_error(&self, p: &Particles<D>, t: f64) -> f64 {
        let prof = self.profile(p, t);
        (prof.iter().map(|(_, s, e)| (s - e).powi(2)).sum::<f64>() / prof.len() as f64).sqrt()
    }

    /// Largest fluid speed over `sqrt(g H)`.
    pub fn speed_ratio(&self, p: &Particles<D>) -> f64 {
        p.max_speed() / (self.g * self.depth).sqrt()
    }
}

impl<const D: usize> SceneMeasure<D> for CentreLinePressure<D> {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn names(&self) -> Vec<String> {
        vec![
            "t_sqrt_g_over_H".into(),
            "pressure_rms_error".into(),
            "max_speed_over_sqrt_gH".into(),
        ]
    }
    fn values(&self, sim: &Simulation<D>) -> Vec<f64> {
        let p = &sim.particles;
        let t = sim.time();
        vec![
            t * (self.g / self.depth).sqrt(),
            self.rms_error(p, t),
            self.speed_ratio(p),
        ]
    }
    fn panels(&self) -> Vec<Panel> {
        vec![
            Panel {
                title: "centre-line pressure error against ρ g (H - y)".into(),
                x: ("t_sqrt_g_over_H".into(), "t √(g/H)".into()),
                y: ("pressure_rms_error".into(), "RMS error / (ρ g H)".into()),
                reference: None,
                log_y: true,
            },
            Panel {
                title: "largest speed (at rest: 0)".into(),
                x: ("t_sqrt_g_over_H".into(), "t √(g/H)".into()),
                y: ("max_speed_over_sqrt_gH".into(), "max |u| / √(g H)".into()),
                reference: None,
                log_y: true,
            },
        ]
    }
}
