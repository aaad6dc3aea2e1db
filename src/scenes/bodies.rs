//! Every scene's `[geometry]`: a case built from bodies (`type = "bodies"` may be stated).
//!
//! Every body is a [`Shape`] cut out of one lattice, the points `x_ij = ((i + 1/2) dx,
//! (j + 1/2) dx)` (and `(k + 1/2) dx` along z in 3D) with `dx = reference_length /
//! resolution`, so that a rectangle whose sides
//! lie on multiples of `dx` holds a whole number of particles and two bodies touching along
//! such a side fit together without a gap.
//!
//! - A **fluid** body takes the lattice points inside its shape (`d(x) < 0`, `d` the shape's
//!   signed distance). Its particles start with the velocity and pressure its expressions give
//!   (of `x`, `y` (and `z` in 3D), the geometry's `constants`, and `rho0`, `c0`, `g` =
//!   |gravity| and `dx`); the density then follows from the scheme's equation of state, and
//!   every mass is `rho0 dx^d`, or `rho dx^d` with `mass = "density"` (every volume then
//!   starts at `dx^d`, as a periodic box with a pressure field wants).
//! - A **wall** body takes `layers` rows of lattice points (default: enough to cover the
//!   kernel's support, as for the built-in tanks) inside its shape's boundary
//!   (`-layers dx <= d(x) < 0`), or outside it with `side = "outside"` (`0 < d(x) <=
//!   layers dx`, so the shape is the container). Outside a rectangle (or box) the depth is
//!   measured in the max norm, so a container's corners are filled. `open = ["top"]` leaves out the
//!   layers beyond a side of the shape's bounding box. Wall particles start with
//!   `rho = rho0`, at rest unless the body has a `velocity`: expressions of `x`, `y` and `t`
//!   that make it a moving wall (see `sph_runtime::wall_motion`; a translation, a rotation
//!   `["-W*(y - yc)", "W*(x - xc)"]`, an oscillation `["A*w*cos(w*t)", "0"]`). With
//!   `sliding = true` only the surface moves: the particles keep their places and the wall
//!   model sees the velocity (a cavity's lid).
//!
//! Where a fluid point is also a wall point the wall wins; where two fluid bodies overlap the
//! earlier one keeps the point. Both are reported as warnings naming the body and the count.
//! A fluid body left with no particle and a body outside the stated domain are errors.

use super::components::{vector, AXES};
use super::shapes::Shape;
use super::size_limit;
use super::spec::{
    BodiesGeometry, BodySpec, BoxSide, MassRule, Role, SceneSpec, Slip, WallModelName, WallSide,
};
use super::{Layout, SceneError, SceneMeasure};
use crate::expr::Expr;
use crate::reference::PaperWcsph;
use sph_runtime::wall_motion::{path_acceleration, MovingGroup, WallMotion};
use sph_runtime::{Domain, Particle, Particles, Simulation, Vector};
use std::collections::{BTreeMap, HashSet};
use std::sync::Arc;

/// One body as built: its name, role and number of particles.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyCount {
    pub name: String,
    pub role: Role,
    pub particles: usize,
    /// A moving wall's velocity, `[u, v]` (`[u, v, w]`) as written.
    pub velocity: Option<Vec<String>>,
    /// The wall's surface slides at `velocity`, its particles fixed.
    pub sliding: bool,
}

/// What [`build`] makes: the layout, each body's count, and the warnings about overlaps.
pub struct Built<const D: usize> {
    pub layout: Layout<D>,
    /// Per wall particle: free-slip (empty when every wall is no-slip).
    pub free_slip: Vec<bool>,
    /// Each wall body's name and particle indices (for wall-force probes).
    pub wall_bodies: Vec<super::probes::WallBody>,
    /// Per fluid particle: its density was read from a frame and is kept as it is (the
    /// others take the scheme's density of their pressure).
    pub density_given: Vec<bool>,
    /// Per fluid particle: its mass is `rho dx^d` with the density the scheme gives its
    /// pressure (`mass = "density"`), set once that density is known.
    pub mass_from_density: Vec<bool>,
    /// The wall bodies that move, by their range in the wall block.
    pub moving: Vec<MovingGroup<D>>,
    pub counts: Vec<BodyCount>,
    pub warnings: Vec<SceneError>,
}

