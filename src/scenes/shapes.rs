//! Shapes that bodies are cut from: rectangle, circle, ellipse, polygon, and their union and
//! difference. A shape is written in a scene as an inline table tagged by `type`:
//!
//! ```toml
//! shape = { type = "circle", centre = [0.5, 0.5], radius = 0.2 }
//! shape = { type = "difference", shape = { type = "rectangle", min = [-0.1, -0.1], max = [1.1, 1.0] },
//!           minus = [{ type = "rectangle", min = [0.0, 0.0], max = [1.0, 2.0] }] }
//! ```
//!
//! Each shape has a signed distance `d(x)`: negative inside, positive outside, zero on the
//! boundary. It is exact for the rectangle, circle and polygon; for the ellipse with semi-axes
//! `a, b` it is `(|((x - c)/a, (y - c)/b)| - 1) min(a, b)`, exact in sign and on the axes; for
//! a union `min_k d_k`, for a difference `max(d, -d_minus...)`, exact in sign and a lower
//! bound on the distance elsewhere. Bodies take the lattice points with `d < 0` (fluid) or
//! within a depth of the boundary (wall layers, see [`super::bodies`]). Adding a shape is one
//! variant here and its arms below.

use super::SceneError;
use serde::Deserialize;
use sph_runtime::Vector2;

/// A 2D region.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Shape {
    /// The axis-aligned box from `min` to `max`.
    Rectangle {
        min: [f64; 2],
        max: [f64; 2],
    },
    Circle {
        centre: [f64; 2],
        radius: f64,
    },
    /// Axis-aligned, with semi-axes `semi_axes = [a, b]` along x and y.
    Ellipse {
        centre: [f64; 2],
        semi_axes: [f64; 2],
    },
    /// A simple polygon (edges may not cross), vertices in either order.
    Polygon {
        vertices: Vec<[f64; 2]>,
    },
    /// Every point of any of `shapes`.
    Union {
        shapes: Vec<Shape>,
    },
    /// The points of `shape` in none of `minus`.
    Difference {
        shape: Box<Shape>,
        minus: Vec<Shape>,
    },
}

