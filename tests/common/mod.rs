//! Helpers shared by the integration tests.
#![allow(dead_code)]

use sph::scenes::builtin::builtin;
use sph::scenes::spec::SceneSpec;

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