/// Builds the bodies (their scene measures nothing of its own: see [`NoMeasure`]).
pub fn build<const D: usize>(
    spec: &SceneSpec,
    g: &BodiesGeometry,
    dx: f64,
    params: &PaperWcsph,
) -> Result<Built<D>, SceneError> {
    let constants = constants(spec, g, dx)?;
    let mut warnings = Vec::new();
    let mut walls: Vec<(usize, Vec<[i64; D]>)> = Vec::new();
    let mut fluids: Vec<(usize, Vec<[i64; D]>)> = Vec::new();
    let fluid_files = g.particles.iter().any(|f| f.role == Role::Fluid);
    if !fluid_files && !g.bodies.iter().any(|b| b.role == Role::Fluid) {
        return Err(SceneError::new(
            "geometry.bodies",
            "no body has role = \"fluid\"",
        ));
    }
    // A body is named in reports, in `sph plan` and by wall-force probes: two of one name
    // would make the name mean either.
    let names = (g.bodies.iter().map(|b| &b.name).enumerate())
        .map(|(k, n)| (format!("geometry.bodies.{k}.name"), n))
        .chain(
            (g.particles.iter().map(|f| &f.name).enumerate())
                .map(|(k, n)| (format!("geometry.particles.{k}.name"), n)),
        );
    let mut seen = HashSet::new();
    for (key, name) in names {
        if name.trim().is_empty() {
            return Err(SceneError::new(key, "a body needs a name"));
        }
        if !seen.insert(name.as_str()) {
            return Err(SceneError::new(
                key,
                format!("another body is already called `{name}`"),
            ));
        }
    }
    // The size, from the shapes, before any lattice is filled.
    let mut estimate = 0.0;
    for (k, body) in g.bodies.iter().enumerate() {
        body.shape.check(&format!("geometry.bodies.{k}.shape"), D)?;
        for side in &body.open {
            box_side::<D>(*side, &format!("geometry.bodies.{k}.open"))?;
        }
        let layers = body
            .layers
            .unwrap_or_else(|| super::wall_layers(params, dx));
        estimate += size_limit::body_estimate(body, dx, layers, D);
    }
    size_limit::check(estimate, dx, spec.run.max_particles, D)?;
    // Then what filling them would scan (a box far larger than its particles).
    for (k, body) in g.bodies.iter().enumerate() {
        let pad = match body.role {
            Role::Fluid => 0.0,
            Role::Wall => {
                body.layers
                    .unwrap_or_else(|| super::wall_layers(params, dx)) as f64
                    * dx
            }
        };
        let key = format!("geometry.bodies.{k}.shape");
        size_limit::check_scan::<D>(&body.shape, &key, dx, pad, spec.run.max_particles)?;
    }
    for (k, body) in g.bodies.iter().enumerate() {
        let key = format!("geometry.bodies.{k}");
        let points = match body.role {
            Role::Fluid => {
                let wall_only = [
                    ("layers", body.layers.is_some()),
                    ("open", !body.open.is_empty()),
                    ("side", body.side != WallSide::Inside),
                    ("slip", body.slip != Slip::NoSlip),
                    ("sliding", body.sliding),
                ];
                if let Some((field, _)) = wall_only.iter().find(|(_, given)| *given) {
                    return Err(SceneError::new(
                        format!("{key}.{field}"),
                        "only a wall body takes this",
                    ));
                }
                lattice_points::<D>(&body.shape, dx, 0.0, |d| d < 0.0)
            }
            Role::Wall => {
                if body.pressure.is_some() {
                    return Err(SceneError::new(
                        format!("{key}.pressure"),
                        "a wall's pressure comes from the wall model, not from the scene",
                    ));
                }
                if body.mass != MassRule::Rho0 {
                    return Err(SceneError::new(
                        format!("{key}.mass"),
                        "only a fluid body takes this (wall particles have m = rho0 dx^d)",
                    ));
                }
                let layers = body
                    .layers
                    .unwrap_or_else(|| super::wall_layers(params, dx));
                if layers == 0 {
                    return Err(SceneError::new(
                        format!("{key}.layers"),
                        "must be at least 1",
                    ));
                }
                wall_points::<D>(body, dx, layers as f64 * dx)
            }
        };
        if points.is_empty() {
            return Err(SceneError::new(
                format!("{key}.shape"),
                format!(
                    "the body `{}` holds no lattice point at dx = {dx}: it is thinner than a particle spacing",
                    body.name
                ),
            ));
        }
        match body.role {
            Role::Fluid => fluids.push((k, points)),
            Role::Wall => walls.push((k, points)),
        }
    }

    // The walls win overlaps; an earlier fluid body wins over a later one.
    let mut taken: HashSet<[i64; D]> = walls.iter().flat_map(|(_, p)| p.iter().copied()).collect();
    let mut fluid = Vec::new();
    let mut mass_from_density = Vec::new();
    let mut counts: Vec<(usize, usize)> = walls.iter().map(|(k, p)| (*k, p.len())).collect();
    for (k, points) in &fluids {
        let body = &g.bodies[*k];
        let key = format!("geometry.bodies.{k}");
        let kept: Vec<[i64; D]> = points
            .iter()
            .copied()
            .filter(|p| !taken.contains(p))
            .collect();
        if kept.is_empty() {
            return Err(SceneError::new(
                format!("{key}.shape"),
                format!(
                    "every particle of the fluid body `{}` lies in a wall or an earlier fluid body",
                    body.name
                ),
            ));
        }
        if kept.len() < points.len() {
            warnings.push(SceneError::new(
                format!("{key}.shape"),
                format!(
                    "{} of the {} particles of the fluid body `{}` lie in a wall or an earlier fluid body and were removed",
                    points.len() - kept.len(),
                    points.len(),
                    body.name
                ),
            ));
        }
        taken.extend(kept.iter().copied());
        counts.push((*k, kept.len()));
        fluid.extend(fluid_particles(body, &key, &kept, dx, params, &constants)?);
        mass_from_density.resize(fluid.len(), body.mass == MassRule::Density);
    }
    let mut free_slip: Vec<bool> = walls
        .iter()
        .flat_map(|(k, p)| std::iter::repeat_n(g.bodies[*k].slip == Slip::FreeSlip, p.len()))
        .collect();
    if !free_slip.iter().any(|&f| f) {
        free_slip.clear();
    } else if spec
        .walls
        .as_ref()
        .is_some_and(|w| w.model == WallModelName::Dbc)
    {
        let k = walls
            .iter()
            .find(|(k, _)| g.bodies[*k].slip == Slip::FreeSlip)
            .map_or(0, |w| w.0);
        return Err(SceneError::new(
            format!("geometry.bodies.{k}.slip"),
            "free slip is a choice of Adami's wall model (`[walls] model = \"adami\"`); DBC walls have no ghost velocity to set",
        ));
    }
    let mut moving = Vec::new();
    let mut first = 0;
    for (k, points) in &walls {
        let body = &g.bodies[*k];
        let range = first..first + points.len();
        first = range.end;
        if let Some(velocity) = &body.velocity {
            let key = format!("geometry.bodies.{k}");
            let motion = VectorExpr::<D>::parse(velocity, &format!("{key}.velocity"), &constants)?;
            for &ij in points {
                let x = at(ij, dx);
                let u = motion.velocity(&x, 0.0);
                if !u.iter().all(|c| c.is_finite()) {
                    return Err(SceneError::new(
                        format!("{key}.velocity"),
                        format!(
                            "the wall `{}`'s velocity is not finite at {} at t = 0",
                            body.name,
                            point(&x)
                        ),
                    ));
                }
            }
            let motion = Arc::new(motion);
            moving.push(if body.sliding {
                MovingGroup::sliding(range, motion)
            } else {
                MovingGroup::moving(range, motion)
            });
        } else if body.sliding {
            return Err(SceneError::new(
                format!("geometry.bodies.{k}.sliding"),
                format!(
                    "the wall `{}` slides but has no `velocity` to slide at",
                    body.name
                ),
            ));
        }
    }
    let m = params.rho0 * dx.powi(D as i32);
    let wall: Vec<Particle<D>> = walls
        .iter()
        .flat_map(|(_, p)| p.iter())
        .map(|&ij| Particle {
            x: at(ij, dx),
            u: Vector::<D>::zeros(),
            rho: params.rho0,
            p: 0.0,
            m,
        })
        .collect();
    let mut wall = wall;
    let mut file_counts = Vec::new();
    let mut density_given = Vec::new();
    for (k, file) in g.particles.iter().enumerate() {
        let key = format!("geometry.particles.{k}");
        let read = super::particle_files::read::<D>(spec, file, &key, params, dx)?;
        file_counts.push(BodyCount {
            name: file.name.clone(),
            role: file.role,
            particles: read.len(),
            velocity: None,
            sliding: false,
        });
        match file.role {
            Role::Fluid => {
                density_given.resize(fluid.len(), false);
                density_given.resize(
                    fluid.len() + read.len(),
                    super::particle_files::keeps_density(file),
                );
                fluid.extend(read);
            }
            Role::Wall => wall.extend(read),
        }
    }
    mass_from_density.resize(fluid.len(), false);
    let domain = domain(g, &fluid, &wall, dx)?;
    let support = sph_runtime::kernel::SmoothingKernel::support(&params.kernel);
    size_limit::check_grid(&domain, support, spec.run.max_particles)?;
    let mut wall_bodies = Vec::new();
    let mut next = fluid.len();
    for (k, points) in &walls {
        wall_bodies.push((g.bodies[*k].name.clone(), next..next + points.len()));
        next += points.len();
    }
    for c in file_counts.iter().filter(|c| c.role == Role::Wall) {
        wall_bodies.push((c.name.clone(), next..next + c.particles));
        next += c.particles;
    }
    let particles = Particles::new(&fluid, &wall);
    counts.sort_unstable();
    let mut counts: Vec<BodyCount> = counts
        .into_iter()
        .map(|(k, particles)| BodyCount {
            name: g.bodies[k].name.clone(),
            role: g.bodies[k].role,
            particles,
            velocity: match g.bodies[k].role {
                Role::Wall => g.bodies[k].velocity.clone(),
                Role::Fluid => None,
            },
            sliding: g.bodies[k].sliding,
        })
        .collect();
    counts.extend(file_counts);
    Ok(Built {
        layout: Layout { particles, domain },
        free_slip,
        wall_bodies,
        density_given,
        mass_from_density,
        moving,
        counts,
        warnings,
    })
}

