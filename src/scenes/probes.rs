//! Probes: what a scene asks to be measured, written to `probes.csv`.
//!
//! A **point probe** at `x` reports the Shepard interpolant over the fluid particles within
//! the kernel's support,
//!
//! ```text
//! f(x) = sum_j f_j W(x - x_j) V_j / sum_j W(x - x_j) V_j,     V_j = m_j / rho_j,
//! ```
//!
//! of the pressure (`quantity = "pressure"`, one column `NAME`) or the velocity
//! (`quantity = "velocity"`, columns `NAME_u` and `NAME_v`, and `NAME_w` in 3D), distances
//! taken through periodic
//! axes. Walls are left out, so a probe next to a wall reads the fluid, not the wall's
//! extrapolated values; a probe with no fluid particle in reach reads NaN (it is in air).
//!
//! A **line probe** (`from`, `to`, `points = N`) is `N` point probes evenly spaced from `from`
//! to `to`, columns `NAME_0` ... `NAME_{N-1}` (with `_u`, `_v` for velocity): a profile.
//!
//! An **elevation gauge** (`quantity = "elevation"`, `from` below, `to` above) reports where
//! along the segment the fluid fraction `phi(x) = sum_j W(x - x_j) V_j` (1 inside the fluid,
//! 1/2 on a flat free surface, 0 in air) last falls below 1/2, scanning from `from` at a
//! quarter of a particle spacing and interpolating linearly: the height (`y`, or `z` in 3D)
//! of that point (for a vertical gauge, the surface's height). A gauge entirely in air reads
//! `from`'s height, one entirely in fluid `to`'s.
//!
//! A **wall-force probe** (`quantity = "force"`, `body = "NAME"` of a wall body) reports the
//! force the fluid's pressure exerts on that body (per unit depth in 2D), columns `NAME_x`,
//! `NAME_y` (and `NAME_z` in 3D):
//! the reaction to the pressure term of the library's schemes, `(p_i + p_j)` form, summed
//! over the pairs of a fluid particle `i` and a wall particle `j` of the body,
//!
//! ```text
//! F = sum_{i fluid} sum_{j in body} V_i V_j (p_i + p_j) gradW_ij,
//! ```
//!
//! with the wall pressures the wall model gave (Adami's extrapolation, or DBC's own). On a
//! flat wall this is the pressure integrated over the wall's surface (tested on the tank's
//! floor and sides against `rho g H W` and `rho g H^2 / 2`). Viscous stresses are not in it.
//!
//! ```toml
//! [[probes]]
//! name = "p_mid"
//! quantity = "pressure"
//! at = [1.0, 0.5]
//!
//! [[probes]]
//! name = "profile"
//! quantity = "velocity"
//! from = [0.25, 0.0]
//! to = [0.25, 1.0]
//! points = 11
//!
//! [[probes]]
//! name = "surface"
//! quantity = "elevation"
//! from = [1.0, 0.0]
//! to = [1.0, 1.2]
//! ```

use super::components::{optional_components, vector, AXES};
use super::{Panel, SceneError};
use serde::Deserialize;
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::{Domain, Particles, Simulation, Vector};

/// What a probe measures.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    Pressure,
    Velocity,
    /// The free surface's height along a gauge.
    Elevation,
    /// The pressure force on a wall body.
    Force,
}

/// One `[[probes]]` entry: a point (`at`), or a segment (`from`, `to`) for a line probe
/// (`points`) or an elevation gauge.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ProbeSpec {
    /// Column name in `probes.csv` (see the module docs for the suffixes).
    pub name: String,
    pub quantity: Quantity,
    /// A point probe's place, in the scene's units.
    #[serde(default, deserialize_with = "optional_components")]
    pub at: Option<Vec<f64>>,
    /// A line probe's or a gauge's ends.
    #[serde(default, deserialize_with = "optional_components")]
    pub from: Option<Vec<f64>>,
    #[serde(default, deserialize_with = "optional_components")]
    pub to: Option<Vec<f64>>,
    /// A line probe's number of points (at least 2).
    #[serde(default)]
    pub points: Option<usize>,
    /// A wall-force probe's wall body (its `name`).
    #[serde(default)]
    pub body: Option<String>,
}

/// A wall body's particles: its name and its range of particle indices.
pub type WallBody = (String, std::ops::Range<usize>);

/// The Shepard interpolant at `x` of `value(j)` over the fluid particles, or NaN where none
/// is within `kernel`'s support.
pub fn shepard<const D: usize>(
    p: &Particles<D>,
    domain: &Domain<D>,
    kernel: &impl SmoothingKernel,
    x: Vector<D>,
    value: impl Fn(usize) -> f64,
) -> f64 {
    let (num, den) = sums(p, domain, kernel, x, value);
    if den > 0.0 {
        num / den
    } else {
        f64::NAN
    }
}

