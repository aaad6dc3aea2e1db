//! Dam break (square column a x a, a/dx = 40) against Martin & Moyce (1952), read with
//! T = t sqrt(g/a).
//!
//! Acceptance: mean relative front error over T in [0.5, 2.5] within 12%; the front never
//! behind the data by more than 5% (frictionless SPH runs ahead); the front speed below
//! Ritter's frictionless bound 2 sqrt(g a).

use crate::common;

#[test]
fn surge_front_follows_martin_and_moyce() {
    let spec = common::scene("dam_break");
    let mut scene = spec.build().unwrap();
    let (errors, history) = common::surge_front_errors(&mut scene);
    let mean = errors.iter().map(|e| e.1.abs()).sum::<f64>() / errors.len() as f64;
    let behind = errors.iter().map(|e| e.1).fold(f64::INFINITY, f64::min);
    let ahead = errors.iter().map(|e| e.1).fold(f64::NEG_INFINITY, f64::max);
    let speed = common::front_speed(&errors, &history);
    for (t, e) in &errors {
        println!("dam_break T = {t:.2}: front error {:+.1}%", 100.0 * e);
    }
    println!(
        "dam_break a/dx = 40: mean |error| {:.1}%, most behind {:+.1}%, most ahead {:+.1}%, max front speed {:.2} sqrt(g a)",
        100.0 * mean,
        100.0 * behind,
        100.0 * ahead,
        speed
    );
    assert!(errors.len() >= 10);
    assert!(mean < 0.12, "mean front error {mean}");
    assert!(behind > -0.05, "front behind the data by {behind}");
    assert!(
        speed < 2.0,
        "front speed {speed} sqrt(g a) exceeds Ritter's bound"
    );
}
