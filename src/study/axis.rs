//! The choices a study varies, one [`Axis`] each, all in [`AXES`].
//!
//! An axis names a choice a researcher makes (the kernel, `h/dx`, the scheme, a fix switched
//! on or off, the integrator, ...), the values it can take, how to read the value a scene
//! file has and how to set another. Every row of `study.csv` has one column per axis with
//! the value its run used, so a row describes its configuration completely. Adding a choice
//! to the study (floating-point precision, once the runtime has f32 passes) is one more
//! entry of [`AXES`]; a study plan ([`super::plan`]) then names the values to try.
//!
//! Axes are applied in the order of [`AXES`]; `scheme` comes last, so the effects the other
//! axes switch (named as the paper's scheme names them) are mapped onto the library scheme
//! by [`crate::scenes::variant::with_scheme`], as `sph run --scheme` does.
//!
//! Resolution is not an axis: every configuration runs at each of its case's levels.

use crate::scenes::spec::{IntegratorName, SceneSpec, SearchName, WallModelName, Walls};
use crate::scenes::variant::with_scheme;
use crate::schemes::{find_scheme, scheme_names};

/// One choice the study can vary.
pub struct Axis {
    /// The name: a column of `study.csv` and what a plan says (`kernel=wendland_c2`).
    pub name: &'static str,
    /// What the choice is, for the README and `--help`.
    pub about: &'static str,
    /// The values a plan may ask for (`None`: any value [`Axis::apply`] accepts).
    pub values: Option<&'static [&'static str]>,
    /// The value the scene has.
    pub read: fn(&SceneSpec) -> String,
    /// Sets the value, or says why the scene cannot take it.
    pub apply: fn(&mut SceneSpec, &str) -> Result<(), Refusal>,
}

/// Why a scene cannot take an axis' value: `walls=dbc: the scene has no walls`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct Refusal(pub String);

impl From<String> for Refusal {
    fn from(reason: String) -> Self {
        Refusal(reason)
    }
}

fn refuse<T>(reason: impl Into<String>) -> Result<T, Refusal> {
    Err(Refusal(reason.into()))
}