/// The box a monitor keeps fluid in: the domain with its open sides pushed to infinity.
/// Without a stated domain, nothing bounds the fluid (a free drop).
pub fn monitor_box<const D: usize>(
    g: &BodiesGeometry,
    domain: &Domain<D>,
) -> (Vector<D>, Vector<D>) {
    if g.domain.is_none() {
        return (
            Vector::<D>::repeat(f64::NEG_INFINITY),
            Vector::<D>::repeat(f64::INFINITY),
        );
    }
    let (mut lo, mut hi) = (domain.min, domain.max);
    for side in g.domain.iter().flat_map(|d| d.open.iter()) {
        // Checked with the domain (`box_side`).
        match side.axis(D) {
            Some((a, false)) => lo[a] = f64::NEG_INFINITY,
            Some((a, true)) => hi[a] = f64::INFINITY,
            None => {}
        }
    }
    (lo, hi)
}

/// The axis and end of `side` in `D` dimensions, or an error at `key` for `front`/`back` in
/// 2D.
fn box_side<const D: usize>(side: BoxSide, key: &str) -> Result<(usize, bool), SceneError> {
    side.axis(D).ok_or_else(|| {
        SceneError::new(
            key,
            format!(
                "`{}` is a side along y, which only a 3D box has; a 2D box has left, right, bottom and top",
                format!("{side:?}").to_lowercase()
            ),
        )
    })
}

