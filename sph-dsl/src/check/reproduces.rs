//! `reproduces: ORDER(FIELD) in EFFECTS;`: the consistency a block claims for some of its
//! effects, which the generated checks then hold them to (`sph check`).
//!
//! The claim says each listed effect is exact, on any particle arrangement, for any `FIELD`
//! of that order in space while the other fields are uniform: for `constant` the effect's
//! terms are zero, for `linear` (`f0 + G x`) they take one value at every particle with a
//! full neighbourhood. The checks set no body force. `FIELD` is an evolved field: `rho`, `u`,
//! or `p` where the block evolves it (`d(p)/dt`); a pressure given by the equation of state
//! follows `rho`, and a computed field (`grad_rho = ...`, a summation density) cannot be set.
//!
//! Errors, each on its token: an unknown order, a field that is not evolved, an unknown
//! effect, an effect listed twice, and a second claim of the same order and field.

use super::checked::{Effects, Equation, FieldInfo, RateTerm};
use crate::builtins::Storage;
use crate::diagnostics::{did_you_mean, Diagnostics};
use crate::syntax::Item;

/// The spatial order of a claimed field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    Constant,
    Linear,
}

impl Order {
    pub const ALL: [(&'static str, Order); 2] =
        [("constant", Order::Constant), ("linear", Order::Linear)];

    /// The name a block writes (from [`Order::ALL`]).
    pub fn name(self) -> &'static str {
        Order::ALL.iter().find(|o| o.1 == self).map_or("", |o| o.0)
    }
}

/// One checked claim.
#[derive(Clone, Debug, PartialEq)]
pub struct Reproduces {
    pub order: Order,
    /// `rho`, `u` or `p`.
    pub field: &'static str,
    pub effects: Vec<String>,
}

/// The block's `reproduces` items, checked against its fields, rates and effects.
pub fn claims(
    items: &[Item],
    fields: &[FieldInfo],
    equations: &[Equation],
    rates: &[RateTerm],
    effects: &Effects,
    diag: &mut Diagnostics,
) -> Vec<Reproduces> {
    let evolves_p = super::checked::evolves_pressure(rates);
    let mut out: Vec<Reproduces> = Vec::new();
    for item in items {
        let Item::Reproduces {
            order,
            field,
            effects: named,
        } = item
        else {
            continue;
        };
        let o = order.to_string();
        let order_ok = Order::ALL.iter().find(|k| k.0 == o).map(|k| k.1);
        if order_ok.is_none() {
            let known = Order::ALL.map(|k| k.0);
            let hint = did_you_mean(&o, known);
            diag.error(
                order.span(),
                format!("no order `{o}` a block can claim: `constant` or `linear`{hint}"),
            );
        }
        let f = field.to_string();
        let storage = fields.iter().find(|d| d.name == f).map(|d| d.storage);
        let computed = storage.is_some_and(|s| equations.iter().any(|e| e.target == s));
        let field_ok = match storage {
            Some(Storage::P) if !evolves_p => {
                diag.error(
                    field.span(),
                    "`p` follows `rho` by the equation of state in this block: claim it of `rho`",
                );
                None
            }
            Some(_) if computed => {
                diag.error(
                    field.span(),
                    format!("`{f}` is computed from other fields (`{f} = ...`), so a check cannot set it: claim an evolved field (`rho`, `u`, or `p` where the block evolves it)"),
                );
                None
            }
            Some(Storage::Rho) => Some("rho"),
            Some(Storage::U) => Some("u"),
            Some(Storage::P) => Some("p"),
            Some(_) => {
                diag.error(
                    field.span(),
                    format!("`{f}` is computed from other fields, so a check cannot set it: claim an evolved field (`rho`, `u`, or `p` where the block evolves it)"),
                );
                None
            }
            None => {
                let names: Vec<String> = fields.iter().map(|d| d.name.to_string()).collect();
                let hint = did_you_mean(&f, names.iter().map(String::as_str));
                diag.error(field.span(), format!("no field `{f}` in this block{hint}"));
                None
            }
        };
        let mut listed: Vec<String> = Vec::new();
        for e in named {
            let s = e.to_string();
            if effects.index(&s).is_none() {
                let names: Vec<&str> = effects.decls.iter().map(|d| d.name.as_str()).collect();
                let hint = did_you_mean(&s, names.iter().copied());
                diag.error(e.span(), format!("no effect `{s}` in this scheme{hint}"));
            } else if listed.contains(&s) {
                diag.error(e.span(), format!("effect `{s}` is listed twice"));
            } else {
                listed.push(s);
            }
        }
        let (Some(order_v), Some(field_v)) = (order_ok, field_ok) else {
            continue;
        };
        if out.iter().any(|c| c.order == order_v && c.field == field_v) {
            diag.error(
                order.span(),
                format!("`reproduces: {o}({f})` is given twice: list every effect in one item"),
            );
            continue;
        }
        out.push(Reproduces {
            order: order_v,
            field: field_v,
            effects: listed,
        });
    }
    out
}
