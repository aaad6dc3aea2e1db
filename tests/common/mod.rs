//! Helpers shared by the integration tests.
#![allow(dead_code)]

use sph::scenes::builtin::builtin;
use sph::scenes::dam_break::SurgeFront;
use sph::scenes::spec::SceneSpec;
use sph::scenes::Scene;

/// The built-in scene `name`, parsed.
pub fn scene(name: &str) -> SceneSpec {
    toml::from_str(builtin(name).expect("built-in scene")).expect("built-in scene parses")
}

/// Rows of a reference CSV in `tests/data/` (lines starting with `#` and the header skipped).
pub fn reference_csv(name: &str) -> Vec<Vec<f64>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/").to_string() + name;
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').map(|v| v.trim().parse().unwrap()).collect())
        .collect()
}

/// Linear interpolation in a table of `(x, y)` rows sorted by `x`.
pub fn interpolate(table: &[(f64, f64)], x: f64) -> f64 {
    let k = table
        .iter()
        .position(|&(tx, _)| tx >= x)
        .unwrap_or(table.len() - 1)
        .max(1);
    let ((x0, y0), (x1, y1)) = (table[k - 1], table[k]);
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// Points `(x, y)`.
pub type Series = Vec<(f64, f64)>;

/// Runs a dam-break scene (a = 0.1 m) to T = t sqrt(g/a) = 2.6 and compares its surge front
/// with Martin & Moyce (1952): `(T, relative error)` at the data's times in [0.5, 2.5], and
/// the front history `(T, x/a)`.
pub fn surge_front_errors(scene: &mut Scene) -> (Series, Series) {
    let (a, g) = (0.1, 9.81);
    let measure = SurgeFront {
        a,
        height: a,
        dx: scene.dx,
        g,
    };
    let mut history: Vec<(f64, f64)> = Vec::new();
    let t_end = 2.6 / (g / a).sqrt();
    scene
        .sim
        .run_until(t_end, |sim, _| {
            history.push((
                measure.dimensionless_time(sim.time()),
                measure.front(&sim.particles),
            ))
        })
        .unwrap();
    let data: Vec<(f64, f64)> = reference_csv("martin_moyce_square_column_surge_front.csv")
        .iter()
        .map(|r| (r[0], r[1]))
        .collect();
    let errors = data
        .iter()
        .filter(|(t, _)| (0.5..=2.5).contains(t))
        .map(|&(t, x)| (t, (interpolate(&history, t) - x) / x))
        .collect();
    (errors, history)
}