/// `(x, y)` or `(x, y, z)`, for messages.
pub(crate) fn point<const D: usize>(x: &Vector<D>) -> String {
    let c: Vec<String> = x.iter().map(|c| c.to_string()).collect();
    format!("({})", c.join(", "))
}

/// The constants a scene's expressions may use: a geometry of bodies' own, and `rho0`, `c0`,
/// `g` and `dx`.
pub fn scene_constants(spec: &SceneSpec, dx: f64) -> Result<BTreeMap<String, f64>, SceneError> {
    constants(spec, &spec.geometry, dx)
}

/// The expressions' constants: the scene's, and `rho0`, `c0`, `g`, `dx`.
fn constants(
    spec: &SceneSpec,
    g: &BodiesGeometry,
    dx: f64,
) -> Result<BTreeMap<String, f64>, SceneError> {
    let gravity = spec.fluid.gravity.clone().unwrap_or_default();
    let builtin = [
        ("rho0", spec.fluid.rho0),
        ("c0", spec.fluid.c0),
        ("g", gravity.iter().map(|c| c * c).sum::<f64>().sqrt()),
        ("dx", dx),
    ];
    let mut out: BTreeMap<String, f64> = builtin.iter().map(|(k, v)| (k.to_string(), *v)).collect();
    for (name, value) in &g.constants {
        let key = format!("geometry.constants.{name}");
        let reserved =
            ["x", "y", "z", "t", "pi"].contains(&name.as_str()) || out.contains_key(name);
        if reserved {
            return Err(SceneError::new(
                key,
                format!("`{name}` is already a variable or a built-in constant (x, y, z, t, pi, rho0, c0, g, dx)"),
            ));
        }
        let is_name = name
            .chars()
            .next()
            .is_some_and(|c| c.is_alphabetic() || c == '_')
            && name.chars().all(|c| c.is_alphanumeric() || c == '_');
        if !is_name {
            return Err(SceneError::new(
                key,
                "a constant's name is letters, digits and `_`",
            ));
        }
        if !value.is_finite() {
            return Err(SceneError::new(key, "must be a finite number"));
        }
        out.insert(name.clone(), *value);
    }
    Ok(out)
}