fn v(a: [f64; 2]) -> Vector2 {
    Vector2::new(a[0], a[1])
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
    /// The shape's name as a scene writes it.
    pub fn name(&self) -> &'static str {
        match self {
            Shape::Rectangle { .. } => "rectangle",
            Shape::Circle { .. } => "circle",
            Shape::Ellipse { .. } => "ellipse",
            Shape::Polygon { .. } => "polygon",
            Shape::Union { .. } => "union",
            Shape::Difference { .. } => "difference",
        }
    }

    /// Checks the shape's values; `key` is its place in the scene (`geometry.bodies.0.shape`).
    pub fn check(&self, key: &str) -> Result<(), SceneError> {
        let finite = |a: &[f64], what: &str| {
            if a.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(SceneError::new(
                    key,
                    format!("the {} has a {what} that is not finite", self.name()),
                ))
            }
        };
        match self {
            Shape::Rectangle { min, max } => {
                finite(min, "corner")?;
                finite(max, "corner")?;
                if min[0] >= max[0] || min[1] >= max[1] {
                    return Err(SceneError::new(
                        key,
                        format!(
                            "the rectangle's `min` {min:?} must be below and left of `max` {max:?}"
                        ),
                    ));
                }
            }
            Shape::Circle { centre, radius } => {
                finite(centre, "centre")?;
                if !(radius.is_finite() && *radius > 0.0) {
                    return Err(SceneError::new(
                        key,
                        format!("the circle's radius must be positive, got {radius}"),
                    ));
                }
            }
            Shape::Ellipse { centre, semi_axes } => {
                finite(centre, "centre")?;
                if !semi_axes.iter().all(|a| a.is_finite() && *a > 0.0) {
                    return Err(SceneError::new(
                        key,
                        format!("the ellipse's semi-axes must be positive, got {semi_axes:?}"),
                    ));
                }
            }
            Shape::Polygon { vertices } => {
                if vertices.len() < 3 {
                    return Err(SceneError::new(
                        key,
                        format!(
                            "a polygon needs at least three vertices, got {}",
                            vertices.len()
                        ),
                    ));
                }
                for p in vertices {
                    finite(p, "vertex")?;
                }
                let n = vertices.len();
                let edge = |k: usize| (v(vertices[k]), v(vertices[(k + 1) % n]));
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
                if self.area() == 0.0 {
                    return Err(SceneError::new(key, "the polygon has no area"));
                }
            }
            Shape::Union { shapes } => {
                if shapes.is_empty() {
                    return Err(SceneError::new(key, "a union needs at least one shape"));
                }
                for (k, s) in shapes.iter().enumerate() {
                    s.check(&format!("{key}.shapes.{k}"))?;
                }
            }
            Shape::Difference { shape, minus } => {
                shape.check(&format!("{key}.shape"))?;
                for (k, s) in minus.iter().enumerate() {
                    s.check(&format!("{key}.minus.{k}"))?;
                }
            }
        }
        Ok(())
    }

    /// The shape's area: exact for the primitives (the shoelace formula for a polygon), the
    /// sum of its parts' for a union and its `shape`'s for a difference (so never less than
    /// the area, which is what a size estimate needs).
    pub fn area(&self) -> f64 {
        match self {
            Shape::Rectangle { min, max } => (max[0] - min[0]) * (max[1] - min[1]),
            Shape::Circle { radius, .. } => std::f64::consts::PI * radius * radius,
            Shape::Ellipse { semi_axes, .. } => std::f64::consts::PI * semi_axes[0] * semi_axes[1],
            Shape::Polygon { vertices } => {
                let n = vertices.len();
                0.5 * (0..n)
                    .map(|k| v(vertices[k]).perp(&v(vertices[(k + 1) % n])))
                    .sum::<f64>()
                    .abs()
            }
            Shape::Union { shapes } => shapes.iter().map(Shape::area).sum(),
            Shape::Difference { shape, .. } => shape.area(),
        }
    }

    /// The length of the shape's boundary: exact for the primitives (Ramanujan's second
    /// approximation for an ellipse, within 1e-4 relative), the sum of the parts' for a union
    /// or a difference (never less than the boundary's length).
    pub fn perimeter(&self) -> f64 {
        match self {
            Shape::Rectangle { min, max } => 2.0 * ((max[0] - min[0]) + (max[1] - min[1])),
            Shape::Circle { radius, .. } => 2.0 * std::f64::consts::PI * radius,
            Shape::Ellipse { semi_axes, .. } => {
                let (a, b) = (semi_axes[0], semi_axes[1]);
                let h = ((a - b) / (a + b)).powi(2);
                std::f64::consts::PI * (a + b) * (1.0 + 3.0 * h / (10.0 + (4.0 - 3.0 * h).sqrt()))
            }
            Shape::Polygon { vertices } => {
                let n = vertices.len();
                (0..n)
                    .map(|k| (v(vertices[(k + 1) % n]) - v(vertices[k])).norm())
                    .sum()
            }
            Shape::Union { shapes } => shapes.iter().map(Shape::perimeter).sum(),
            Shape::Difference { shape, minus } => {
                shape.perimeter() + minus.iter().map(Shape::perimeter).sum::<f64>()
            }
        }
    }

    /// The signed distance from `p` to the boundary (negative inside).
    pub fn distance(&self, p: Vector2) -> f64 {
        match self {
            Shape::Rectangle { min, max } => {
                let (lo, hi) = (v(*min), v(*max));
                let c = 0.5 * (lo + hi);
                let half = 0.5 * (hi - lo);
                let q = (p - c).abs() - half;
                let outside = Vector2::new(q.x.max(0.0), q.y.max(0.0)).norm();
                outside + q.x.max(q.y).min(0.0)
            }
            Shape::Circle { centre, radius } => (p - v(*centre)).norm() - radius,
            Shape::Ellipse { centre, semi_axes } => {
                let q = p - v(*centre);
                let s = Vector2::new(q.x / semi_axes[0], q.y / semi_axes[1]).norm();
                (s - 1.0) * semi_axes[0].min(semi_axes[1])
            }
            Shape::Polygon { vertices } => {
                let n = vertices.len();
                let mut d = f64::INFINITY;
                let mut inside = false;
                for k in 0..n {
                    let (a, b) = (v(vertices[k]), v(vertices[(k + 1) % n]));
                    d = d.min(segment_distance(p, a, b));
                    if (a.y > p.y) != (b.y > p.y)
                        && p.x < a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x)
                    {
                        inside = !inside;
                    }
                }
                if inside {
                    -d
                } else {
                    d
                }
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

    /// The smallest axis-aligned box `(min, max)` holding the shape.
    pub fn bounds(&self) -> (Vector2, Vector2) {
        match self {
            Shape::Rectangle { min, max } => (v(*min), v(*max)),
            Shape::Circle { centre, radius } => {
                let r = Vector2::new(*radius, *radius);
                (v(*centre) - r, v(*centre) + r)
            }
            Shape::Ellipse { centre, semi_axes } => {
                (v(*centre) - v(*semi_axes), v(*centre) + v(*semi_axes))
            }
            Shape::Polygon { vertices } => vertices.iter().fold(
                (
                    Vector2::repeat(f64::INFINITY),
                    Vector2::repeat(f64::NEG_INFINITY),
                ),
                |(lo, hi), p| (lo.inf(&v(*p)), hi.sup(&v(*p))),
            ),
            Shape::Union { shapes } => shapes.iter().map(Shape::bounds).fold(
                (
                    Vector2::repeat(f64::INFINITY),
                    Vector2::repeat(f64::NEG_INFINITY),
                ),
                |(lo, hi), (a, b)| (lo.inf(&a), hi.sup(&b)),
            ),
            Shape::Difference { shape, .. } => shape.bounds(),
        }
    }
}
