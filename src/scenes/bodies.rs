//! Every scene's `[geometry]`: a case built from bodies (`type = "bodies"` may be stated).
//!
//! Every body is a [`Shape`] cut out of one lattice, the points `x_ij = ((i + 1/2) dx,
//! (j + 1/2) dx)` with `dx = reference_length / resolution`, so that a rectangle whose sides
//! lie on multiples of `dx` holds a whole number of particles and two bodies touching along
//! such a side fit together without a gap.
//!
//! - A **fluid** body takes the lattice points inside its shape (`d(x) < 0`, `d` the shape's
//!   signed distance). Its particles start with the velocity and pressure its expressions give
//!   (of `x`, `y`, the geometry's `constants`, and `rho0`, `c0`, `g` = |gravity| and `dx`);
//!   the density then follows from the scheme's equation of state, and every mass is
//!   `rho0 dx^2`, or `rho dx^2` with `mass = "density"` (every volume then starts at `dx^2`,
//!   as a periodic box with a pressure field wants).
//! - A **wall** body takes `layers` rows of lattice points (default: enough to cover the
//!   kernel's support, as for the built-in tanks) inside its shape's boundary
//!   (`-layers dx <= d(x) < 0`), or outside it with `side = "outside"` (`0 < d(x) <=
//!   layers dx`, so the shape is the container). Outside a rectangle the depth is measured in
//!   the max norm, so a container's corners are filled. `open = ["top"]` leaves out the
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

use super::shapes::Shape;
use super::size_limit;
use super::spec::{
    BodiesGeometry, BodySpec, BoxSide, MassRule, Role, SceneSpec, Slip, WallModelName, WallSide,
};
use super::{Layout, SceneError, SceneMeasure};
use crate::expr::Expr;
use crate::reference::PaperWcsph;
use sph_runtime::wall_motion::{path_acceleration, MovingGroup, WallMotion};
use sph_runtime::{Domain, Particle, Particles, Simulation, Vector2};
use std::collections::{BTreeMap, HashSet};
use std::sync::Arc;

/// One body as built: its name, role and number of particles.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyCount {
    pub name: String,
    pub role: Role,
    pub particles: usize,
    /// A moving wall's velocity, `[u, v]` as written.
    pub velocity: Option<[String; 2]>,
    /// The wall's surface slides at `velocity`, its particles fixed.
    pub sliding: bool,
}

/// What [`build`] makes: the layout, each body's count, and the warnings about overlaps.
pub struct Built {
    pub layout: Layout,
    /// Per wall particle: free-slip (empty when every wall is no-slip).
    pub free_slip: Vec<bool>,
    /// Each wall body's name and particle indices (for wall-force probes).
    pub wall_bodies: Vec<super::probes::WallBody>,
    /// Per fluid particle: its density was read from a frame and is kept as it is (the
    /// others take the scheme's density of their pressure).
    pub density_given: Vec<bool>,
    /// Per fluid particle: its mass is `rho dx^2` with the density the scheme gives its
    /// pressure (`mass = "density"`), set once that density is known.
    pub mass_from_density: Vec<bool>,
    /// The wall bodies that move, by their range in the wall block.
    pub moving: Vec<MovingGroup<2>>,
    pub counts: Vec<BodyCount>,
    pub warnings: Vec<SceneError>,
}

