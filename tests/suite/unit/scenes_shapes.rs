//! Unit tests of `sph::scenes::shapes` (`src/scenes/shapes.rs`), here so that the library is compiled once.

use sph::scenes::shapes::*;
use sph_runtime::{Vector, Vector2};

fn p(x: f64, y: f64) -> Vector2 {
    Vector2::new(x, y)
}

#[test]
fn distances_have_the_right_sign_and_size() {
    let r = Shape::Rectangle {
        min: vec![0.0, 0.0],
        max: vec![2.0, 1.0],
    };
    assert_eq!(r.distance(&p(1.0, 0.5)), -0.5);
    assert_eq!(r.distance(&p(3.0, 0.5)), 1.0);
    assert!((r.distance(&p(3.0, 2.0)) - 2f64.sqrt()).abs() < 1e-15);
    let c = Shape::Circle {
        centre: vec![0.0, 0.0],
        radius: 1.0,
    };
    assert_eq!(c.distance(&p(0.0, 2.0)), 1.0);
    let e = Shape::Ellipse {
        centre: vec![0.0, 0.0],
        semi_axes: vec![2.0, 1.0],
    };
    assert!(e.distance(&p(1.9, 0.0)) < 0.0 && e.distance(&p(0.0, 1.1)) > 0.0);
    // The unit square as a polygon, clockwise.
    let sq = Shape::Polygon {
        vertices: vec![[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]],
    };
    assert!((sq.distance(&p(0.5, 0.25)) + 0.25).abs() < 1e-15);
    assert!((sq.distance(&p(1.5, 0.5)) - 0.5).abs() < 1e-15);
    let ring = Shape::Difference {
        shape: Box::new(c.clone()),
        minus: vec![Shape::Circle {
            centre: vec![0.0, 0.0],
            radius: 0.5,
        }],
    };
    assert!(ring.distance(&p(0.75, 0.0)) < 0.0 && ring.distance(&p(0.25, 0.0)) > 0.0);
    let u = Shape::Union { shapes: vec![r, c] };
    assert!(u.distance(&p(-0.5, 0.0)) < 0.0 && u.distance(&p(1.5, 0.5)) < 0.0);
    assert_eq!(u.bounds::<2>(), (p(-1.0, -1.0), p(2.0, 1.0)));
}

#[test]
fn bad_shapes_are_refused_with_their_key() {
    let two = Shape::Polygon {
        vertices: vec![[0.0, 0.0], [1.0, 0.0]],
    };
    let e = two.check("geometry.bodies.0.shape", 2).unwrap_err();
    assert_eq!(e.key, "geometry.bodies.0.shape");
    assert!(e.message.contains("at least three vertices"));
    let bow_tie = Shape::Polygon {
        vertices: vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]],
    };
    assert!(bow_tie.check("s", 2).unwrap_err().message.contains("cross"));
    let nested = Shape::Union {
        shapes: vec![Shape::Circle {
            centre: vec![0.0, 0.0],
            radius: -1.0,
        }],
    };
    assert_eq!(nested.check("s", 2).unwrap_err().key, "s.shapes.0");
}

fn q(x: f64, y: f64, z: f64) -> Vector<3> {
    Vector::<3>::new(x, y, z)
}

