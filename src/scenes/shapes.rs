//! Shapes that bodies are cut from, in the scene's dimension:
//!
//! | `type` | 2D | 3D |
//! | --- | --- | --- |
//! | `rectangle` (or `box`) | `min`, `max` corners | the same, three components each |
//! | `circle` (or `sphere`) | `centre`, `radius` | the sphere |
//! | `ellipse` (or `ellipsoid`) | `centre`, `semi_axes` along the axes | the ellipsoid |
//! | `polygon` | `vertices`, a simple polygon | — (extrude it) |
//! | `cylinder` | — | the axis from `from` to `to` (end centres), `radius` |
//! | `extrusion` | — | a 2D `shape` in (x, y) swept over `z = [z0, z1]` |
//! | `union` | `shapes` | the same |
//! | `difference` | `shape` minus each of `minus` | the same |
//!
//! A shape is written in a scene as an inline table tagged by `type`:
//!
//! ```toml
//! shape = { type = "circle", centre = [0.5, 0.5], radius = 0.2 }
//! shape = { type = "difference", shape = { type = "rectangle", min = [-0.1, -0.1], max = [1.1, 1.0] },
//!           minus = [{ type = "rectangle", min = [0.0, 0.0], max = [1.0, 2.0] }] }
//! shape = { type = "extrusion", z = [0.0, 0.5],
//!           shape = { type = "polygon", vertices = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]] } }
//! ```
//!
//! Each shape has a signed distance `d(x)`: negative inside, positive outside, zero on the
//! boundary. It is exact for the box, the sphere, the polygon and the cylinder (the 2D box
//! distance in the cylinder's radial and axial coordinates `(rho - r, |t - L/2| - L/2)`); for
//! the ellipse or ellipsoid with semi-axes `a_k` it is `(|((x_k - c_k)/a_k)| - 1) min_k a_k`,
//! exact in sign and on the axes; an extrusion combines its 2D shape's distance `d2` with the
//! axial one `dz = |z - z_c| - L/2` as a box does, `|max((d2, dz), 0)| + min(max(d2, dz), 0)`
//! (exact where `d2` is); for a union `min_k d_k`, for a difference `max(d, -d_minus...)`,
//! exact in sign and a lower bound on the distance elsewhere. Bodies take the lattice points
//! with `d < 0` (fluid) or within a depth of the boundary (wall layers, see
//! [`super::bodies`]). Adding a shape is one variant here and its arms below.

use super::components::components;
use super::SceneError;
use serde::Deserialize;
use sph_runtime::{Vector, Vector2};
use std::f64::consts::PI;

/// A region of the plane (2D) or of space (3D).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Shape {
    /// The axis-aligned box from `min` to `max`.
    #[serde(alias = "box")]
    Rectangle {
        #[serde(deserialize_with = "components")]
        min: Vec<f64>,
        #[serde(deserialize_with = "components")]
        max: Vec<f64>,
    },
    /// A disc (2D) or a ball (3D).
    #[serde(alias = "sphere")]
    Circle {
        #[serde(deserialize_with = "components")]
        centre: Vec<f64>,
        radius: f64,
    },
    /// Axis-aligned, with semi-axes `semi_axes = [a, b]` (`[a, b, c]`) along the axes.
    #[serde(alias = "ellipsoid")]
    Ellipse {
        #[serde(deserialize_with = "components")]
        centre: Vec<f64>,
        #[serde(deserialize_with = "components")]
        semi_axes: Vec<f64>,
    },
    /// A simple polygon (edges may not cross), vertices in either order (2D only).
    Polygon { vertices: Vec<[f64; 2]> },
    /// A solid cylinder of radius `radius` around the segment from `from` to `to`, closed by
    /// flat ends (3D only).
    Cylinder {
        #[serde(deserialize_with = "components")]
        from: Vec<f64>,
        #[serde(deserialize_with = "components")]
        to: Vec<f64>,
        radius: f64,
    },
    /// The 2D `shape` (in x, y) swept along z from `z[0]` to `z[1]` (3D only).
    Extrusion { shape: Box<Shape>, z: [f64; 2] },
    /// Every point of any of `shapes`.
    Union { shapes: Vec<Shape> },
    /// The points of `shape` in none of `minus`.
    Difference {
        shape: Box<Shape>,
        minus: Vec<Shape>,
    },
}