/// Every axis, in the order they are applied.
pub const AXES: &[Axis] = &[
    Axis {
        name: "kernel",
        about: "smoothing kernel and, for the Gaussian, its cut-off radius",
        values: Some(&["gaussian_2h", "gaussian_3h", "wendland_c2", "cubic_spline"]),
        read: read_kernel,
        apply: apply_kernel,
    },
    Axis {
        name: "h_over_dx",
        about: "smoothing length over particle spacing",
        values: None,
        read: |s| number(s.discretisation.h_over_dx),
        apply: |s, v| {
            s.discretisation.h_over_dx = positive(v)?;
            Ok(())
        },
    },
    Axis {
        name: "shifting",
        about: "the runtime's δ⁺ particle shifting (Sun et al. 2017) with Lind's anti-clumping term",
        values: Some(&["on", "off"]),
        read: |s| on_off(s.shifting.is_some() || has(s, "shifting")),
        apply: apply_shifting,
    },
    Axis {
        name: "walls",
        about: "wall model: Adami et al. (2012) or dynamic boundary particles (Crespo et al. 2007)",
        values: Some(&["adami", "dbc"]),
        read: read_walls,
        apply: apply_walls,
    },
    Axis {
        name: "viscosity",
        about: "the viscous operator: the paper's π_ij form or Morris et al. (1997)",
        values: Some(&["viscosity", "viscosity_morris"]),
        read: |s| first_on(s, &["viscosity", "viscosity_morris"]),
        apply: |s, v| switch_one_of(s, &["viscosity", "viscosity_morris"], v, None),
    },
    Axis {
        name: "diffusion",
        about: "density diffusion: Molteni–Colagrossi over all neighbours, over fluid neighbours only, or none",
        values: Some(&["diffusion", "diffusion_fluid", "off"]),
        read: |s| first_on(s, &["diffusion", "diffusion_fluid", "damping"]),
        apply: |s, v| switch_one_of(s, &["diffusion", "diffusion_fluid"], v, Some(("delta", 0.1))),
    },
    Axis {
        name: "integrator",
        about: "time integrator: kick-drift-kick (Störmer–Verlet) or explicit Euler",
        values: Some(&["kick_drift_kick", "euler"]),
        read: |s| {
            match s.integrator.kind {
                IntegratorName::KickDriftKick => "kick_drift_kick",
                IntegratorName::Euler => "euler",
            }
            .into()
        },
        apply: |s, v| {
            s.integrator.kind = match v {
                "kick_drift_kick" => IntegratorName::KickDriftKick,
                "euler" => IntegratorName::Euler,
                _ => return refuse(format!("no integrator `{v}`")),
            };
            Ok(())
        },
    },
    Axis {
        name: "cfl",
        about: "the acoustic CFL number of the adaptive time step",
        values: None,
        read: |s| number(s.integrator.cfl),
        apply: |s, v| {
            s.integrator.cfl = positive(v)?;
            Ok(())
        },
    },
    Axis {
        name: "search",
        about: "neighbour search: cell-list rebuild every step, Verlet list with a 0.5 dx skin, or the paper's incremental update",
        values: Some(&["rebuild", "verlet", "incremental"]),
        read: |s| {
            match s.discretisation.search {
                SearchName::Rebuild => "rebuild",
                SearchName::Verlet => "verlet",
                SearchName::Incremental => "incremental",
            }
            .into()
        },
        apply: |s, v| {
            let d = &mut s.discretisation;
            (d.search, d.verlet_skin) = match v {
                "rebuild" => (SearchName::Rebuild, None),
                "verlet" => (SearchName::Verlet, Some(0.5)),
                "incremental" => (SearchName::Incremental, None),
                _ => return refuse(format!("no neighbour search `{v}`")),
            };
            Ok(())
        },
    },
    Axis {
        name: "scheme",
        about: "the library scheme, with the scene's effects mapped onto its own",
        values: None,
        read: |s| s.scheme.name.clone(),
        apply: |s, v| {
            let scheme = find_scheme(v).ok_or_else(|| {
                format!(
                    "no library scheme `{v}` (library: {})",
                    scheme_names().join(", ")
                )
            })?;
            *s = with_scheme(s, &scheme);
            Ok(())
        },
    },
];

/// The axis called `name`.
pub fn axis(name: &str) -> Option<&'static Axis> {
    AXES.iter().find(|a| a.name == name)
}

/// `spec` with the values `overrides` gives (axis name, value), applied in the order of
/// [`AXES`]; `Err` names the axis and why.
pub fn apply_all(spec: &SceneSpec, overrides: &[(String, String)]) -> Result<SceneSpec, Refusal> {
    for (name, _) in overrides {
        if axis(name).is_none() {
            let names: Vec<&str> = AXES.iter().map(|a| a.name).collect();
            return refuse(format!("no axis `{name}` (axes: {})", names.join(", ")));
        }
    }
    let mut spec = spec.clone();
    for a in AXES {
        for (_, value) in overrides.iter().filter(|(n, _)| n == a.name) {
            if let Some(values) = a.values {
                if !values.contains(&value.as_str()) {
                    return refuse(format!(
                        "{}: no value `{value}` (values: {})",
                        a.name,
                        values.join(", ")
                    ));
                }
            }
            (a.apply)(&mut spec, value).map_err(|e| Refusal(format!("{}={value}: {e}", a.name)))?;
        }
    }
    Ok(spec)
}

/// The value of every axis in `spec`, in the order of [`AXES`].
pub fn read_all(spec: &SceneSpec) -> Vec<(&'static str, String)> {
    AXES.iter().map(|a| (a.name, (a.read)(spec))).collect()
}

/// A number as a plan writes it: `1.0`, `1.3`, `0.25`.
pub fn number(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{v:.1}")
    } else {
        format!("{v}")
    }
}

