//! Probes: what a scene asks to be measured at fixed points, written to `probes.csv`.
//!
//! A point probe at `x` reports the Shepard interpolant over the fluid particles within the
//! kernel's support,
//!
//! ```text
//! f(x) = sum_j f_j W(x - x_j) V_j / sum_j W(x - x_j) V_j,     V_j = m_j / rho_j,
//! ```
//!
//! of the pressure (`quantity = "pressure"`, one column `NAME`) or the velocity
//! (`quantity = "velocity"`, columns `NAME_u` and `NAME_v`), distances taken through periodic
//! axes. Walls are left out, so a probe next to a wall reads the fluid, not the wall's
//! extrapolated values; a probe with no fluid particle in reach reads NaN (it is in air).
//! A scene lists its probes as
//!
//! ```toml
//! [[probes]]
//! name = "p_mid"
//! quantity = "pressure"
//! at = [1.0, 0.5]
//! ```

use super::{Panel, SceneError};
use serde::Deserialize;
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::{Domain, Particles, Simulation, Vector2};

/// What a point probe measures.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    Pressure,
    Velocity,
}

/// One `[[probes]]` entry.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ProbeSpec {
    /// Column name in `probes.csv` (velocity probes add `_u` and `_v`).
    pub name: String,
    pub quantity: Quantity,
    /// Where, in the scene's units.
    pub at: [f64; 2],
}

/// The Shepard interpolant at `x` of `value(j)` over the fluid particles, or NaN where none
/// is within `kernel`'s support.
pub fn shepard(
    p: &Particles<2>,
    domain: &Domain<2>,
    kernel: &impl SmoothingKernel,
    x: Vector2,
    value: impl Fn(usize) -> f64,
) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for j in p.fluid() {
        let w = kernel.w(domain.delta(&x, &p.x[j]).norm_squared());
        if w > 0.0 {
            let v = p.volume(j);
            num += value(j) * w * v;
            den += w * v;
        }
    }
    if den > 0.0 {
        num / den
    } else {
        f64::NAN
    }
}

/// A scene's probes, checked.
#[derive(Clone, Debug, Default)]
pub struct Probes {
    pub specs: Vec<ProbeSpec>,
}

impl Probes {
    /// Checks names (unique, non-empty) and places (finite, inside `domain`).
    pub fn new(specs: &[ProbeSpec], domain: &Domain<2>) -> Result<Probes, SceneError> {
        for (k, s) in specs.iter().enumerate() {
            let key = |field: &str| format!("probes.{k}.{field}");
            if s.name.trim().is_empty() || s.name.contains(',') {
                return Err(SceneError::new(
                    key("name"),
                    "a probe needs a name without commas (it is a column of probes.csv)",
                ));
            }
            if specs[..k].iter().any(|o| o.name == s.name) {
                return Err(SceneError::new(
                    key("name"),
                    format!("another probe is already called `{}`", s.name),
                ));
            }
            let inside = (0..2).all(|a| {
                s.at[a].is_finite() && s.at[a] >= domain.min[a] && s.at[a] <= domain.max[a]
            });
            if !inside {
                return Err(SceneError::new(
                    key("at"),
                    format!(
                        "the probe `{}` at {:?} is outside the domain [{}, {}] x [{}, {}]",
                        s.name, s.at, domain.min.x, domain.max.x, domain.min.y, domain.max.y
                    ),
                ));
            }
        }
        Ok(Probes {
            specs: specs.to_vec(),
        })
    }

    pub fn is_empty(&self) -> bool {
        self.specs.is_empty()
    }

    /// The columns of `probes.csv` after `t`.
    pub fn names(&self) -> Vec<String> {
        self.specs
            .iter()
            .flat_map(|s| match s.quantity {
                Quantity::Pressure => vec![s.name.clone()],
                Quantity::Velocity => vec![format!("{}_u", s.name), format!("{}_v", s.name)],
            })
            .collect()
    }

    /// One panel of `probes.png` per column of `probes.csv`, against `t`.
    pub fn panels(&self) -> Vec<Panel> {
        self.names()
            .into_iter()
            .map(|name| Panel {
                title: format!("probe `{name}`"),
                x: ("t".into(), "t".into()),
                y: (name.clone(), name),
                reference: None,
                log_y: false,
            })
            .collect()
    }

    /// The probes' readings now, one per name.
    pub fn values(&self, sim: &Simulation<2>) -> Vec<f64> {
        let (p, d, k) = (&sim.particles, &sim.domain, sim.kernel());
        self.specs
            .iter()
            .flat_map(|s| {
                let x = Vector2::new(s.at[0], s.at[1]);
                match s.quantity {
                    Quantity::Pressure => vec![shepard(p, d, k, x, |j| p.p[j])],
                    Quantity::Velocity => vec![
                        shepard(p, d, k, x, |j| p.u[j].x),
                        shepard(p, d, k, x, |j| p.u[j].y),
                    ],
                }
            })
            .collect()
    }
}