/// Builds the bodies (their scene measures nothing of its own: see [`NoMeasure`]).
pub fn build(
    spec: &SceneSpec,
    g: &BodiesGeometry,
    dx: f64,
    params: &PaperWcsph,
) -> Result<Built, SceneError> {
    let constants = constants(spec, g, dx)?;
    let mut warnings = Vec::new();
    let mut walls: Vec<(usize, Vec<(i64, i64)>)> = Vec::new();
    let mut fluids: Vec<(usize, Vec<(i64, i64)>)> = Vec::new();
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
        body.shape.check(&format!("geometry.bodies.{k}.shape"))?;
        let layers = body
            .layers
            .unwrap_or_else(|| super::wall_layers(params, dx));
        estimate += size_limit::body_estimate(body, dx, layers);
    }
    size_limit::check(estimate, dx, spec.run.max_particles)?;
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
                lattice_points(&body.shape, dx, 0.0, |d| d < 0.0)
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
                        "only a fluid body takes this (wall particles have m = rho0 dx^2)",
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
                wall_points(body, dx, layers as f64 * dx)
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
    let mut taken: HashSet<(i64, i64)> =
        walls.iter().flat_map(|(_, p)| p.iter().copied()).collect();
    let mut fluid = Vec::new();
    let mut mass_from_density = Vec::new();
    let mut counts: Vec<(usize, usize)> = walls.iter().map(|(k, p)| (*k, p.len())).collect();
    for (k, points) in &fluids {
        let body = &g.bodies[*k];
        let key = format!("geometry.bodies.{k}");
        let kept: Vec<(i64, i64)> = points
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
            let motion = VectorExpr::parse(velocity, &format!("{key}.velocity"), &constants)?;
            for &ij in points {
                let x = at(ij, dx);
                let u = motion.velocity(&x, 0.0);
                if !(u.x.is_finite() && u.y.is_finite()) {
                    return Err(SceneError::new(
                        format!("{key}.velocity"),
                        format!(
                            "the wall `{}`'s velocity is not finite at ({}, {}) at t = 0",
                            body.name, x.x, x.y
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
    let m = params.rho0 * dx * dx;
    let wall: Vec<Particle<2>> = walls
        .iter()
        .flat_map(|(_, p)| p.iter())
        .map(|&ij| Particle {
            x: at(ij, dx),
            u: Vector2::zeros(),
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
        let read = super::particle_files::read(spec, file, &key, params, dx)?;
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
pub fn monitor_box(g: &BodiesGeometry, domain: &Domain<2>) -> (Vector2, Vector2) {
    if g.domain.is_none() {
        return (
            Vector2::repeat(f64::NEG_INFINITY),
            Vector2::repeat(f64::INFINITY),
        );
    }
    let (mut lo, mut hi) = (domain.min, domain.max);
    for side in g.domain.iter().flat_map(|d| d.open.iter()) {
        match side {
            BoxSide::Left => lo.x = f64::NEG_INFINITY,
            BoxSide::Right => hi.x = f64::INFINITY,
            BoxSide::Bottom => lo.y = f64::NEG_INFINITY,
            BoxSide::Top => hi.y = f64::INFINITY,
        }
    }
    (lo, hi)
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
    let gravity = spec.fluid.gravity.unwrap_or([0.0, 0.0]);
    let builtin = [
        ("rho0", spec.fluid.rho0),
        ("c0", spec.fluid.c0),
        ("g", gravity[0].hypot(gravity[1])),
        ("dx", dx),
    ];
    let mut out: BTreeMap<String, f64> = builtin.iter().map(|(k, v)| (k.to_string(), *v)).collect();
    for (name, value) in &g.constants {
        let key = format!("geometry.constants.{name}");
        let reserved = ["x", "y", "t", "pi"].contains(&name.as_str()) || out.contains_key(name);
        if reserved {
            return Err(SceneError::new(
                key,
                format!("`{name}` is already a variable or a built-in constant (x, y, t, pi, rho0, c0, g, dx)"),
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
fn at((i, j): (i64, i64), dx: f64) -> Vector2 {
    Vector2::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx)
}

/// The lattice points within `pad` of `shape`'s bounds for which `keep(distance)` holds.
fn lattice_points(shape: &Shape, dx: f64, pad: f64, keep: impl Fn(f64) -> bool) -> Vec<(i64, i64)> {
    let (lo, hi) = shape.bounds();
    let range =
        |a: f64, b: f64| ((a - pad) / dx - 1.0).floor() as i64..=((b + pad) / dx).ceil() as i64;
    let mut out = Vec::new();
    for j in range(lo.y, hi.y) {
        for i in range(lo.x, hi.x) {
            if keep(shape.distance(at((i, j), dx))) {
                out.push((i, j));
            }
        }
    }
    out
}

/// A wall body's layers of depth `depth`.
fn wall_points(body: &BodySpec, dx: f64, depth: f64) -> Vec<(i64, i64)> {
    let points = match (body.side, &body.shape) {
        (WallSide::Inside, s) => lattice_points(s, dx, 0.0, |d| d < 0.0 && d >= -depth),
        (WallSide::Outside, Shape::Rectangle { min, max }) => {
            // Max-norm depth, so the container's corners are filled.
            let (lo, hi) = (Vector2::new(min[0], min[1]), Vector2::new(max[0], max[1]));
            let shape = Shape::Rectangle {
                min: [lo.x - depth, lo.y - depth],
                max: [hi.x + depth, hi.y + depth],
            };
            lattice_points(&shape, dx, 0.0, |d| d < 0.0)
                .into_iter()
                .filter(|&ij| body.shape.distance(at(ij, dx)) > 0.0)
                .collect()
        }
        (WallSide::Outside, s) => lattice_points(s, dx, depth, |d| d > 0.0 && d <= depth),
    };
    let (lo, hi) = body.shape.bounds();
    points
        .into_iter()
        .filter(|&ij| {
            let x = at(ij, dx);
            body.open.iter().all(|side| match side {
                BoxSide::Left => x.x >= lo.x,
                BoxSide::Right => x.x <= hi.x,
                BoxSide::Bottom => x.y >= lo.y,
                BoxSide::Top => x.y <= hi.y,
            })
        })
        .collect()
}

/// The particles of a fluid body at the lattice points `points`, with its initial fields.
fn fluid_particles(
    body: &BodySpec,
    key: &str,
    points: &[(i64, i64)],
    dx: f64,
    params: &PaperWcsph,
    constants: &BTreeMap<String, f64>,
) -> Result<Vec<Particle<2>>, SceneError> {
    let parse = |field: String, text: &str| {
        Expr::parse(text, &["x", "y"], constants)
            .map_err(|e| SceneError::new(field, e.message).at_offset(e.offset))
    };
    let zero = || "0".to_string();
    let [u, v] = body.velocity.clone().unwrap_or_else(|| [zero(), zero()]);
    let ue = parse(format!("{key}.velocity.0"), &u)?;
    let ve = parse(format!("{key}.velocity.1"), &v)?;
    let pe = parse(
        format!("{key}.pressure"),
        body.pressure.as_deref().unwrap_or("0"),
    )?;
    let m = params.rho0 * dx * dx;
    let mut out = Vec::with_capacity(points.len());
    for &ij in points {
        let x = at(ij, dx);
        let xy = [x.x, x.y];
        let (u, p) = (Vector2::new(ue.eval(&xy), ve.eval(&xy)), pe.eval(&xy));
        if !(u.x.is_finite() && u.y.is_finite() && p.is_finite()) {
            let field = if p.is_finite() {
                "velocity"
            } else {
                "pressure"
            };
            return Err(SceneError::new(
                format!("{key}.{field}"),
                format!(
                    "the fluid body `{}`'s initial {field} is not finite at ({}, {})",
                    body.name, x.x, x.y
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
fn domain(
    g: &BodiesGeometry,
    fluid: &[Particle<2>],
    wall: &[Particle<2>],
    dx: f64,
) -> Result<Domain<2>, SceneError> {
    let all = || fluid.iter().chain(wall);
    let Some(d) = &g.domain else {
        let (lo, hi) = all().fold(
            (
                Vector2::repeat(f64::INFINITY),
                Vector2::repeat(f64::NEG_INFINITY),
            ),
            |(lo, hi), p| (lo.inf(&p.x), hi.sup(&p.x)),
        );
        let half = Vector2::repeat(0.5 * dx);
        return Ok(Domain::new(lo - half, hi + half));
    };
    let (lo, hi) = (
        Vector2::new(d.min[0], d.min[1]),
        Vector2::new(d.max[0], d.max[1]),
    );
    if !(0..2).all(|a| lo[a].is_finite() && hi[a].is_finite() && lo[a] < hi[a]) {
        return Err(SceneError::new(
            "geometry.domain",
            format!(
                "`min` {:?} must be below and left of `max` {:?}",
                d.min, d.max
            ),
        ));
    }
    for a in (0..2).filter(|&a| d.periodic[a]) {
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
        let (blo, bhi) = body.shape.bounds();
        let inside = (0..2).all(|a| blo[a] >= lo[a] - 1e-12 && bhi[a] <= hi[a] + 1e-12);
        if body.side == WallSide::Inside && !inside {
            return Err(SceneError::new(
                format!("geometry.bodies.{k}.shape"),
                format!(
                    "the body `{}` (bounds {:?} to {:?}) reaches outside the domain {:?} to {:?}",
                    body.name,
                    [blo.x, blo.y],
                    [bhi.x, bhi.y],
                    d.min,
                    d.max
                ),
            ));
        }
    }
    let outside = |p: &&Particle<2>| (0..2).any(|a| p.x[a] < lo[a] || p.x[a] > hi[a]);
    let stray = (fluid.iter().find(outside).map(|p| (p, "fluid particle"))).or_else(|| {
        wall.iter()
            .find(outside)
            .map(|p| (p, "particle of a wall's layers"))
    });
    if let Some((p, what)) = stray {
        return Err(SceneError::new(
            "geometry.domain",
            format!(
                "a {what} at ({}, {}) lies outside the domain {:?} to {:?}",
                p.x.x, p.x.y, d.min, d.max
            ),
        ));
    }
    Ok(Domain::new(lo, hi).with_periodic(d.periodic))
}

/// A vector field `[fx, fy]` written as two expressions of `x`, `y` and `t`: a moving wall's
/// velocity (a [`WallMotion`]) or the scene's `fluid.force` (a `ForceField`). Without `x`,
/// `y` or `t` it is constant, and as a wall motion its acceleration is exactly zero.
#[derive(Debug)]
pub struct VectorExpr {
    c: [Expr; 2],
}

impl VectorExpr {
    /// Parses `texts`; an error names `{key}.0` or `{key}.1` and the place in the text.
    pub fn parse(
        texts: &[String; 2],
        key: &str,
        constants: &BTreeMap<String, f64>,
    ) -> Result<VectorExpr, SceneError> {
        let parse = |k: usize| {
            Expr::parse(&texts[k], &["x", "y", "t"], constants)
                .map_err(|e| SceneError::new(format!("{key}.{k}"), e.message).at_offset(e.offset))
        };
        Ok(VectorExpr {
            c: [parse(0)?, parse(1)?],
        })
    }

    /// The value at `x` at time `t`.
    pub fn at(&self, x: &Vector2, t: f64) -> Vector2 {
        let v = [x.x, x.y, t];
        Vector2::new(self.c[0].eval(&v), self.c[1].eval(&v))
    }

    /// True when neither component reads `x`, `y` or `t`.
    pub fn is_constant(&self) -> bool {
        (0..3).all(|k| !self.c[0].reads(k) && !self.c[1].reads(k))
    }
}

impl WallMotion<2> for VectorExpr {
    fn velocity(&self, x: &Vector2, t: f64) -> Vector2 {
        self.at(x, t)
    }
    fn acceleration(&self, x: &Vector2, t: f64) -> Vector2 {
        if self.is_constant() {
            Vector2::zeros()
        } else {
            path_acceleration(self, x, t)
        }
    }
}

impl sph_runtime::force_field::ForceField<2> for VectorExpr {
    fn force(&self, x: &Vector2, t: f64) -> Vector2 {
        self.at(x, t)
    }
}

/// A bodies scene measures nothing of its own; its probes do.
#[derive(Clone, Copy, Debug)]
pub struct NoMeasure;

impl SceneMeasure for NoMeasure {
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn names(&self) -> Vec<String> {
        Vec::new()
    }
    fn values(&self, _sim: &Simulation<2>) -> Vec<f64> {
        Vec::new()
    }
}