/// The lattice point of index `ij`.
fn at<const D: usize>(ij: [i64; D], dx: f64) -> Vector<D> {
    Vector::<D>::from_fn(|k, _| (ij[k] as f64 + 0.5) * dx)
}

/// The lattice points within `pad` of `shape`'s bounds for which `keep(distance)` holds, the
/// first axis fastest.
fn lattice_points<const D: usize>(
    shape: &Shape,
    dx: f64,
    pad: f64,
    keep: impl Fn(f64) -> bool,
) -> Vec<[i64; D]> {
    let (lo, hi) = shape.bounds::<D>();
    let first: [i64; D] = std::array::from_fn(|k| ((lo[k] - pad) / dx - 1.0).floor() as i64);
    let last: [i64; D] = std::array::from_fn(|k| ((hi[k] + pad) / dx).ceil() as i64);
    let mut out = Vec::new();
    let mut ij = first;
    loop {
        if keep(shape.distance(&at(ij, dx))) {
            out.push(ij);
        }
        // The next index, the first axis fastest.
        let mut k = 0;
        loop {
            if k == D {
                return out;
            }
            if ij[k] < last[k] {
                ij[k] += 1;
                break;
            }
            ij[k] = first[k];
            k += 1;
        }
    }
}

/// A wall body's layers of depth `depth`.
fn wall_points<const D: usize>(body: &BodySpec, dx: f64, depth: f64) -> Vec<[i64; D]> {
    let points = match (body.side, &body.shape) {
        (WallSide::Inside, s) => lattice_points::<D>(s, dx, 0.0, |d| d < 0.0 && d >= -depth),
        (WallSide::Outside, Shape::Rectangle { min, max }) => {
            // Max-norm depth, so the container's corners (and edges) are filled.
            let shape = Shape::Rectangle {
                min: min.iter().map(|c| c - depth).collect(),
                max: max.iter().map(|c| c + depth).collect(),
            };
            lattice_points::<D>(&shape, dx, 0.0, |d| d < 0.0)
                .into_iter()
                .filter(|&ij| body.shape.distance(&at(ij, dx)) > 0.0)
                .collect()
        }
        (WallSide::Outside, s) => lattice_points::<D>(s, dx, depth, |d| d > 0.0 && d <= depth),
    };
    let (lo, hi) = body.shape.bounds::<D>();
    // The sides were checked against the dimension with the shapes.
    let open: Vec<(usize, bool)> = body.open.iter().filter_map(|s| s.axis(D)).collect();
    points
        .into_iter()
        .filter(|&ij| {
            let x = at(ij, dx);
            open.iter().all(
                |&(a, upper)| {
                    if upper {
                        x[a] <= hi[a]
                    } else {
                        x[a] >= lo[a]
                    }
                },
            )
        })
        .collect()
}