fn positive(v: &str) -> Result<f64, Refusal> {
    match v.parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        _ => refuse(format!("`{v}` is not a positive number")),
    }
}

fn on_off(on: bool) -> String {
    if on { "on" } else { "off" }.into()
}

fn has(s: &SceneSpec, effect: &str) -> bool {
    s.scheme.effects.iter().any(|e| e == effect)
}

fn first_on(s: &SceneSpec, effects: &[&str]) -> String {
    effects
        .iter()
        .find(|e| has(s, e))
        .map_or("off".into(), |e| e.to_string())
}

/// `wendland_c2`, or `gaussian_3h` for a kernel with a support parameter.
fn read_kernel(s: &SceneSpec) -> String {
    let d = &s.discretisation;
    match crate::kernels::by_name(&d.kernel) {
        Some(def) if def.support_param.is_some() => {
            format!("{}_{}h", d.kernel, d.cutoff.unwrap_or(def.support))
        }
        _ => d.kernel.clone(),
    }
}

fn apply_kernel(s: &mut SceneSpec, v: &str) -> Result<(), Refusal> {
    let d = &mut s.discretisation;
    if crate::kernels::by_name(v).is_some() {
        (d.kernel, d.cutoff) = (v.to_string(), None);
        return Ok(());
    }
    // `gaussian_2h`: a kernel with its support parameter.
    let parameterised = v.rsplit_once('_').and_then(|(name, support)| {
        let def = crate::kernels::by_name(name)?;
        def.support_param?;
        Some((name, support.strip_suffix('h')?))
    });
    let Some((name, support)) = parameterised else {
        return refuse(format!(
            "no kernel `{v}`; the library has {} (a support parameter as `gaussian_2h`)",
            crate::kernels::names().join(", ")
        ));
    };
    (d.kernel, d.cutoff) = (name.to_string(), Some(positive(support)?));
    Ok(())
}

fn apply_shifting(s: &mut SceneSpec, v: &str) -> Result<(), Refusal> {
    if has(s, "shifting") {
        return refuse("the scheme shifts particles itself (its `shifting` effect)");
    }
    s.shifting = match v {
        // the scene's own settings where it shifts already (e.g. taylor_green_3d's R = 1.6)
        "on" => Some(s.shifting.take().unwrap_or_default()),
        "off" => None,
        _ => return refuse(format!("`{v}` is neither on nor off")),
    };
    Ok(())
}

fn read_walls(s: &SceneSpec) -> String {
    if !crate::scenes::effects::has_walls(&s.geometry) {
        return "none".into();
    }
    match s.walls.as_ref().map(|w| w.model).unwrap_or_default() {
        WallModelName::Adami => "adami",
        WallModelName::Dbc => "dbc",
    }
    .into()
}

fn apply_walls(s: &mut SceneSpec, v: &str) -> Result<(), Refusal> {
    if !crate::scenes::effects::has_walls(&s.geometry) {
        return refuse("the scene has no walls");
    }
    let model = match v {
        "adami" => WallModelName::Adami,
        "dbc" => WallModelName::Dbc,
        _ => return refuse(format!("no wall model `{v}`")),
    };
    s.walls = Some(Walls { model });
    Ok(())
}

/// Switches on `value`, one of the alternatives `group` (or `off`: none of them); a scene
/// without any of them gets the parameter `param` it then needs.
fn switch_one_of(
    s: &mut SceneSpec,
    group: &[&str],
    value: &str,
    param: Option<(&str, f64)>,
) -> Result<(), Refusal> {
    if value != "off" && !group.contains(&value) {
        return refuse(format!("`{value}` is none of {}", group.join(", ")));
    }
    for e in group {
        s.scheme.set_effect(e, false);
    }
    if let Some((name, default)) = param {
        if value == "off" {
            s.scheme.params.remove(name);
        } else {
            s.scheme.params.entry(name.into()).or_insert(default);
        }
    }
    if value != "off" {
        s.scheme.set_effect(value, true);
    }
    Ok(())
}
