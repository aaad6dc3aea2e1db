//! What the graph stage relies on, checked before it runs so that its errors are the
//! check's: an equation of state `p = ...` that reads only `rho` and parameters and can be
//! differentiated by `rho` (or, for a scheme that evolves `p` by a rate, scalar parameters
//! `c0` and `rho0`); equations only for `rho`, `p` and auxiliary fields; `body_force` only in
//! rate terms; and a momentum equation `d(u)/dt += ...`. Asked only of a block without other
//! errors, where no term was dropped.

use super::checked::{Equation, RateTerm};
use super::expr::Checker;
use super::typed::TKind;
use crate::builtins::{Func, Shape, Storage};
use crate::syntax::SchemeDef;

/// The equations and rates as the graph stage needs them: an equation of state of `rho` and
/// parameters that can be differentiated (or an evolved pressure with `c0` and `rho0`),
/// equations only for fields that are not evolved, no body force outside rate terms, and a
/// momentum equation.
pub(super) fn check_lowering(
    c: &mut Checker<'_>,
    def: &SchemeDef,
    equations: &[Equation],
    rates: &[RateTerm],
) {
    let evolves_p = super::checked::evolves_pressure(rates);
    match equations.iter().find(|e| e.target == Storage::P) {
        Some(eq) => {
            let reads_more = eq.expr.any(&c.pairs, &|k| match k {
                TKind::Field(s, _) => *s != Storage::Rho,
                TKind::Pair(_) | TKind::UserPair(_) | TKind::BodyForce | TKind::Global(_) => true,
                TKind::Call(f, _) => *f == Func::SumJ,
                _ => false,
            });
            if reads_more {
                c.diag.error_range(
                    eq.expr.span,
                    eq.expr.last,
                    "the equation of state may depend only on `rho` and parameters",
                );
            } else {
                let mut g = crate::graph::Graph::default();
                let eos = g.lower(&eq.expr, &c.pairs);
                if g.derivative_rho(eos).is_none() {
                    c.diag.error_range(
                        eq.expr.span,
                        eq.expr.last,
                        "cannot differentiate this equation of state (use + - * /, pow, exp, ln, tanh, sqrt)",
                    );
                }
            }
        }
        None if evolves_p => {
            let scalar = |name: &str| {
                c.params
                    .iter()
                    .any(|p| p.name == name && p.shape == Shape::Scalar)
            };
            if !scalar("c0") || !scalar("rho0") {
                c.diag.error(
                    def.name.span(),
                    "a scheme that evolves `p` by `d(p)/dt` needs scalar parameters `c0` (sound speed, for the time step) and `rho0` (reference density, for the initial state)",
                );
            }
        }
        None => c.diag.error(
            def.name.span(),
            "no equation of state: add `p = ...` as a function of `rho` and parameters (or evolve the pressure with `d(p)/dt += ...`)",
        ),
    }
    for e in equations.iter().filter(|e| e.target != Storage::P) {
        if !matches!(e.target, Storage::Rho | Storage::Aux(_)) {
            c.diag.error_range(
                e.expr.span,
                e.expr.last,
                format!(
                    "`{}` evolves by its rate; only `rho`, `p` and auxiliary fields may be given by equations",
                    e.target.name()
                ),
            );
        } else if e.expr.any(&c.pairs, &|k| matches!(k, TKind::BodyForce)) {
            c.diag.error_range(
                e.expr.span,
                e.expr.last,
                "`body_force` belongs in rate terms, not in a field equation",
            );
        }
    }
    if !rates.iter().any(|r| r.field == Storage::U) {
        c.diag.error(
            def.name.span(),
            "no momentum equation: add terms `d(u)/dt += ...`",
        );
    }
}
