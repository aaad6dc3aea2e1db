//! The plain hand-written dam break (`sph::reference::plain_dam_break`), the baseline of
//! `cargo bench --bench baseline`, reaches the accuracy the benchmark compares at: its surge
//! front against Martin & Moyce (1952) over T in [0.5, 2.5], at the resolution of the
//! validation test of the generated solver (`validation_dam_break`, a/dx = 40), held to the
//! same acceptance (mean relative front error within 12%, never more than 5% behind).
//!
//! Measured (`cargo test --release --test suite plain_baseline -- --nocapture`): mean 9.83%,
//! never behind (+8.05% at the least), at a/dx = 40, where the generated solver gives 4.2%;
//! the plain loop's front runs further ahead as the resolution grows (4.73% at a/dx = 20,
//! 11.85% at 80, with this file's resolution changed): its artificial viscosity, `alpha h
//! c0`, shrinks with `h`, and the front tends to the frictionless one, ahead of the
//! experiment.

use sph::reference::plain_dam_break::PlainDamBreak;

/// The front history `(T, x/a)` to `T = 2.6`.
fn run(resolution: usize) -> (PlainDamBreak, Vec<(f64, f64)>) {
    let mut sim = PlainDamBreak::new(resolution);
    let mut history = vec![(0.0, sim.front())];
    while sim.dimensionless_time() < 2.6 {
        sim.step();
        history.push((sim.dimensionless_time(), sim.front()));
    }
    (sim, history)
}

#[test]
fn the_plain_dam_breaks_front_follows_martin_and_moyce() {
    let resolution = 40;
    let (sim, history) = run(resolution);
    let errors = sph::scenes::surge_front::front_errors(&history);
    let mean = errors.iter().map(|e| e.1.abs()).sum::<f64>() / errors.len() as f64;
    let behind = errors.iter().map(|e| e.1).fold(f64::INFINITY, f64::min);
    println!(
        "plain dam break, a/dx = {resolution}, {} particles ({} fluid), {} steps of dt = {:.3e}: front \
         error mean {:.2}%, most behind {:+.2}%; largest |rho/rho0 - 1| {:.3}%",
        sim.len(),
        sim.n_fluid(),
        sim.steps,
        sim.dt,
        100.0 * mean,
        100.0 * behind,
        100.0 * sim.density_deviation()
    );
    assert!(
        sim.density_deviation() < 0.05,
        "{}",
        sim.density_deviation()
    );
    assert!(mean < 0.12, "mean front error {:.2}%", 100.0 * mean);
    assert!(behind > -0.05, "front behind by {:.2}%", -100.0 * behind);
}