/// The point of the checked components `a`.
fn v<const D: usize>(a: &[f64]) -> Vector<D> {
    Vector::<D>::from_fn(|k, _| a[k])
}

/// The signed distance to the intersection of regions that are independent along
/// orthogonal directions, from each one's signed distance `e_k`:
/// `|max(e, 0)| + min(max_k e_k, 0)` (a box: `e = |x - c| - half`).
fn intersection_distance<const D: usize>(e: Vector<D>) -> f64 {
    e.map(|c| c.max(0.0)).norm() + e.max().min(0.0)
}

/// Distance from `p` to the segment `a b`.
fn segment_distance(p: Vector2, a: Vector2, b: Vector2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    (p - (a + t * ab)).norm()
}

/// True when the segments `p1 p2` and `q1 q2` cross or touch.
fn segments_meet(p1: Vector2, p2: Vector2, q1: Vector2, q2: Vector2) -> bool {
    let cross = |o: Vector2, a: Vector2, b: Vector2| (a - o).perp(&(b - o));
    let (d1, d2) = (cross(q1, q2, p1), cross(q1, q2, p2));
    let (d3, d4) = (cross(p1, p2, q1), cross(p1, p2, q2));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |o: Vector2, a: Vector2, p: Vector2, d: f64| {
        d == 0.0
            && p.x >= o.x.min(a.x)
            && p.x <= o.x.max(a.x)
            && p.y >= o.y.min(a.y)
            && p.y <= o.y.max(a.y)
    };
    on(q1, q2, p1, d1) || on(q1, q2, p2, d2) || on(p1, p2, q1, d3) || on(p1, p2, q2, d4)
}

