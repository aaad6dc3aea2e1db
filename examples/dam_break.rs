//! Dam break from the built-in scene file, changed in code: parse the TOML into a `SceneSpec`,
//! lower the resolution to 20 particles across the column, build, and print the surge front
//! `x/a` against `T = t sqrt(g/a)` every 0.25 in `T`, beside Martin & Moyce's (1952) data.
//!
//! Run with `cargo run --release --example dam_break`.

use sph::scenes::builtin::builtin;
use sph::scenes::load::{build_parsed, parse_scene};

/// Martin & Moyce (1952), square column: `(T, x/a)`, as tabulated in jax-sph's
/// `validation/ref/dambreak_data.py` (the same points as TrixiParticles.jl's).
const MARTIN_MOYCE: [(f64, f64); 11] = [
    (0.43, 1.11),
    (0.62, 1.22),
    (0.80, 1.44),
    (0.97, 1.67),
    (1.14, 1.89),
    (1.29, 2.11),
    (1.45, 2.33),
    (1.62, 2.56),
    (1.76, 2.78),
    (1.93, 3.00),
    (2.07, 3.22),
];

/// The experiment's front at `big_t`, linearly interpolated (`None` outside the data).
fn experiment(big_t: f64) -> Option<f64> {
    let seg = MARTIN_MOYCE
        .windows(2)
        .find(|w| (w[0].0..=w[1].0).contains(&big_t))?;
    let ((t0, x0), (t1, x1)) = (seg[0], seg[1]);
    Some(x0 + (x1 - x0) * (big_t - t0) / (t1 - t0))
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
