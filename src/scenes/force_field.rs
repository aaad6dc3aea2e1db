//! The scene's position-dependent body force: `fluid.force = [fx, fy]` (`[fx, fy, fz]` in
//! 3D), expressions of `x`, `y` (`z`), `t`, and optionally `fluid.force_potential = "phi"`,
//! its potential per unit mass
//! (`f = -grad phi`), which lets the energy check and `sph_runtime::energy` count the work
//! the force does (a central force `f = -k r` has `phi = k (x^2 + y^2) / 2`).
//!
//! A potential that does not belong to the force is refused before anything runs: at every
//! fluid particle at `t = 0`, `-grad phi` by central differences (step `dx / 1000`) must
//! match `f` to `1e-4` of the largest `|f|` there, else the error names
//! `fluid.force_potential` and the first point where they differ.

use super::bodies::VectorExpr;
use super::SceneError;
use crate::expr::Expr;
use sph_runtime::force_field::ForceField;
use sph_runtime::{Particles, Vector};
use std::collections::BTreeMap;

/// `fluid.force` with its potential, if given.
#[derive(Debug)]
pub struct ForceExpr<const D: usize> {
    force: VectorExpr<D>,
    potential: Option<Expr>,
}

impl<const D: usize> ForceExpr<D> {
    /// Parses `force` (at `fluid.force`) and `potential` (at `fluid.force_potential`).
    pub fn parse(
        force: &[String],
        potential: Option<&String>,
        constants: &BTreeMap<String, f64>,
    ) -> Result<Self, SceneError> {
        let force = VectorExpr::parse(force, "fluid.force", constants)?;
        let potential = potential
            .map(|text| {
                let names = [&super::components::AXES[..D], &["t"]].concat();
                Expr::parse(text, &names, constants).map_err(|e| {
                    SceneError::new("fluid.force_potential", e.message).at_offset(e.offset)
                })
            })
            .transpose()?;
        Ok(Self { force, potential })
    }
}

impl<const D: usize> ForceField<D> for ForceExpr<D> {
    fn force(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        self.force.at(x, t)
    }
    fn potential(&self, x: &Vector<D>, t: f64) -> Option<f64> {
        let mut v = [0.0; 4];
        v[..D].copy_from_slice(x.as_slice());
        v[D] = t;
        self.potential.as_ref().map(|e| e.eval(&v[..=D]))
    }
}

/// Checks `-grad phi = f` for `field` at the fluid particles of `p` at `t = 0` (see the
/// module docs; nothing to check for a field without a potential). `dx` sets the step.
pub fn check_potential<const D: usize>(
    field: &dyn ForceField<D>,
    p: &Particles<D>,
    dx: f64,
) -> Result<(), SceneError> {
    let Some(first) = p.fluid().next() else {
        return Ok(());
    };
    if field.potential(&p.x[first], 0.0).is_none() {
        return Ok(());
    }
    let step = 1e-3 * dx;
    let phi = |x: Vector<D>| field.potential(&x, 0.0).unwrap_or(f64::NAN);
    let scale = p
        .fluid()
        .map(|i| field.force(&p.x[i], 0.0).norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    for i in p.fluid() {
        let x = p.x[i];
        let minus_grad = -Vector::<D>::from_fn(|k, _| {
            let mut e = Vector::<D>::zeros();
            e[k] = step;
            (phi(x + e) - phi(x - e)) / (2.0 * step)
        });
        let f = field.force(&x, 0.0);
        let miss = (minus_grad - f).norm();
        if miss.is_nan() || miss > 1e-4 * scale {
            return Err(SceneError::new(
                "fluid.force_potential",
                format!(
                    "is not the potential of `fluid.force`: at {} -grad phi = {} but the force is {}",
                    fixed(&x), sci(&minus_grad), sci(&f)
                ),
            ));
        }
    }
    Ok(())
}

/// `(x, y)` with six decimals.
fn fixed<const D: usize>(x: &Vector<D>) -> String {
    let c: Vec<String> = x.iter().map(|c| format!("{c:.6}")).collect();
    format!("({})", c.join(", "))
}

/// `(x, y)` in scientific notation with six decimals.
fn sci<const D: usize>(x: &Vector<D>) -> String {
    let c: Vec<String> = x.iter().map(|c| format!("{c:.6e}")).collect();
    format!("({})", c.join(", "))
}