#[test]
fn three_dimensional_shapes_have_exact_distances_bounds_and_sizes() {
    let cube = Shape::Rectangle {
        min: vec![0.0, 0.0, 0.0],
        max: vec![1.0, 2.0, 3.0],
    };
    assert_eq!(cube.name(3), "box");
    assert_eq!(cube.name(2), "rectangle");
    assert_eq!(cube.distance(&q(0.5, 1.0, 1.0)), -0.5);
    assert!((cube.distance(&q(2.0, 3.0, 4.0)) - 3f64.sqrt()).abs() < 1e-15);
    assert_eq!(cube.measure(), 6.0);
    assert_eq!(cube.boundary_measure(), 2.0 * (2.0 + 6.0 + 3.0));
    let ball = Shape::Circle {
        centre: vec![1.0, 1.0, 1.0],
        radius: 0.5,
    };
    assert_eq!(ball.name(3), "sphere");
    assert_eq!(ball.distance(&q(1.0, 1.0, 2.0)), 0.5);
    assert_eq!(ball.bounds::<3>(), (q(0.5, 0.5, 0.5), q(1.5, 1.5, 1.5)));
    // A cylinder along z of radius 1 and length 2: inside it the nearest boundary is the
    // mantle or an end, outside beyond the rim the distance is to the rim's circle.
    let can = Shape::Cylinder {
        from: vec![0.0, 0.0, 0.0],
        to: vec![0.0, 0.0, 2.0],
        radius: 1.0,
    };
    can.check("s", 3).unwrap();
    assert!((can.distance(&q(0.0, 0.0, 1.0)) + 1.0).abs() < 1e-15);
    assert!((can.distance(&q(0.5, 0.0, 1.8)) + 0.2).abs() < 1e-15);
    assert!((can.distance(&q(2.0, 0.0, 1.0)) - 1.0).abs() < 1e-15);
    assert!((can.distance(&q(4.0, 0.0, 6.0)) - 5.0).abs() < 1e-14);
    let (lo, hi) = can.bounds::<3>();
    assert!((lo - q(-1.0, -1.0, 0.0)).norm() < 1e-15 && (hi - q(1.0, 1.0, 2.0)).norm() < 1e-15);
    assert!((can.measure() - 2.0 * std::f64::consts::PI).abs() < 1e-14);
    // The same cylinder tilted: a diagonal axis, checked at a point on the axis and one on
    // the mantle's normal.
    let tilted = Shape::Cylinder {
        from: vec![0.0, 0.0, 0.0],
        to: vec![2.0, 2.0, 2.0],
        radius: 0.5,
    };
    let normal = q(1.0, -1.0, 0.0).normalize();
    let mid = q(1.0, 1.0, 1.0);
    assert!((tilted.distance(&mid) + 0.5).abs() < 1e-14);
    assert!((tilted.distance(&(mid + 1.5 * normal)) - 1.0).abs() < 1e-14);
    // A unit-square prism from z = 1 to z = 3, the square written as a polygon.
    let prism = Shape::Extrusion {
        shape: Box::new(Shape::Polygon {
            vertices: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        }),
        z: [1.0, 3.0],
    };
    prism.check("s", 3).unwrap();
    assert!((prism.distance(&q(0.5, 0.5, 2.0)) + 0.5).abs() < 1e-15);
    assert!((prism.distance(&q(0.5, 0.5, 0.0)) - 1.0).abs() < 1e-15);
    assert!((prism.distance(&q(2.0, 0.5, 4.0)) - 2f64.sqrt()).abs() < 1e-15);
    assert_eq!(prism.bounds::<3>(), (q(0.0, 0.0, 1.0), q(1.0, 1.0, 3.0)));
    assert_eq!(prism.measure(), 2.0);
    assert_eq!(prism.boundary_measure(), 4.0 * 2.0 + 2.0);
}

#[test]
fn shapes_of_the_wrong_dimension_are_refused_with_their_key() {
    let square = Shape::Rectangle {
        min: vec![0.0, 0.0],
        max: vec![1.0, 1.0],
    };
    let e = square.check("geometry.bodies.0.shape", 3).unwrap_err();
    assert_eq!(e.key, "geometry.bodies.0.shape");
    assert!(
        e.message.contains("`min` has 2 components") && e.message.contains("3D"),
        "{e}"
    );
    let polygon = Shape::Polygon {
        vertices: vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
    };
    assert!(polygon
        .check("s", 3)
        .unwrap_err()
        .message
        .contains("extrusion"));
    let can = Shape::Cylinder {
        from: vec![0.0, 0.0],
        to: vec![0.0, 1.0],
        radius: 1.0,
    };
    assert!(can.check("s", 2).unwrap_err().message.contains("3D shape"));
    let prism = Shape::Extrusion {
        shape: Box::new(Shape::Circle {
            centre: vec![0.0, 0.0, 0.0],
            radius: 1.0,
        }),
        z: [0.0, 1.0],
    };
    assert_eq!(prism.check("s", 3).unwrap_err().key, "s.shape");
}
