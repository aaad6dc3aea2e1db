//! Dam break from the built-in scene file, changed in code: parse the TOML into a `SceneSpec`,
//! lower the resolution to 20 particles across the column, build, and print the surge front
//! `x/a` against `T = t sqrt(g/a)` every 0.25 in `T`, beside Martin & Moyce's (1952) data.
//!
//! Run with `cargo run --release --example dam_break`.

use sph::data::{interpolate, martin_moyce_surge_front};
use sph::scenes::builtin::builtin;
use sph::scenes::load::{build_parsed, parse_scene};

/// The experiment's front at `big_t` (`None` outside the data): Martin & Moyce (1952), square
/// column, as the program ships it (`sph::data`), linearly interpolated.
fn experiment(big_t: f64) -> Option<f64> {
    let data = martin_moyce_surge_front();
    let (first, last) = (data.first()?.0, data.last()?.0);
    (first..=last)
        .contains(&big_t)
        .then(|| interpolate(&data, big_t))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = builtin("dam_break").expect("dam_break is a built-in scene");
    let mut spec = parse_scene(text, "builtin:dam_break")?;
    spec.discretisation.resolution = 20; // dx = a / 20 (the file says 40)

    // `build_parsed` points any value error at its key in `text`.
    let mut scene = build_parsed(&spec, text, "builtin:dam_break")?;
    let a = spec.reference_length(); // the column width
    let g = -spec.fluid.gravity.expect("the dam break has gravity")[1];
    let t_of = |big_t: f64| big_t * (a / g).sqrt();
    println!(
        "{}: {} fluid particles, dx = a/{}",
        spec.name,
        scene.sim.particles.n_fluid(),
        spec.discretisation.resolution
    );

    // The scene's measure is a `SurgeFront` behind `dyn SceneMeasure`: its values are
    // `measure.names()` = [T_sqrt_g_over_a, front_over_a, height_over_H].
    println!(
        "{:>5}  {:>8}  {:>8}  {:>6}",
        "T", "x/a SPH", "x/a M&M", "h/H"
    );
    for k in 1..=8 {
        scene.sim.run_to(t_of(0.25 * k as f64))?;
        let v = scene.measure.values(&scene.sim);
        let exp = experiment(v[0]).map_or("-".to_string(), |x| format!("{x:.3}"));
        println!("{:>5.2}  {:>8.3}  {:>8}  {:>6.3}", v[0], v[1], exp, v[2]);
    }
    Ok(())
}