/// The variables of a scene's expressions of position in `D` dimensions.
fn position_names<const D: usize>() -> &'static [&'static str] {
    &AXES[..D]
}

/// The particles of a fluid body at the lattice points `points`, with its initial fields.
fn fluid_particles<const D: usize>(
    body: &BodySpec,
    key: &str,
    points: &[[i64; D]],
    dx: f64,
    params: &PaperWcsph,
    constants: &BTreeMap<String, f64>,
) -> Result<Vec<Particle<D>>, SceneError> {
    let parse = |field: String, text: &str| {
        Expr::parse(text, position_names::<D>(), constants)
            .map_err(|e| SceneError::new(field, e.message).at_offset(e.offset))
    };
    let velocity = match &body.velocity {
        Some(texts) => super::components::array::<D, String>(&format!("{key}.velocity"), texts)?,
        None => std::array::from_fn(|_| "0".to_string()),
    };
    let ue: Vec<Expr> = (0..D)
        .map(|k| parse(format!("{key}.velocity.{k}"), &velocity[k]))
        .collect::<Result<_, _>>()?;
    let pe = parse(
        format!("{key}.pressure"),
        body.pressure.as_deref().unwrap_or("0"),
    )?;
    let m = params.rho0 * dx.powi(D as i32);
    let mut out = Vec::with_capacity(points.len());
    for &ij in points {
        let x = at(ij, dx);
        let xs = x.as_slice();
        let (u, p) = (Vector::<D>::from_fn(|k, _| ue[k].eval(xs)), pe.eval(xs));
        if !(u.iter().all(|c| c.is_finite()) && p.is_finite()) {
            let field = if p.is_finite() {
                "velocity"
            } else {
                "pressure"
            };
            return Err(SceneError::new(
                format!("{key}.{field}"),
                format!(
                    "the fluid body `{}`'s initial {field} is not finite at {}",
                    body.name,
                    point(&x)
                ),
            ));
        }
        out.push(Particle {
            x,
            u,
            rho: params.density(p),
            p,
            m,
        });
    }
    Ok(out)
}

/// The domain the scene states, checked to hold every particle, or the particles' bounds.
fn domain<const D: usize>(
    g: &BodiesGeometry,
    fluid: &[Particle<D>],
    wall: &[Particle<D>],
    dx: f64,
) -> Result<Domain<D>, SceneError> {
    let all = || fluid.iter().chain(wall);
    let Some(d) = &g.domain else {
        let (lo, hi) = all().fold(
            (
                Vector::<D>::repeat(f64::INFINITY),
                Vector::<D>::repeat(f64::NEG_INFINITY),
            ),
            |(lo, hi), p| (lo.inf(&p.x), hi.sup(&p.x)),
        );
        let half = Vector::<D>::repeat(0.5 * dx);
        return Ok(Domain::new(lo - half, hi + half));
    };
    let (lo, hi) = (
        vector::<D>("geometry.domain.min", &d.min)?,
        vector::<D>("geometry.domain.max", &d.max)?,
    );
    let periodic: [bool; D] = match &d.periodic {
        Some(p) => super::components::array::<D, bool>("geometry.domain.periodic", p)?,
        None => [false; D],
    };
    for side in &d.open {
        box_side::<D>(*side, "geometry.domain.open")?;
    }
    if !(0..D).all(|a| lo[a].is_finite() && hi[a].is_finite() && lo[a] < hi[a]) {
        return Err(SceneError::new(
            "geometry.domain",
            format!(
                "`min` {:?} must be below `max` {:?} in every component",
                d.min, d.max
            ),
        ));
    }
    for a in (0..D).filter(|&a| periodic[a]) {
        // The lattice is at (i + 1/2) dx: a periodic image continues it only when both ends
        // of the axis lie on multiples of dx.
        let whole = |v: f64| ((v / dx) - (v / dx).round()).abs() < 1e-6;
        if !(whole(lo[a]) && whole(hi[a])) {
            return Err(SceneError::new(
                "geometry.domain.periodic",
                format!(
                    "periodic axis {a} runs from {} to {}: both must be multiples of dx = {dx}",
                    lo[a], hi[a]
                ),
            ));
        }
    }
    for (k, body) in g.bodies.iter().enumerate() {
        let (blo, bhi) = body.shape.bounds::<D>();
        let inside = (0..D).all(|a| blo[a] >= lo[a] - 1e-12 && bhi[a] <= hi[a] + 1e-12);
        if body.side == WallSide::Inside && !inside {
            return Err(SceneError::new(
                format!("geometry.bodies.{k}.shape"),
                format!(
                    "the body `{}` (bounds {:?} to {:?}) reaches outside the domain {:?} to {:?}",
                    body.name,
                    blo.as_slice(),
                    bhi.as_slice(),
                    d.min,
                    d.max
                ),
            ));
        }
    }
    let outside = |p: &&Particle<D>| (0..D).any(|a| p.x[a] < lo[a] || p.x[a] > hi[a]);
    let stray = (fluid.iter().find(outside).map(|p| (p, "fluid particle"))).or_else(|| {
        wall.iter()
            .find(outside)
            .map(|p| (p, "particle of a wall's layers"))
    });
    if let Some((p, what)) = stray {
        return Err(SceneError::new(
            "geometry.domain",
            format!(
                "a {what} at {} lies outside the domain {:?} to {:?}",
                point(&p.x),
                d.min,
                d.max
            ),
        ));
    }
    Ok(Domain::new(lo, hi).with_periodic(periodic))
}

