//! Unit tests of `sph::expr` (`src/expr.rs`), here so that the library is compiled once.

use sph::expr::*;
use std::collections::BTreeMap;

fn none() -> BTreeMap<String, f64> {
    BTreeMap::new()
}

#[test]
fn integers_are_floats_and_constants_are_folded() {
    let c = BTreeMap::from([("A0".to_string(), 4.0)]);
    let e = Expr::parse("1/2 * A0 + 2^3 - 7 % 4 + 2.5e1 * x2", &["x2"], &c).unwrap();
    assert_eq!(e.eval(&[2.0]), 2.0 + 8.0 - 3.0 + 50.0);
    assert!(e.reads(0));
    assert!(!Expr::parse("A0 * 2", &["x"], &c).unwrap().reads(0));
}

#[test]
fn functions_and_pi() {
    let e = Expr::parse("sin(pi/2) + atan2(1, 1)*4/pi + sqrt(x)", &["x"], &none()).unwrap();
    assert!((e.eval(&[9.0]) - 5.0).abs() < 1e-12);
    assert!((e.clone().eval(&[16.0]) - 6.0).abs() < 1e-12);
}

#[test]
fn unknown_names_and_syntax_errors_are_located() {
    let err = Expr::parse("2*x + rho", &["x", "y"], &none()).unwrap_err();
    assert_eq!(err.offset, 6);
    assert!(
        err.message.contains("unknown name `rho`"),
        "{}",
        err.message
    );
    let err = Expr::parse("x + sine(y)", &["x", "y"], &none()).unwrap_err();
    assert_eq!(err.offset, 4);
    assert!(err.message.contains("unknown function `sine`"));
    let err = Expr::parse("(x + ", &["x"], &none()).unwrap_err();
    assert!(
        err.message.contains("is not an expression"),
        "{}",
        err.message
    );
    assert!(Expr::parse("  ", &["x"], &none()).is_err());
    let err = Expr::parse("1 + atan2(x)", &["x"], &none()).unwrap_err();
    assert_eq!(err.offset, 4);
    assert!(
        err.message.contains("takes two arguments"),
        "{}",
        err.message
    );
    assert!(Expr::parse("x > 1", &["x"], &none()).is_err());
    assert!(Expr::parse("sin(x, x)", &["x"], &none()).is_err());
}