/// `(sum_j value_j W_j V_j, sum_j W_j V_j)` over the fluid particles near `x`.
fn sums<const D: usize>(
    p: &Particles<D>,
    domain: &Domain<D>,
    kernel: &impl SmoothingKernel,
    x: Vector<D>,
    value: impl Fn(usize) -> f64,
) -> (f64, f64) {
    let (mut num, mut den) = (0.0, 0.0);
    for j in p.fluid() {
        let w = kernel.w(domain.delta(&x, &p.x[j]).norm_squared());
        if w > 0.0 {
            let v = p.volume(j);
            num += value(j) * w * v;
            den += w * v;
        }
    }
    (num, den)
}

/// Where a probe measures.
#[derive(Clone, Debug, PartialEq)]
enum Place<const D: usize> {
    Point(Vector<D>),
    Line(Vec<Vector<D>>),
    Gauge(Vector<D>, Vector<D>),
    /// The wall particles (indices into the particles) of a wall-force probe's body.
    Body(std::ops::Range<usize>),
}

/// One checked probe.
#[derive(Clone, Debug, PartialEq)]
pub struct Probe<const D: usize = 2> {
    pub spec: ProbeSpec,
    place: Place<D>,
}

impl<const D: usize> Probe<D> {
    /// Its columns of `probes.csv`: `NAME` (with `_k` per point of a line, and `_u`, `_v`
    /// (`_w`) for velocity, `_x`, `_y` (`_z`) for a force).
    fn columns(&self) -> Vec<String> {
        let bases = match &self.place {
            Place::Line(xs) => (0..xs.len())
                .map(|i| format!("{}_{i}", self.spec.name))
                .collect(),
            _ => vec![self.spec.name.clone()],
        };
        match self.spec.quantity {
            Quantity::Velocity => bases
                .into_iter()
                .flat_map(|b| ["u", "v", "w"][..D].iter().map(move |c| format!("{b}_{c}")))
                .collect(),
            Quantity::Force => bases
                .into_iter()
                .flat_map(|b| AXES[..D].iter().map(move |c| format!("{b}_{c}")))
                .collect(),
            _ => bases,
        }
    }
}

/// A scene's probes, checked.
#[derive(Clone, Debug, Default)]
pub struct Probes<const D: usize = 2> {
    pub probes: Vec<Probe<D>>,
    /// The scene's particle spacing (a gauge scans at a quarter of it).
    spacing: f64,
}

