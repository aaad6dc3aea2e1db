//! Unit tests of `sph::scenes::shapes` (`src/scenes/shapes.rs`), here so that the library is compiled once.

use sph::scenes::shapes::*;
use sph_runtime::Vector2;

fn p(x: f64, y: f64) -> Vector2 {
    Vector2::new(x, y)
}

#[test]
fn distances_have_the_right_sign_and_size() {
    let r = Shape::Rectangle {
        min: [0.0, 0.0],
        max: [2.0, 1.0],
    };
    assert_eq!(r.distance(p(1.0, 0.5)), -0.5);
    assert_eq!(r.distance(p(3.0, 0.5)), 1.0);
    assert!((r.distance(p(3.0, 2.0)) - 2f64.sqrt()).abs() < 1e-15);
    let c = Shape::Circle {
        centre: [0.0, 0.0],
        radius: 1.0,
    };
    assert_eq!(c.distance(p(0.0, 2.0)), 1.0);
    let e = Shape::Ellipse {
        centre: [0.0, 0.0],
        semi_axes: [2.0, 1.0],
    };
    assert!(e.distance(p(1.9, 0.0)) < 0.0 && e.distance(p(0.0, 1.1)) > 0.0);
    // The unit square as a polygon, clockwise.
    let sq = Shape::Polygon {
        vertices: vec![[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]],
    };
    assert!((sq.distance(p(0.5, 0.25)) + 0.25).abs() < 1e-15);
    assert!((sq.distance(p(1.5, 0.5)) - 0.5).abs() < 1e-15);
    let ring = Shape::Difference {
        shape: Box::new(c.clone()),
        minus: vec![Shape::Circle {
            centre: [0.0, 0.0],
            radius: 0.5,
        }],
    };
    assert!(ring.distance(p(0.75, 0.0)) < 0.0 && ring.distance(p(0.25, 0.0)) > 0.0);
    let u = Shape::Union { shapes: vec![r, c] };
    assert!(u.distance(p(-0.5, 0.0)) < 0.0 && u.distance(p(1.5, 0.5)) < 0.0);
    assert_eq!(u.bounds(), (p(-1.0, -1.0), p(2.0, 1.0)));
}

#[test]
fn bad_shapes_are_refused_with_their_key() {
    let two = Shape::Polygon {
        vertices: vec![[0.0, 0.0], [1.0, 0.0]],
    };
    let e = two.check("geometry.bodies.0.shape").unwrap_err();
    assert_eq!(e.key, "geometry.bodies.0.shape");
    assert!(e.message.contains("at least three vertices"));
    let bow_tie = Shape::Polygon {
        vertices: vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]],
    };
    assert!(bow_tie.check("s").unwrap_err().message.contains("cross"));
    let nested = Shape::Union {
        shapes: vec![Shape::Circle {
            centre: [0.0, 0.0],
            radius: -1.0,
        }],
    };
    assert_eq!(nested.check("s").unwrap_err().key, "s.shapes.0");
}