/// A vector field `[fx, fy]` (`[fx, fy, fz]` in 3D) written as expressions of `x`, `y` (`z`)
/// and `t`: a moving wall's velocity (a [`WallMotion`]) or the scene's `fluid.force` (a
/// `ForceField`). Without position or `t` it is constant, and as a wall motion its
/// acceleration is exactly zero.
#[derive(Debug)]
pub struct VectorExpr<const D: usize> {
    c: Vec<Expr>,
}

impl<const D: usize> VectorExpr<D> {
    /// Parses `texts` (one per axis); an error names `key` (a wrong count) or `{key}.k` and
    /// the place in the text.
    pub fn parse(
        texts: &[String],
        key: &str,
        constants: &BTreeMap<String, f64>,
    ) -> Result<VectorExpr<D>, SceneError> {
        let texts = super::components::array::<D, String>(key, texts)?;
        let mut names = position_names::<D>().to_vec();
        names.push("t");
        let c = (0..D)
            .map(|k| {
                Expr::parse(&texts[k], &names, constants).map_err(|e| {
                    SceneError::new(format!("{key}.{k}"), e.message).at_offset(e.offset)
                })
            })
            .collect::<Result<_, _>>()?;
        Ok(VectorExpr { c })
    }

    /// The value at `x` at time `t`.
    pub fn at(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        let mut v = [0.0; 4];
        v[..D].copy_from_slice(x.as_slice());
        v[D] = t;
        Vector::<D>::from_fn(|k, _| self.c[k].eval(&v[..=D]))
    }

    /// True when no component reads the position or `t`.
    pub fn is_constant(&self) -> bool {
        (0..=D).all(|k| self.c.iter().all(|c| !c.reads(k)))
    }
}

impl<const D: usize> WallMotion<D> for VectorExpr<D> {
    fn velocity(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        self.at(x, t)
    }
    fn acceleration(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        if self.is_constant() {
            Vector::<D>::zeros()
        } else {
            path_acceleration(self, x, t)
        }
    }
}

impl<const D: usize> sph_runtime::force_field::ForceField<D> for VectorExpr<D> {
    fn force(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        self.at(x, t)
    }
}

/// A bodies scene measures nothing of its own; its probes do.
#[derive(Clone, Copy, Debug)]
pub struct NoMeasure;

impl<const D: usize> SceneMeasure<D> for NoMeasure {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn names(&self) -> Vec<String> {
        Vec::new()
    }
    fn values(&self, _sim: &Simulation<D>) -> Vec<f64> {
        Vec::new()
    }
}