impl Shape {
    /// The shape's name as a scene of `dimension` dimensions writes it (`box`, `sphere`,
    /// `ellipsoid` for the 3D rectangle, circle and ellipse).
    pub fn name(&self, dimension: usize) -> &'static str {
        let solid = |flat: &'static str, solid: &'static str| {
            if dimension == 3 {
                solid
            } else {
                flat
            }
        };
        match self {
            Shape::Rectangle { .. } => solid("rectangle", "box"),
            Shape::Circle { .. } => solid("circle", "sphere"),
            Shape::Ellipse { .. } => solid("ellipse", "ellipsoid"),
            Shape::Polygon { .. } => "polygon",
            Shape::Cylinder { .. } => "cylinder",
            Shape::Extrusion { .. } => "extrusion",
            Shape::Union { .. } => "union",
            Shape::Difference { .. } => "difference",
        }
    }

    /// Checks the shape's values for a scene of `dimension` (2 or 3) dimensions; `key` is its
    /// place in the scene (`geometry.bodies.0.shape`).
    pub fn check(&self, key: &str, dimension: usize) -> Result<(), SceneError> {
        let err = |message: String| Err(SceneError::new(key, message));
        let finite = |a: &[f64], what: &str| {
            if a.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                err(format!(
                    "the {} has a {what} that is not finite",
                    self.name(dimension)
                ))
            }
        };
        let points = |fields: &[(&str, &[f64])]| {
            for (field, a) in fields {
                if a.len() != dimension {
                    return err(format!(
                        "the {}'s `{field}` has {} components, but the scene is {dimension}D: write {dimension}",
                        self.name(dimension),
                        a.len()
                    ));
                }
                finite(a, field)?;
            }
            Ok(())
        };
        let only_3d = |hint: &str| {
            if dimension == 3 {
                Ok(())
            } else {
                err(format!("a {} is a 3D shape; {hint}", self.name(dimension)))
            }
        };
        let positive = |what: &str, r: f64| {
            if r.is_finite() && r > 0.0 {
                Ok(())
            } else {
                err(format!(
                    "the {}'s {what} must be positive, got {r}",
                    self.name(dimension)
                ))
            }
        };
        match self {
            Shape::Rectangle { min, max } => {
                points(&[("min", min), ("max", max)])?;
                if (0..dimension).any(|k| min[k] >= max[k]) {
                    return err(format!(
                        "the {}'s `min` {min:?} must be below `max` {max:?} in every component",
                        self.name(dimension)
                    ));
                }
            }
            Shape::Circle { centre, radius } => {
                points(&[("centre", centre)])?;
                positive("radius", *radius)?;
            }
            Shape::Ellipse { centre, semi_axes } => {
                points(&[("centre", centre), ("semi_axes", semi_axes)])?;
                if !semi_axes.iter().all(|a| *a > 0.0) {
                    return err(format!(
                        "the {}'s semi-axes must be positive, got {semi_axes:?}",
                        self.name(dimension)
                    ));
                }
            }
            Shape::Polygon { vertices } => {
                if dimension != 2 {
                    return err(
                        "a polygon is a 2D shape; in a 3D scene sweep it along z: `{ type = \"extrusion\", shape = { type = \"polygon\", ... }, z = [z0, z1] }`".to_owned(),
                    );
                }
                self.check_polygon(key, vertices)?;
            }
            Shape::Cylinder { from, to, radius } => {
                only_3d("in a 2D scene a rectangle is its section")?;
                points(&[("from", from), ("to", to)])?;
                positive("radius", *radius)?;
                if from == to {
                    return err("the cylinder's `from` and `to` are the same point".to_owned());
                }
            }
            Shape::Extrusion { shape, z } => {
                only_3d("in a 2D scene write its `shape` alone")?;
                finite(z, "z")?;
                if z[0] >= z[1] {
                    return err(format!(
                        "the extrusion's `z` {z:?} must run from a lower to a higher value"
                    ));
                }
                shape.check(&format!("{key}.shape"), 2)?;
            }
            Shape::Union { shapes } => {
                if shapes.is_empty() {
                    return err("a union needs at least one shape".to_owned());
                }
                for (k, s) in shapes.iter().enumerate() {
                    s.check(&format!("{key}.shapes.{k}"), dimension)?;
                }
            }
            Shape::Difference { shape, minus } => {
                shape.check(&format!("{key}.shape"), dimension)?;
                for (k, s) in minus.iter().enumerate() {
                    s.check(&format!("{key}.minus.{k}"), dimension)?;
                }
            }
        }
        Ok(())
    }

    /// A polygon's vertices: at least three, finite, edges that do not cross, some area.
    fn check_polygon(&self, key: &str, vertices: &[[f64; 2]]) -> Result<(), SceneError> {
        if vertices.len() < 3 {
            return Err(SceneError::new(
                key,
                format!(
                    "a polygon needs at least three vertices, got {}",
                    vertices.len()
                ),
            ));
        }
        if !vertices.iter().flatten().all(|x| x.is_finite()) {
            return Err(SceneError::new(
                key,
                "the polygon has a vertex that is not finite",
            ));
        }
        let n = vertices.len();
        let edge = |k: usize| (v(&vertices[k]), v(&vertices[(k + 1) % n]));
        for a in 0..n {
            for b in a + 1..n {
                // Neighbouring edges share a vertex; only the others may not meet.
                if b == a + 1 || (a == 0 && b == n - 1) {
                    continue;
                }
                let ((p1, p2), (q1, q2)) = (edge(a), edge(b));
                if segments_meet(p1, p2, q1, q2) {
                    return Err(SceneError::new(
                        key,
                        format!(
                            "the polygon's edges {a} ({:?} to {:?}) and {b} ({:?} to {:?}) cross",
                            vertices[a],
                            vertices[(a + 1) % n],
                            vertices[b],
                            vertices[(b + 1) % n]
                        ),
                    ));
                }
            }
        }
        if self.measure() == 0.0 {
            return Err(SceneError::new(key, "the polygon has no area"));
        }
        Ok(())
    }

    /// The shape's area (2D) or volume (3D): exact for the primitives (the shoelace formula
    /// for a polygon), the sum of its parts' for a union and its `shape`'s for a difference
    /// (so never less than the true value, which is what a size estimate needs).
    pub fn measure(&self) -> f64 {
        match self {
            Shape::Rectangle { min, max } => min.iter().zip(max).map(|(a, b)| b - a).product(),
            Shape::Circle { centre, radius } => match centre.len() {
                3 => 4.0 / 3.0 * PI * radius.powi(3),
                _ => PI * radius * radius,
            },
            Shape::Ellipse { centre, semi_axes } => match centre.len() {
                3 => 4.0 / 3.0 * PI * semi_axes.iter().product::<f64>(),
                _ => PI * semi_axes.iter().product::<f64>(),
            },
            Shape::Polygon { vertices } => {
                let n = vertices.len();
                0.5 * (0..n)
                    .map(|k| v::<2>(&vertices[k]).perp(&v(&vertices[(k + 1) % n])))
                    .sum::<f64>()
                    .abs()
            }
            Shape::Cylinder { from, to, radius } => {
                PI * radius * radius * (v::<3>(to) - v::<3>(from)).norm()
            }
            Shape::Extrusion { shape, z } => shape.measure() * (z[1] - z[0]),
            Shape::Union { shapes } => shapes.iter().map(Shape::measure).sum(),
            Shape::Difference { shape, .. } => shape.measure(),
        }
    }

    /// The size of the shape's boundary, its length (2D) or area (3D): exact for the box,
    /// the sphere, the polygon, the cylinder and the extrusion; Ramanujan's second
    /// approximation for an ellipse (within 1e-4 relative) and Thomsen's for an ellipsoid
    /// (within 1.1%); the sum of the parts' for a union or a difference (never less than the
    /// boundary's size).
    pub fn boundary_measure(&self) -> f64 {
        match self {
            Shape::Rectangle { min, max } => {
                let side: Vec<f64> = min.iter().zip(max).map(|(a, b)| b - a).collect();
                match side[..] {
                    [a, b, c] => 2.0 * (a * b + b * c + c * a),
                    _ => 2.0 * side.iter().sum::<f64>(),
                }
            }
            Shape::Circle { centre, radius } => match centre.len() {
                3 => 4.0 * PI * radius * radius,
                _ => 2.0 * PI * radius,
            },
            Shape::Ellipse { semi_axes, .. } => match semi_axes[..] {
                [a, b, c] => {
                    let p = 1.6075;
                    let mean = ((a * b).powf(p) + (b * c).powf(p) + (c * a).powf(p)) / 3.0;
                    4.0 * PI * mean.powf(1.0 / p)
                }
                _ => {
                    let (a, b) = (semi_axes[0], semi_axes[1]);
                    let h = ((a - b) / (a + b)).powi(2);
                    PI * (a + b) * (1.0 + 3.0 * h / (10.0 + (4.0 - 3.0 * h).sqrt()))
                }
            },
            Shape::Polygon { vertices } => {
                let n = vertices.len();
                (0..n)
                    .map(|k| (v::<2>(&vertices[(k + 1) % n]) - v::<2>(&vertices[k])).norm())
                    .sum()
            }
            Shape::Cylinder { from, to, radius } => {
                let length = (v::<3>(to) - v::<3>(from)).norm();
                2.0 * PI * radius * (length + radius)
            }
            Shape::Extrusion { shape, z } => {
                shape.boundary_measure() * (z[1] - z[0]) + 2.0 * shape.measure()
            }
            Shape::Union { shapes } => shapes.iter().map(Shape::boundary_measure).sum(),
            Shape::Difference { shape, minus } => {
                shape.boundary_measure() + minus.iter().map(Shape::boundary_measure).sum::<f64>()
            }
        }
    }

    /// The signed distance from `p` to the boundary (negative inside), for a shape checked
    /// in `D` dimensions.
    pub fn distance<const D: usize>(&self, p: &Vector<D>) -> f64 {
        match self {
            Shape::Rectangle { min, max } => {
                let (lo, hi) = (v::<D>(min), v::<D>(max));
                intersection_distance((p - 0.5 * (lo + hi)).abs() - 0.5 * (hi - lo))
            }
            Shape::Circle { centre, radius } => (p - v::<D>(centre)).norm() - radius,
            Shape::Ellipse { centre, semi_axes } => {
                let q = (p - v::<D>(centre)).component_div(&v::<D>(semi_axes));
                (q.norm() - 1.0) * semi_axes.iter().copied().fold(f64::INFINITY, f64::min)
            }
            Shape::Polygon { vertices } => polygon_distance(vertices, Vector2::new(p[0], p[1])),
            Shape::Cylinder { from, to, radius } => {
                let (a, b) = (v::<D>(from), v::<D>(to));
                let axis = b - a;
                let length = axis.norm();
                let t = (p - a).dot(&axis) / length;
                let rho = ((p - a) - axis * (t / length)).norm();
                intersection_distance(Vector2::new(
                    rho - radius,
                    (t - 0.5 * length).abs() - 0.5 * length,
                ))
            }
            Shape::Extrusion { shape, z } => {
                let d2 = shape.distance(&Vector2::new(p[0], p[1]));
                let dz = (p[D - 1] - 0.5 * (z[0] + z[1])).abs() - 0.5 * (z[1] - z[0]);
                intersection_distance(Vector2::new(d2, dz))
            }
            Shape::Union { shapes } => shapes
                .iter()
                .map(|s| s.distance(p))
                .fold(f64::INFINITY, f64::min),
            Shape::Difference { shape, minus } => minus
                .iter()
                .map(|s| -s.distance(p))
                .fold(shape.distance(p), f64::max),
        }
    }

    /// The smallest axis-aligned box `(min, max)` holding the shape (checked in `D`
    /// dimensions).
    pub fn bounds<const D: usize>(&self) -> (Vector<D>, Vector<D>) {
        let empty = (
            Vector::<D>::repeat(f64::INFINITY),
            Vector::<D>::repeat(f64::NEG_INFINITY),
        );
        match self {
            Shape::Rectangle { min, max } => (v(min), v(max)),
            Shape::Circle { centre, radius } => {
                let r = Vector::<D>::repeat(*radius);
                (v::<D>(centre) - r, v::<D>(centre) + r)
            }
            Shape::Ellipse { centre, semi_axes } => (
                v::<D>(centre) - v::<D>(semi_axes),
                v::<D>(centre) + v::<D>(semi_axes),
            ),
            Shape::Polygon { vertices } => vertices.iter().fold(empty, |(lo, hi), p| {
                let q = Vector::<D>::from_fn(|k, _| p.get(k).copied().unwrap_or(0.0));
                (lo.inf(&q), hi.sup(&q))
            }),
            Shape::Cylinder { from, to, radius } => {
                // Along axis k the rim reaches r sqrt(1 - e_k^2) beyond the end centres,
                // e the axis' direction.
                let (a, b) = (v::<D>(from), v::<D>(to));
                let e = (b - a).normalize();
                let reach = e.map(|c| radius * (1.0 - c * c).max(0.0).sqrt());
                (a.inf(&b) - reach, a.sup(&b) + reach)
            }
            Shape::Extrusion { shape, z } => {
                let (lo, hi) = shape.bounds::<2>();
                let lift =
                    |p: Vector2, z: f64| Vector::<D>::from_fn(|k, _| if k < 2 { p[k] } else { z });
                (lift(lo, z[0]), lift(hi, z[1]))
            }
            Shape::Union { shapes } => shapes
                .iter()
                .map(Shape::bounds::<D>)
                .fold(empty, |(lo, hi), (a, b)| (lo.inf(&a), hi.sup(&b))),
            Shape::Difference { shape, .. } => shape.bounds(),
        }
    }
}

/// The signed distance from `p` to a simple polygon.
fn polygon_distance(vertices: &[[f64; 2]], p: Vector2) -> f64 {
    let n = vertices.len();
    let mut d = f64::INFINITY;
    let mut inside = false;
    for k in 0..n {
        let (a, b) = (v::<2>(&vertices[k]), v::<2>(&vertices[(k + 1) % n]));
        d = d.min(segment_distance(p, a, b));
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) {
            inside = !inside;
        }
    }
    if inside {
        -d
    } else {
        d
    }
}
