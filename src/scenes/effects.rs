//! The scheme a scene runs, its effects and its parameters — checked before anything runs.
//!
//! A scene names the effects it switches on (`[scheme] effects = [...]`); the scheme adds its
//! always-on ones. The checks, each naming the scene key it is about:
//!
//! - an unknown effect is an error listing the scheme's effects, with a suggestion for a
//!   near miss; two alternatives of one exclusive group (two viscous operators) contradict;
//! - a parameter an active effect needs and the scene does not give is an error naming the
//!   parameter and the effect; `gravity` needs a body force (`fluid.gravity`, or the
//!   geometry's driving force);
//! - a parameter only inactive effects read, a gravity no active effect applies and a
//!   `[walls]` table in a geometry without walls are warnings: the scene still runs.

use super::spec::{BodiesGeometry, Implementation, SceneSpec};
use super::SceneError;
use crate::reference;
use crate::schemes::{find_scheme, scheme_names};
use sph_runtime::effects::{suggest, EffectError, EffectSet, EffectTable};
use std::collections::BTreeMap;

/// The scheme the hand-written references implement.
const REFERENCE_SCHEME: &str = "mueller2024";

/// A scene's effects and parameter values, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Physics {
    /// The effect table of the chosen implementation.
    pub table: &'static EffectTable,
    pub set: EffectSet,
    /// Every parameter of the scheme (those no active effect reads are 0).
    pub values: BTreeMap<&'static str, f64>,
    /// Problems that do not stop the scene.
    pub warnings: Vec<SceneError>,
}

impl Physics {
    /// True when effect `name` is on.
    pub fn is_on(&self, name: &str) -> bool {
        self.table.index(name).is_some_and(|k| self.set.contains(k))
    }

    /// The value of parameter `name` (0 when the scheme has none of that name).
    pub fn value(&self, name: &str) -> f64 {
        self.values.get(name).copied().unwrap_or(0.0)
    }
}

fn effect_error(e: EffectError) -> SceneError {
    SceneError::new("scheme.effects", e.to_string())
}

/// True for an effect that applies the body force itself (a per-particle `body_force` term,
/// like `gravity`): the scene's body force is given to the scheme only when one is on. Pair
/// terms that read it (Fourtakas' hydrostatic correction) then see it, and see zero otherwise.
pub fn applies_body_force(e: &sph_runtime::effects::EffectInfo) -> bool {
    e.body_force && !e.pair_level
}

/// True when the geometry has wall particles.
pub fn has_walls(g: &BodiesGeometry) -> bool {
    use super::spec::Role::Wall;
    g.bodies.iter().any(|b| b.role == Wall) || g.particles.iter().any(|f| f.role == Wall)
}

