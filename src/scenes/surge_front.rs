//! The dam break's measure (`[[measures]] type = "surge_front"`, `column_width = a`,
//! `column_height = H`): a water column released against the left wall of a tank at `x = 0`
//! on a floor at `y = 0` (`scenes/dam_break.toml`).
//!
//! Measures, for comparison with Martin & Moyce (1952): the surge front
//! `x_front / a = (max_i x_i + dx/2) / a` (the front particle's centre plus half a spacing, so
//! that the front starts at exactly `a`), the residual column height at the left wall
//! `(max y_i over x_i < 2 dx, + dx/2) / H`, and the dimensionless time `T = t sqrt(g/a)` — the
//! right scaling for the square column (`n = 1` in Martin & Moyce's `T = n t sqrt(g/a)`).
//!
//! In 3D the column fills the tank's width along y and the height is along z: the front is
//! still the largest `x`, the residual height the largest `z` at the left wall.

use super::{Panel, Reference, SceneMeasure};
use sph_runtime::{Particles, Simulation};

/// Surge front and residual height.
#[derive(Clone, Copy, Debug)]
pub struct SurgeFront {
    pub a: f64,
    pub height: f64,
    pub dx: f64,
    pub g: f64,
}

impl SurgeFront {
    /// `x_front / a`.
    pub fn front<const D: usize>(&self, p: &Particles<D>) -> f64 {
        let xmax = p
            .fluid()
            .map(|i| p.x[i][0])
            .fold(f64::NEG_INFINITY, f64::max);
        (xmax + 0.5 * self.dx) / self.a
    }

    /// Residual column height at the left wall over the initial height.
    pub fn residual_height<const D: usize>(&self, p: &Particles<D>) -> f64 {
        let ymax = p
            .fluid()
            .filter(|&i| p.x[i][0] < 2.0 * self.dx)
            .map(|i| p.x[i][D - 1])
            .fold(0.0, f64::max);
        (ymax + 0.5 * self.dx) / self.height
    }

    /// `T = t sqrt(g / a)`.
    pub fn dimensionless_time(&self, t: f64) -> f64 {
        t * (self.g / self.a).sqrt()
    }
}

/// The window of Martin & Moyce's surge-front data the errors are taken over: before
/// `T = 0.5` the front has barely moved (and the data is read off a plot), after `T = 2.5`
/// the run has ended (`T = 2.6` in the tests and the study).
pub const FRONT_WINDOW: (f64, f64) = (0.5, 2.5);

/// `(T, relative error)` of a front history `(T, x/a)` against Martin & Moyce (1952) at the
/// data's times in [`FRONT_WINDOW`], the history interpolated linearly.
pub fn front_errors(history: &[(f64, f64)]) -> Vec<(f64, f64)> {
    crate::data::martin_moyce_surge_front()
        .into_iter()
        .filter(|(t, _)| (FRONT_WINDOW.0..=FRONT_WINDOW.1).contains(t))
        .map(|(t, x)| (t, (crate::data::interpolate(history, t) - x) / x))
        .collect()
}

impl<const D: usize> SceneMeasure<D> for SurgeFront {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn names(&self) -> Vec<String> {
        vec![
            "T_sqrt_g_over_a".into(),
            "front_over_a".into(),
            "height_over_H".into(),
        ]
    }
    fn values(&self, sim: &Simulation<D>) -> Vec<f64> {
        let p = &sim.particles;
        vec![
            self.dimensionless_time(sim.time()),
            self.front(p),
            self.residual_height(p),
        ]
    }
    fn panels(&self) -> Vec<Panel> {
        vec![
            Panel {
                title: "surge front against Martin & Moyce (1952)".into(),
                x: ("T_sqrt_g_over_a".into(), "T = t √(g/a)".into()),
                y: ("front_over_a".into(), "x_front / a".into()),
                reference: Some(Reference::Points {
                    label: "Martin & Moyce (1952)".into(),
                    points: crate::data::martin_moyce_surge_front(),
                }),
                log_y: false,
            },
            Panel {
                title: "residual column height against Martin & Moyce (1952)".into(),
                x: ("T_sqrt_g_over_a".into(), "T = t √(g/a)".into()),
                y: ("height_over_H".into(), "h / H at the left wall".into()),
                reference: Some(Reference::Points {
                    label: "Martin & Moyce (1952)".into(),
                    points: crate::data::martin_moyce_height(),
                }),
                log_y: false,
            },
        ]
    }
}