impl<const D: usize> Probes<D> {
    /// Checks names (unique, non-empty), shapes (a point, or a segment) and places (finite,
    /// inside `domain`); a wall-force probe's body must be one of `walls`.
    pub fn new(
        specs: &[ProbeSpec],
        domain: &Domain<D>,
        spacing: f64,
        walls: &[WallBody],
    ) -> Result<Probes<D>, SceneError> {
        let mut probes = Vec::with_capacity(specs.len());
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
            let inside = |field: &str, p: &Vec<f64>| {
                let x = vector::<D>(&key(field), p)?;
                let ok = (0..D)
                    .all(|a| x[a].is_finite() && x[a] >= domain.min[a] && x[a] <= domain.max[a]);
                if ok {
                    Ok(x)
                } else {
                    let sides: Vec<String> = (0..D)
                        .map(|a| format!("[{}, {}]", domain.min[a], domain.max[a]))
                        .collect();
                    Err(SceneError::new(
                        key(field),
                        format!(
                            "the probe `{}`'s `{field}` {p:?} is outside the domain {}",
                            s.name,
                            sides.join(" x ")
                        ),
                    ))
                }
            };
            if s.body.is_some() != (s.quantity == Quantity::Force) {
                return Err(SceneError::new(
                    key(if s.body.is_some() { "body" } else { "quantity" }),
                    "a wall-force probe (`quantity = \"force\"`) names its wall `body`, and only it does",
                ));
            }
            let place = match (&s.at, &s.from, &s.to, s.quantity) {
                (None, None, None, Quantity::Force) => {
                    let name = s.body.as_deref().unwrap_or_default();
                    let range = walls
                        .iter()
                        .find(|(n, _)| n == name)
                        .map(|(_, r)| r.clone())
                        .ok_or_else(|| {
                            let known: Vec<&str> = walls.iter().map(|(n, _)| n.as_str()).collect();
                            SceneError::new(
                                key("body"),
                                format!(
                                    "no wall body `{name}` (the scene's wall bodies: {})",
                                    if known.is_empty() { "none".to_string() } else { known.join(", ") }
                                ),
                            )
                        })?;
                    Place::Body(range)
                }
                (_, _, _, Quantity::Force) => {
                    return Err(SceneError::new(
                        key("at"),
                        "a wall-force probe is a body: no `at`, `from` or `to`",
                    ))
                }
                (Some(at), None, None, Quantity::Pressure | Quantity::Velocity) => {
                    if s.points.is_some() {
                        return Err(SceneError::new(
                            key("points"),
                            "`points` belongs to a line probe (`from`, `to`)",
                        ));
                    }
                    Place::Point(inside("at", at)?)
                }
                (None, Some(a), Some(b), q) => {
                    let (a, b) = (inside("from", a)?, inside("to", b)?);
                    if a == b {
                        return Err(SceneError::new(key("to"), "`to` must differ from `from`"));
                    }
                    match q {
                        Quantity::Elevation => {
                            if s.points.is_some() {
                                return Err(SceneError::new(
                                    key("points"),
                                    "an elevation gauge scans its whole segment: no `points`",
                                ));
                            }
                            Place::Gauge(a, b)
                        }
                        _ => {
                            let n = s.points.unwrap_or(20);
                            if n < 2 {
                                return Err(SceneError::new(
                                    key("points"),
                                    "a line probe needs at least 2 points",
                                ));
                            }
                            let line = (0..n)
                                .map(|i| a + (b - a) * (i as f64 / (n - 1) as f64))
                                .collect();
                            Place::Line(line)
                        }
                    }
                }
                (_, _, _, Quantity::Elevation) => {
                    return Err(SceneError::new(
                        key("quantity"),
                        "an elevation gauge is a segment: give `from` (below) and `to` (above), not `at`",
                    ))
                }
                _ => {
                    return Err(SceneError::new(
                        key("at"),
                        "a probe is a point (`at`) or a line (`from` and `to`), not both or neither",
                    ))
                }
            };
            probes.push(Probe {
                spec: s.clone(),
                place,
            });
        }
        Ok(Probes { probes, spacing })
    }

    pub fn is_empty(&self) -> bool {
        self.probes.is_empty()
    }

    /// The columns of `probes.csv` after `t`.
    pub fn names(&self) -> Vec<String> {
        self.probes.iter().flat_map(Probe::columns).collect()
    }

    /// One panel of `probes.png` per point probe and gauge column (line probes, which are
    /// profiles, are in `probes.csv` only), against `t`.
    pub fn panels(&self) -> Vec<Panel> {
        self.probes
            .iter()
            .filter(|p| !matches!(p.place, Place::Line(_)))
            .flat_map(Probe::columns)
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
    pub fn values(&self, sim: &Simulation<D>) -> Vec<f64> {
        let (p, d, k) = (&sim.particles, &sim.domain, sim.kernel());
        let mut out = Vec::new();
        let read = |out: &mut Vec<f64>, x: Vector<D>, q: Quantity| match q {
            Quantity::Velocity => {
                for c in 0..D {
                    out.push(shepard(p, d, k, x, |j| p.u[j][c]));
                }
            }
            _ => out.push(shepard(p, d, k, x, |j| p.p[j])),
        };
        for probe in &self.probes {
            match &probe.place {
                Place::Point(x) => read(&mut out, *x, probe.spec.quantity),
                Place::Line(xs) => xs
                    .iter()
                    .for_each(|x| read(&mut out, *x, probe.spec.quantity)),
                Place::Gauge(a, b) => out.push(self.elevation(p, d, k, *a, *b)),
                Place::Body(walls) => {
                    let f = wall_force(sim, walls.clone());
                    out.extend(f.iter());
                }
            }
        }
        out
    }

    /// The gauge reading from `a` to `b` (see the module docs).
    fn elevation(
        &self,
        p: &Particles<D>,
        d: &Domain<D>,
        k: &impl SmoothingKernel,
        a: Vector<D>,
        b: Vector<D>,
    ) -> f64 {
        let length = (b - a).norm();
        let step = 0.25 * self.spacing;
        let n = (length / step).ceil().max(1.0) as usize;
        let fraction = |s: f64| sums(p, d, k, a + (b - a) * (s / length), |_| 0.0).1;
        let mut crossing = 0.0;
        let mut prev = (0.0, fraction(0.0));
        for i in 1..=n {
            let s = (i as f64 * step).min(length);
            let f = fraction(s);
            if prev.1 >= 0.5 && f < 0.5 {
                crossing = prev.0 + (prev.1 - 0.5) / (prev.1 - f) * (s - prev.0);
            }
            prev = (s, f);
        }
        if prev.1 >= 0.5 {
            crossing = length;
        }
        a[D - 1] + (b[D - 1] - a[D - 1]) * crossing / length
    }
}

/// The pressure force of the fluid on the wall particles `walls` (see the module docs).
fn wall_force<const D: usize>(sim: &Simulation<D>, walls: std::ops::Range<usize>) -> Vector<D> {
    let (p, d, k) = (&sim.particles, &sim.domain, sim.kernel());
    let mut force = Vector::<D>::zeros();
    for i in p.fluid().take(sim.pairs.n_rows()) {
        for &j in sim.pairs.row(i) {
            let j = j as usize;
            if walls.contains(&j) {
                let dx = d.delta(&p.x[i], &p.x[j]);
                let (_, f) = k.w_f(dx.norm_squared());
                force += dx * (f * p.volume(i) * p.volume(j) * (p.p[i] + p.p[j]));
            }
        }
    }
    force
}