/// Checks the scene's `[scheme]` against the scheme's effects (see the module docs).
/// `h` is the smoothing length (for `alpha`).
pub fn resolve(spec: &SceneSpec, h: f64) -> Result<Physics, SceneError> {
    let s = &spec.scheme;
    let Some(scheme) = find_scheme(&s.name) else {
        let names = scheme_names();
        let hint = suggest(&s.name, names.iter().copied())
            .map(|n| format!("; did you mean `{n}`?"))
            .unwrap_or_default();
        return Err(SceneError::new(
            "scheme.name",
            format!(
                "unknown scheme `{}`{hint} (the library has: {})",
                s.name,
                names.join(", ")
            ),
        ));
    };
    let (table, names): (&'static EffectTable, &'static [&'static str]) = match s.implementation
    {
        Implementation::Generated => (scheme.effects, scheme.params),
        Implementation::Loop | Implementation::Matrix if s.name == REFERENCE_SCHEME => {
            (&reference::EFFECTS, scheme.params)
        }
        Implementation::Loop | Implementation::Matrix => {
            return Err(SceneError::new(
                "scheme.implementation",
                format!(
                    "the hand-written references implement `{REFERENCE_SCHEME}` only; `{}` runs compiled (`implementation = \"generated\"`)",
                    s.name
                ),
            ))
        }
    };
    let set = table.select(&s.effects).map_err(effect_error)?;
    let mut warnings = Vec::new();

    // Parameter values: rho0 and c0 from [fluid], the rest from [scheme.params].
    let mut given: BTreeMap<&'static str, (f64, String, &str)> = BTreeMap::new();
    for (name, &value) in &s.params {
        let key = format!("scheme.params.{name}");
        if !value.is_finite() || value < 0.0 {
            return Err(SceneError::new(
                key,
                format!("must be a finite number >= 0, got {value}"),
            ));
        }
        if name == "rho0" || name == "c0" {
            return Err(SceneError::new(
                key,
                format!("`{name}` is set in `[fluid]`, not here"),
            ));
        }
        let target = if name == "alpha" && !names.contains(&"alpha") && names.contains(&"nu") {
            if s.params.contains_key("nu") {
                return Err(SceneError::new(
                    key,
                    "give either `nu` or `alpha` (which sets `nu = alpha h c0 / (2 (d + 2))`, `/ 8` in 2D), not both",
                ));
            }
            "nu"
        } else {
            match names.iter().find(|n| **n == name) {
                Some(n) => n,
                None => {
                    let mut valid: Vec<&str> = names
                        .iter()
                        .copied()
                        .filter(|n| *n != "rho0" && *n != "c0")
                        .collect();
                    if names.contains(&"nu") {
                        valid.push("alpha");
                    }
                    let hint = suggest(name, valid.iter().copied())
                        .map(|n| format!("; did you mean `{n}`?"))
                        .unwrap_or_default();
                    return Err(SceneError::new(
                        key,
                        format!(
                            "the scheme has no parameter `{name}`{hint} (its parameters: {})",
                            valid.join(", ")
                        ),
                    ));
                }
            }
        };
        let value = if name == "alpha" && target == "nu" {
            sph_runtime::viscosity_alpha::nu_from_alpha(value, h, spec.fluid.c0, 2)
        } else {
            value
        };
        given.insert(target, (value, key, name.as_str()));
    }
    let mut values = BTreeMap::new();
    for &name in names {
        let value = match name {
            "rho0" => spec.fluid.rho0,
            "c0" => spec.fluid.c0,
            _ => match given.get(name) {
                Some(&(v, ref key, written)) => {
                    if !table.param_used(set, name) {
                        let what = if written == name {
                            format!("`{name}` is")
                        } else {
                            format!("`{written}` sets `{name}`, which is")
                        };
                        warnings.push(SceneError::new(
                            key.clone(),
                            format!(
                                "unused: {what} read only by {}, which this scene does not switch on",
                                quoted(&table.users_of(name))
                            ),
                        ));
                    }
                    v
                }
                None => {
                    if let Some(effect) = table
                        .effects
                        .iter()
                        .enumerate()
                        .find(|(k, e)| set.contains(*k) && e.params.contains(&name))
                        .map(|(_, e)| e.name)
                    {
                        let alt = if name == "nu" { " (or `alpha`)" } else { "" };
                        return Err(SceneError::new(
                            "scheme.params",
                            format!(
                                "the effect `{effect}` needs the parameter `{name}`{alt}: add it to `[scheme] params`"
                            ),
                        ));
                    }
                    0.0
                }
            },
        };
        values.insert(name, value);
    }

    // The body force.
    let reads_force = table
        .effects
        .iter()
        .enumerate()
        .any(|(k, e)| set.contains(k) && applies_body_force(e));
    let has_force = spec.fluid.gravity.is_some();
    if reads_force && !has_force {
        let effect = table
            .effects
            .iter()
            .find(|e| applies_body_force(e))
            .map_or("gravity", |e| e.name);
        return Err(SceneError::new(
            "scheme.effects",
            format!(
                "the effect `{effect}` needs a body force: set `fluid.gravity`, e.g. [0.0, -9.81]"
            ),
        ));
    }
    if !reads_force && (spec.fluid.gravity.is_some()) {
        let key = if spec.fluid.gravity.is_some() {
            "fluid.gravity"
        } else {
            "geometry.force"
        };
        warnings.push(SceneError::new(
            key,
            "unused: no active effect applies the body force (switch on `gravity`)",
        ));
    }
    if !has_walls(&spec.geometry) && spec.walls.is_some() {
        warnings.push(SceneError::new(
            "walls",
            "unused: this geometry has no walls",
        ));
    }
    Ok(Physics {
        table,
        set,
        values,
        warnings,
    })
}

fn quoted(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}
