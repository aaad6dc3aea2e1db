//! Named measures a scene asks for, besides its probes: `[[measures]]` entries, each a
//! `type` and its parameters, whose values become columns of `diagnostics.csv` and panels
//! of `diagnostics.png` (see [`SceneMeasure`]). A measure is found by its `type`; adding one
//! is a variant here and the file that computes it.
//!
//! | `type` | parameters | columns | file |
//! | --- | --- | --- | --- |
//! | `hydrostatic_pressure` | `x` (the vertical line; and `y` in 3D), `depth` (H, the surface above the floor at 0) | `t_sqrt_g_over_H`, `pressure_rms_error`, `max_speed_over_sqrt_gH` | [`super::centre_line_pressure`] |
//! | `surge_front` | `column_width` (a), `column_height` (H) of a column at the left wall `x = 0` (in 3D as wide as the tank) | `T_sqrt_g_over_a`, `front_over_a`, `height_over_H` | [`super::surge_front`] |
//! | `taylor_green` | `length` (L, the periodic box's side; in 3D extruded along z), `u0` (U; nu from the scheme, rho0 from the fluid) | `max_speed_ratio`, `velocity_l2_error` | [`super::taylor_green`] |
//! | `poiseuille_profile` | `width` (L, walls at y = 0 and L, in 3D periodic in x and z; F from `fluid.gravity`, nu from the scheme) | `profile_l2_error`, `centre_velocity` | [`super::poiseuille_profile`] |
//!
//! ```toml
//! [[measures]]
//! type = "hydrostatic_pressure"
//! x = 1.0
//! depth = 1.0
//! ```

use super::centre_line_pressure::CentreLinePressure;
use super::poiseuille_profile::PoiseuilleSeries;
use super::spec::SceneSpec;
use super::surge_front::SurgeFront;
use super::taylor_green::TaylorGreen;
use super::{downward_gravity, positive, Panel, SceneError, SceneMeasure};
use crate::reference::PaperWcsph;
use serde::Deserialize;
use sph_runtime::{Simulation, SimulationConfig};

/// One `[[measures]]` entry.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum MeasureSpec {
    /// Fluid at rest under gravity: the pressure on the vertical line at `x` (at `(x, y)` in
    /// 3D) against `rho0 g (H - height)`.
    HydrostaticPressure {
        x: f64,
        depth: f64,
        #[serde(default)]
        y: Option<f64>,
    },
    /// Channel flow driven along x between walls at `y = 0` and `y = width`: the layer
    /// profile against the series solution from rest.
    PoiseuilleProfile { width: f64 },
    /// The Taylor–Green vortex in a periodic box of side `length`, speed `u0`: the velocity
    /// against the analytic decaying field.
    TaylorGreen { length: f64, u0: f64 },
    /// A dam break: the surge front and the residual column against Martin & Moyce (1952).
    SurgeFront {
        column_width: f64,
        column_height: f64,
    },
}

impl MeasureSpec {
    /// What `sph plan` says of it.
    pub fn describe(&self) -> String {
        match self {
            MeasureSpec::HydrostaticPressure { x, depth, y: None } => format!(
                "hydrostatic_pressure: the pressure on x = {x} against rho0 g ({depth} - y)"
            ),
            MeasureSpec::HydrostaticPressure {
                x,
                depth,
                y: Some(y),
            } => format!(
                "hydrostatic_pressure: the pressure on x = {x}, y = {y} against rho0 g ({depth} - z)"
            ),
            MeasureSpec::SurgeFront {
                column_width,
                column_height,
            } => format!(
                "surge_front: the front and the residual height of a {column_width} x {column_height} column against Martin & Moyce (1952)"
            ),
            MeasureSpec::TaylorGreen { length, u0 } => format!(
                "taylor_green: the velocity in the {length} x {length} periodic box against the analytic vortex of speed {u0}"
            ),
            MeasureSpec::PoiseuilleProfile { width } => format!(
                "poiseuille_profile: the layer profile across y in [0, {width}] against the series solution"
            ),
        }
    }
}

