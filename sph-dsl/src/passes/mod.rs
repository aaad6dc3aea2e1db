//! Optimisation passes over the lowered graph ([`Lowered`]), run in order between the graph
//! and the plan stages. Each is a named rewrite that keeps every root's value; the folding,
//! sharing and hoisting that hash-consing does as nodes are built ([`crate::graph`]) come
//! before them.
//!
//! | pass | rewrite |
//! | --- | --- |
//! | `strength_reduction` | scalar factors out of dot products, `dot(dx, dx) -> r2`: `dot(dx_ij, gradW_ij) = dot(dx, dx F) -> F r2` (one multiplication for `3D - 1` flops) |
//!
//! Where a value is read from rather than what is computed is the emitter's: a pair loop
//! that reads the volume `V = m / rho` computes it once per particle before the loop and
//! reads that column per pair (`emit/rates.rs`, `pair_loop`): N divisions instead of one or
//! two per pair, the same quotient, so the same bits.

pub(crate) mod rebuild;
mod strength;

use crate::lowering::Lowered;

pub use rebuild::rebuild;

/// One pass: its name (for `sph explain --stage graph` and the tests) and its rewrite.
pub struct Pass {
    pub name: &'static str,
    pub run: fn(&mut Lowered),
}

/// The passes `compile` runs, in order.
pub const PASSES: &[Pass] = &[Pass {
    name: "strength_reduction",
    run: strength::run,
}];

/// Runs every pass of [`PASSES`] on `lowered`; returns their names.
pub fn run_all(lowered: &mut Lowered) -> Vec<&'static str> {
    PASSES
        .iter()
        .map(|p| {
            (p.run)(lowered);
            p.name
        })
        .collect()
}