/// The scene's measures: nothing, one, or several side by side.
pub fn build<const D: usize>(
    spec: &SceneSpec,
    config: &SimulationConfig<D>,
    params: &PaperWcsph,
    dx: f64,
) -> Result<Box<dyn SceneMeasure<D>>, SceneError> {
    let kernel = params.kernel;
    let mut built: Vec<Box<dyn SceneMeasure<D>>> = Vec::new();
    for (k, m) in spec.measures.iter().enumerate() {
        let key = |field: &str| format!("measures.{k}.{field}");
        built.push(match m {
            MeasureSpec::HydrostaticPressure { x, depth, y } => {
                positive(&key("depth"), *depth)?;
                if !x.is_finite() {
                    return Err(SceneError::new(key("x"), "must be a finite number"));
                }
                let y = match (D, y) {
                    (3, Some(y)) if y.is_finite() => *y,
                    (3, Some(_)) => {
                        return Err(SceneError::new(key("y"), "must be a finite number"))
                    }
                    (3, None) => {
                        return Err(SceneError::new(
                            key("y"),
                            "a 3D scene's vertical line needs its `y` as well as its `x`",
                        ))
                    }
                    (_, Some(_)) => {
                        return Err(SceneError::new(
                            key("y"),
                            "in a 2D scene the line is vertical at `x`: no `y`",
                        ))
                    }
                    (_, None) => 0.0,
                };
                Box::new(CentreLinePressure::<D> {
                    x: *x,
                    y,
                    depth: *depth,
                    rho0: spec.fluid.rho0,
                    g: downward_gravity(spec, "hydrostatic_pressure measure")?,
                    body_force: config.body_force,
                    kernel,
                })
            }
            MeasureSpec::SurgeFront {
                column_width,
                column_height,
            } => {
                positive(&key("column_width"), *column_width)?;
                positive(&key("column_height"), *column_height)?;
                Box::new(SurgeFront {
                    a: *column_width,
                    height: *column_height,
                    dx,
                    g: downward_gravity(spec, "surge_front measure")?,
                })
            }
            MeasureSpec::TaylorGreen { length, u0 } => {
                positive(&key("length"), *length)?;
                positive(&key("u0"), *u0)?;
                Box::new(TaylorGreen {
                    length: *length,
                    u0: *u0,
                    nu: params.viscosity.nu(),
                    rho0: params.rho0,
                })
            }
            MeasureSpec::PoiseuilleProfile { width } => {
                positive(&key("width"), *width)?;
                let nu = params.viscosity.nu();
                if nu <= 0.0 {
                    return Err(SceneError::new(
                        "scheme.params",
                        "the Poiseuille profile needs a viscosity `nu`",
                    ));
                }
                let force = match spec.fluid.gravity.as_deref() {
                    Some([f, rest @ ..]) if *f != 0.0 && rest.iter().all(|&c| c == 0.0) => *f,
                    _ => return Err(SceneError::new(
                        "fluid.gravity",
                        "the Poiseuille profile needs the driving force along x, e.g. [2e-4, 0.0]",
                    )),
                };
                Box::new(PoiseuilleSeries {
                    width: *width,
                    force,
                    nu,
                    dx,
                    layers: ((width / dx).round() as usize).max(1),
                })
            }
        });
    }
    Ok(match built.len() {
        0 => Box::new(super::bodies::NoMeasure),
        1 => built.pop().expect("one"),
        _ => Box::new(MeasureList(built)),
    })
}

/// Several measures, their columns one after the other.
pub struct MeasureList<const D: usize = 2>(pub Vec<Box<dyn SceneMeasure<D>>>);

impl<const D: usize> SceneMeasure<D> for MeasureList<D> {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn names(&self) -> Vec<String> {
        self.0.iter().flat_map(|m| m.names()).collect()
    }
    fn values(&self, sim: &Simulation<D>) -> Vec<f64> {
        self.0.iter().flat_map(|m| m.values(sim)).collect()
    }
    fn panels(&self) -> Vec<Panel> {
        self.0.iter().flat_map(|m| m.panels()).collect()
    }
}
