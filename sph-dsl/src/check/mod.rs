//! Stage 2, check: every name resolved, every expression given a shape (scalar or vector), a
//! locality (constant, particle `i`, neighbour `j`, pair `ij`) and, where declared, a physical
//! unit. Errors are collected with spans; an expression with an error is dropped so that it
//! causes no follow-up errors.
//!
//! Rules a user meets:
//! - outside `sum_j(...)` only constants and `i` values appear (`rho_i`, or bare `rho`); inside,
//!   values say whose they are (`rho_i`, `rho_j`, `W_ij`); sums do not nest;
//! - `+`/`-` need equal shapes and units; two vectors multiply only through `dot`;
//! - each rate term of `d(F)/dt` has the shape of `F` and the unit of `F` per second;
//! - every declared field that a term reads is defined by an equation or a rate.
//!
//! [`check`] takes the block in steps, each over the whole block, so that a term may use a
//! name declared below it: the declarations (`kernel:`, `param`, `field`), the pair
//! definitions (each after those it reads, `pair_order.rs`), then the terms item by item
//! (equations, rates, `after_step` updates, `d(x)/dt`, `conserves:`, `limit`), the kernel
//! ([`kernel`]), the fields read but never defined, the effects (`effects.rs`), the
//! consistency claims (`reproduces.rs`), what the
//! graph stage relies on (`lowering.rs`) and the parameters nothing reads. The expression
//! checker (`expr.rs`) turns each expression into a [`Typed`] tree (`typed.rs`); the result
//! is a [`Checked`] scheme (`checked.rs`).

mod checked;
mod effects;
mod expr;
pub mod kernel;
mod lowering;
mod pair_order;
mod reproduces;
mod typed;

pub use crate::units::{integer_power, MAX_INTEGER_POWER};
pub use checked::{
    evolves_pressure, Checked, Conserved, EffectDecl, Effects, Equation, FieldInfo, Limit,
    LimitKind, ParamInfo, RateTerm,
};
pub use reproduces::{Order, Reproduces};
pub use typed::{TKind, Typed};

use crate::builtins::{AuxName, Locality, PairTerm, Shape, Storage};
use crate::diagnostics::{did_you_mean, Diagnostics};
use crate::syntax::{Decl, Expr, Item, KernelSpec, SchemeDef};
use crate::units::Unit;
use effects::{check_effects, check_variant_count, once_per_rate};
use expr::{Checker, Context};
use lowering::check_lowering;
use proc_macro2::Span;
use std::collections::{BTreeMap, BTreeSet};
use syn::Ident;

/// Names the runtime defines, which a block can neither declare nor assign.
const BUILTIN_NAMES: [&str; 10] = [
    "x",
    "V",
    "m",
    "ug",
    "fluid",
    "h",
    "d",
    "pi",
    "body_force",
    "W0",
];

/// The dimensions a block is checked for when it does not say (`dimensions: ...;`).
pub const DEFAULT_DIMENSIONS: [u8; 2] = [2, 3];

/// Checks a parsed scheme in each of the dimensions it is declared for; `None` when any
/// error was recorded in `diag`.
///
/// The whole check runs once per dimension, since the units of `V`, `m`, `W` and `gradW`
/// depend on it: the first dimension's errors are reported as they are, and only a block
/// clean in it is checked in the others, whose errors then depend on the dimension and say
/// which (`in 3D: ...`).
pub fn check(def: &SchemeDef, diag: &mut Diagnostics) -> Option<Checked> {
    let dims = dimensions(def, diag);
    let mut checked = check_in(def, diag, dims[0])?;
    for &d in &dims[1..] {
        let mut other = Diagnostics::default();
        if check_in(def, &mut other, d).is_none() {
            diag.absorb(
                other,
                &format!(
                    "in {d}D (the block is checked for {}; `dimensions: ...;` says which): ",
                    dims_text(&dims)
                ),
            );
        }
    }
    for &d in &dims {
        if checked.kernel.lowered.sigma[d as usize - 1] == 0.0 {
            let span = def
                .items
                .iter()
                .find_map(|i| match i {
                    Item::Kernel { spec, .. } => Some(spec.name.span()),
                    Item::KernelItem(k) => Some(k.name.span()),
                    _ => None,
                })
                .unwrap_or_else(|| def.name.span());
            diag.error(
                span,
                format!(
                    "kernel `{}` has no normalisation in {d}D (`sigma_{d}`), and the block is checked for {}: give the kernel `sigma_{d}`, or the block `dimensions:` without {d}",
                    checked.kernel.lowered.name,
                    dims_text(&dims)
                ),
            );
        }
    }
    if !diag.is_empty() {
        return None;
    }
    checked.dimensions = dims;
    Some(checked)
}

/// `2D and 3D`, `2D`.
fn dims_text(dims: &[u8]) -> String {
    let names: Vec<String> = dims.iter().map(|d| format!("{d}D")).collect();
    match names.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        _ => names.join(""),
    }
}

/// The block's `dimensions:` item (at most one, each number once), in increasing order, or
/// [`DEFAULT_DIMENSIONS`]; errors go to `diag` and leave the numbers that were valid.
fn dimensions(def: &SchemeDef, diag: &mut Diagnostics) -> Vec<u8> {
    let mut found: Option<Vec<u8>> = None;
    for item in &def.items {
        let Item::Dimensions { dims, span } = item else {
            continue;
        };
        if found.is_some() {
            diag.error(
                *span,
                "`dimensions` is given twice: list them all in one item",
            );
            continue;
        }
        let mut list = Vec::new();
        for &(d, span) in dims {
            if list.contains(&d) {
                diag.error(span, format!("{d} is listed twice in `dimensions`"));
            } else {
                list.push(d);
            }
        }
        list.sort_unstable();
        found = Some(list);
    }
    found.unwrap_or_else(|| DEFAULT_DIMENSIONS.to_vec())
}

/// The check in `dim` space dimensions.
fn check_in(def: &SchemeDef, diag: &mut Diagnostics, dim: u8) -> Option<Checked> {
    let mut c = Checker::new(diag, broken_names(def), dim);
    // Declarations first, so that terms may use names declared below them.
    let kernel = declarations(&mut c, def);
    let stub_params: Vec<(Ident, bool)> = c
        .params
        .iter()
        .map(|p| (p.name.clone(), p.shape == Shape::Vector))
        .collect();
    c.diag.record_stub_params(&stub_params);
    pair_definitions(&mut c, def);
    let terms = terms(&mut c, def);
    let kernel = kernel::resolve(def, kernel.as_ref(), c.diag);
    if !terms.drift && !def.broken_mentions("x", &["d"]) {
        c.diag.error(def.name.span(), "missing `d(x)/dt = u;`");
    }
    undefined_reads(&mut c, def, &terms.defined);
    let effects = check_effects(&mut c, def);
    let all_terms: Vec<&RateTerm> = terms.rates.iter().chain(&terms.after_step).collect();
    check_variant_count(c.diag, def, &effects, &all_terms, &c.pairs);
    let reproduces = reproduces::claims(
        &def.items,
        &c.fields,
        &terms.equations,
        &terms.rates,
        &effects,
        c.diag,
    );
    // What the lowering relies on, asked only of a block without other errors (a term dropped
    // for an error would otherwise look missing).
    if c.diag.is_empty() {
        check_lowering(&mut c, def, &terms.equations, &terms.rates);
    }
    // Only a block without other errors is asked: a term dropped for an error reads nothing.
    if c.diag.is_empty() {
        unread_params(&mut c, def);
    }
    if !c.diag.is_empty() {
        return None;
    }
    Some(Checked {
        attrs: def.attrs.clone(),
        vis: def.vis.clone(),
        name: def.name.clone(),
        kernel: kernel?,
        params: c.params,
        fields: c.fields,
        pairs: c.pairs,
        equations: terms.equations,
        rates: terms.rates,
        after_step: terms.after_step,
        effects,
        conserves: terms.conserves,
        reproduces,
        limits: terms.limits,
        dimensions: vec![dim],
    })
}

/// What a declaration that did not parse would have declared (`c0` of a broken `param` item,
/// `rho` and `rho_i` of a broken `field` item): already reported, so their uses are silent.
fn broken_names(def: &SchemeDef) -> BTreeSet<String> {
    def.broken
        .iter()
        .filter(|b| ["param", "field", "pair"].contains(&b.head.as_str()))
        .flat_map(|b| b.names.iter())
        .flat_map(|n| {
            [
                n.clone(),
                format!("{n}_i"),
                format!("{n}_j"),
                format!("{n}_ij"),
            ]
        })
        .collect()
}

/// Records the block's `param` and `field` declarations in `c` and returns its `kernel:` item,
/// if it has one (a second is an error).
fn declarations(c: &mut Checker<'_>, def: &SchemeDef) -> Option<KernelSpec> {
    let mut kernel: Option<KernelSpec> = None;
    // Each declared name, and whether it is a field.
    let mut declared: BTreeMap<String, bool> = BTreeMap::new();
    for item in &def.items {
        match item {
            Item::Kernel { spec, span } => {
                if kernel.is_some() {
                    c.diag.error(*span, "the kernel is given twice");
                }
                kernel = Some(spec.clone());
            }
            Item::KernelItem(_) => {}
            Item::Params(decls) | Item::Fields(decls) => {
                let is_field = matches!(item, Item::Fields(_));
                for d in decls {
                    declare(c, d, is_field, &mut declared);
                }
            }
            _ => {}
        }
    }
    kernel
}

/// Records one declaration, a field if `is_field` and a parameter otherwise; `declared` holds
/// the names declared so far (true for a field). A built-in or already declared name is an
/// error.
fn declare(c: &mut Checker<'_>, d: &Decl, is_field: bool, declared: &mut BTreeMap<String, bool>) {
    let s = d.name.to_string();
    if BUILTIN_NAMES.contains(&s.as_str()) {
        c.diag.error(
            d.name.span(),
            format!("`{s}` is built in and cannot be declared"),
        );
        return;
    }
    if let Some(&was_field) = declared.get(&s) {
        let kind = if was_field { "a field" } else { "a parameter" };
        c.diag.error(
            d.name.span(),
            format!("duplicate definition: `{s}` is already declared as {kind}"),
        );
        return;
    }
    declared.insert(s.clone(), is_field);
    let unit = c.unit(d);
    let shape = if d.vector {
        Shape::Vector
    } else {
        Shape::Scalar
    };
    if is_field {
        declare_field(c, d, shape, unit);
    } else {
        c.params.push(ParamInfo {
            name: d.name.clone(),
            shape,
            unit,
        });
    }
}

/// Records field `d`: a runtime field (`rho`, `p`, `u`) if it has the runtime's shape (an
/// error otherwise), any other an auxiliary field.
fn declare_field(c: &mut Checker<'_>, d: &Decl, shape: Shape, unit: Option<Unit>) {
    let s = d.name.to_string();
    match Storage::DECLARABLE.iter().find(|f| f.0 == s) {
        Some(&(_, storage, want)) if want == shape => c.fields.push(FieldInfo {
            name: d.name.clone(),
            storage,
            shape,
            unit,
        }),
        Some(&(_, _, want)) => c.diag.error(
            d.name.span(),
            format!(
                "field `{s}` is {} in the runtime: declare it {}",
                want.name(),
                if want == Shape::Vector {
                    "with `vec`"
                } else {
                    "without `vec`"
                }
            ),
        ),
        // Any other field is auxiliary: defined by an equation, stored per particle in the
        // runtime's auxiliary columns.
        None => match AuxName::new(&s) {
            Some(name) => c.fields.push(FieldInfo {
                name: d.name.clone(),
                storage: Storage::Aux(name),
                shape,
                unit,
            }),
            None => c.diag.error(
                d.name.span(),
                format!(
                    "the name of an auxiliary field may have at most {} characters",
                    AuxName::MAX
                ),
            ),
        },
    }
}

/// Pair definitions, each after those it reads (any order in the block); a cycle is reported
/// as recursion, and a definition with an error is poisoned: its uses are silent.
fn pair_definitions(c: &mut Checker<'_>, def: &SchemeDef) {
    let pair_defs = pair_names(c, def);
    let names: Vec<String> = pair_defs.iter().map(|p| p.0.to_string()).collect();
    let exprs: Vec<&Expr> = pair_defs.iter().map(|p| p.1).collect();
    let ordered = pair_order::pair_order(&names, &exprs);
    for cycle in &ordered.cycles {
        let chain: Vec<String> = cycle
            .iter()
            .chain(cycle.first())
            .map(|&k| format!("`{}`", names[k]))
            .collect();
        let first = pair_defs[cycle[0]].0;
        let message = if cycle.len() == 1 {
            format!("recursive pair definition: `{first}` is defined through itself")
        } else {
            format!(
                "recursive pair definitions: {} (each is defined through the next)",
                chain.join(" -> ")
            )
        };
        c.diag.error(first.span(), message);
        c.poisoned.extend(cycle.iter().map(|&k| names[k].clone()));
    }
    for &k in &ordered.order {
        let (name, expr) = pair_defs[k];
        match c.expr(expr, Context::PairDef, false) {
            Some(t) => c.pairs.push((name.clone(), t)),
            None => {
                c.poisoned.insert(name.to_string());
            }
        }
    }
}

/// The block's `pair name_ij = ...` definitions whose names are allowed: named `..._ij`,
/// not built in (a redefinition is poisoned), each defined once.
fn pair_names<'d>(c: &mut Checker<'_>, def: &'d SchemeDef) -> Vec<(&'d Ident, &'d Expr)> {
    let mut pair_defs: Vec<(&Ident, &Expr)> = Vec::new();
    for item in &def.items {
        if let Item::Pair { name, expr } = item {
            let s = name.to_string();
            if !s.ends_with("_ij") {
                c.diag.error(
                    name.span(),
                    format!("a pair value is named `..._ij`: rename `{s}` to `{s}_ij`"),
                );
                continue;
            }
            let base = &s[..s.len() - 3];
            if PairTerm::registry(c.dim).iter().any(|p| p.0 == s) || c.field(base).is_some() {
                let what = if c.field(base).is_some() {
                    format!(" (`{base}_i - {base}_j`)")
                } else {
                    String::new()
                };
                c.diag.error(
                    name.span(),
                    format!("`{s}` is built in{what} and cannot be redefined"),
                );
                c.poisoned.insert(s);
                continue;
            }
            if pair_defs.iter().any(|p| *p.0 == s) {
                c.diag.error(
                    name.span(),
                    format!("duplicate definition: `{s}` is already defined"),
                );
                continue;
            }
            pair_defs.push((name, expr));
        }
    }
    pair_defs
}

/// What the block's terms and claims define, as [`terms`] collects them.
#[derive(Default)]
struct Terms {
    equations: Vec<Equation>,
    rates: Vec<RateTerm>,
    after_step: Vec<RateTerm>,
    /// Each field given an equation or a rate, and where.
    defined: BTreeMap<Storage, Span>,
    /// The fields each effect already adds a term to: an effect may act on several fields,
    /// but a second term of one effect on the same rate is refused (it would silently double
    /// it).
    effect_terms: Vec<(String, String)>,
    /// Whether the block has its `d(x)/dt = ...` item.
    drift: bool,
    conserves: Vec<Conserved>,
    /// The names the `conserves` item lists (`none` included): empty until there is one.
    conserves_seen: Vec<String>,
    limits: Vec<Limit>,
}

/// Checks the block's equations, rates, `after_step` updates, `d(x)/dt`, `conserves` and
/// `limit` items, in the block's order.
fn terms(c: &mut Checker<'_>, def: &SchemeDef) -> Terms {
    let mut terms = Terms::default();
    for item in &def.items {
        match item {
            Item::Equation { target, expr } => terms.equation(c, target, expr),
            Item::Rate {
                effect,
                field,
                expr,
            } => terms.rate(c, effect.as_ref(), field, expr),
            Item::AfterStep {
                effect,
                field,
                expr,
            } => terms.after_step(c, effect.as_ref(), field, expr),
            Item::Conserves(names) => terms.conserves(c, names),
            Item::Limit { kind, expr } => terms.limit(c, kind, expr),
            Item::Drift { expr, .. } => terms.drift(c, expr),
            _ => {}
        }
    }
    terms
}

impl Terms {
    /// `target = expr`: a declared field, not yet defined, given a value of its shape and unit.
    fn equation(&mut self, c: &mut Checker<'_>, target: &Ident, expr: &Expr) {
        let s = target.to_string();
        let Some(f) = c.fields.iter().find(|f| f.name == s).cloned() else {
            if c.poisoned.contains(&s) {
                return;
            }
            if c.params.iter().any(|p| p.name == s) {
                c.diag.error(target.span(), format!("`{s}` is a parameter: it is set when the scheme is built and cannot be assigned"));
            } else if BUILTIN_NAMES.contains(&s.as_str()) {
                c.diag.error(
                    target.span(),
                    format!("`{s}` is built in and cannot be assigned"),
                );
            } else {
                let names: Vec<String> = c.fields.iter().map(|f| f.name.to_string()).collect();
                let hint = did_you_mean(&s, names.iter().map(|n| n.as_str()));
                c.diag
                    .error(target.span(), format!("no field `{s}` is declared{hint}"));
            }
            return;
        };
        if self.defined.contains_key(&f.storage) {
            c.diag.error(
                target.span(),
                format!("duplicate definition: `{s}` already has an equation or a rate"),
            );
            return;
        }
        self.defined.insert(f.storage, target.span());
        if let Some(t) = c.expr(expr, Context::Particle, false) {
            if c.expect(&t, f.shape, f.unit, &format!("`{s}`")) {
                self.equations.push(Equation {
                    target: f.storage,
                    expr: t,
                });
            }
        }
    }

    /// `[effect NAME:] d(field)/dt += expr`: a term of a declared, evolved field (not `x`, not
    /// auxiliary, without an equation) in the field's unit per second, at most one per effect.
    fn rate(&mut self, c: &mut Checker<'_>, effect: Option<&Ident>, field: &Ident, expr: &Expr) {
        let s = field.to_string();
        if s == "x" {
            c.diag.error(
                field.span(),
                "positions move with the velocity: write `d(x)/dt = u;`",
            );
            return;
        }
        let Some(f) = c.fields.iter().find(|f| f.name == s).cloned() else {
            if c.poisoned.contains(&s) {
                return;
            }
            let names: Vec<String> = c.fields.iter().map(|f| f.name.to_string()).collect();
            let hint = did_you_mean(&s, names.iter().map(|n| n.as_str()));
            let msg = if c.params.iter().any(|p| p.name == s) {
                format!("rate for a parameter: `{s}` is a parameter, set when the scheme is built; only fields have rates")
            } else if BUILTIN_NAMES.contains(&s.as_str()) {
                format!(
                    "rate for a built-in value: `{s}` is computed by the runtime and has no rate"
                )
            } else if !hint.is_empty() || names.is_empty() {
                format!("rate for an undeclared field: no field `{s}` is declared{hint}")
            } else {
                let list = names
                    .iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ");
                format!("rate for an undeclared field: no field `{s}` is declared (declared fields: {list})")
            };
            c.diag.error(field.span(), msg);
            return;
        };
        if let Storage::Aux(name) = f.storage {
            c.diag.error(
                field.span(),
                format!("`{name}` is an auxiliary field: give it an equation `{name} = ...` (only `rho`, `p` and `u` are evolved by rates)"),
            );
            return;
        }
        if let Some(e) = effect {
            if !once_per_rate(c, &mut self.effect_terms, e, &format!("d({s})/dt")) {
                return;
            }
        }
        match self.defined.get(&f.storage) {
            Some(_) if self.equations.iter().any(|e| e.target == f.storage) => {
                c.diag.error(
                    field.span(),
                    format!("`{s}` already has an equation: it cannot also have a rate"),
                );
                return;
            }
            _ => {
                self.defined.insert(f.storage, field.span());
            }
        }
        if let Some(t) = c.expr(expr, Context::Rate, false) {
            // A declared unit has exponents within +-127, so this only fails at -128.
            let unit = f.unit.and_then(|u| u.checked_div(Unit::TIME));
            if c.expect(&t, f.shape, unit, &format!("a term of d({s})/dt")) {
                self.rates.push(RateTerm {
                    effect: effect.map(|e| e.to_string()),
                    field: f.storage,
                    expr: t,
                });
            }
        }
    }

    /// `[effect NAME:] after_step x += expr`: a position update, a vector length, at most one
    /// per effect.
    fn after_step(
        &mut self,
        c: &mut Checker<'_>,
        effect: Option<&Ident>,
        field: &Ident,
        expr: &Expr,
    ) {
        if field != "x" {
            c.diag.error(
                field.span(),
                "only positions are updated after a step: write `after_step x += ...;`",
            );
            return;
        }
        if let Some(e) = effect {
            if !once_per_rate(c, &mut self.effect_terms, e, "the position update") {
                return;
            }
        }
        if let Some(t) = c.expr(expr, Context::AfterStep, false) {
            if c.expect(&t, Shape::Vector, Some(Unit::LENGTH), "a position update") {
                self.after_step.push(RateTerm {
                    effect: effect.map(|e| e.to_string()),
                    field: Storage::X,
                    expr: t,
                });
            }
        }
    }

    /// `conserves: q, ...;` (or `conserves: none;`): once per block, each a known quantity
    /// listed once.
    fn conserves(&mut self, c: &mut Checker<'_>, names: &[Ident]) {
        if !self.conserves_seen.is_empty() {
            c.diag.error(
                names[0].span(),
                "`conserves` is given twice: list every quantity in one item",
            );
            return;
        }
        for n in names {
            let s = n.to_string();
            if s == "none" && names.len() == 1 {
                self.conserves_seen.push(s);
                continue;
            }
            match Conserved::ALL.iter().find(|q| q.0 == s) {
                Some(_) if self.conserves_seen.contains(&s) => {
                    c.diag.error(n.span(), format!("`{s}` is listed twice"))
                }
                Some(&(_, q)) => {
                    self.conserves_seen.push(s);
                    self.conserves.push(q);
                }
                None => {
                    let known = Conserved::ALL.map(|q| q.0);
                    let hint = did_you_mean(&s, known.iter().copied());
                    c.diag.error(
                        n.span(),
                        format!("no conserved quantity `{s}` (a block may say it conserves {}, or `none` alone){hint}", known.join(", ")),
                    );
                }
            }
        }
    }

    /// `limit KIND: expr;`: a known kind, given once, whose value is a run constant in the
    /// kind's unit. The parameters it reads are recorded with it, but do not count as read.
    fn limit(&mut self, c: &mut Checker<'_>, kind: &Ident, expr: &Expr) {
        let s = kind.to_string();
        let Some(&(_, k)) = LimitKind::ALL.iter().find(|l| l.0 == s) else {
            let known = LimitKind::ALL.map(|l| l.0);
            let hint = did_you_mean(&s, known.iter().copied());
            c.diag.error(
                kind.span(),
                format!(
                    "no time-step limit `{s}` (a block may set: {}){hint}",
                    known.join(", ")
                ),
            );
            return;
        };
        if self.limits.iter().any(|l| l.kind == k) {
            c.diag
                .error(kind.span(), format!("`limit {s}` is given twice"));
            return;
        }
        let before = c.param_reads.clone();
        let Some(t) = c.expr(expr, Context::Particle, false) else {
            return;
        };
        if t.loc != Locality::Const {
            c.diag.error_range(
                t.span,
                t.last,
                format!("`limit {s}` is a constant of the run: it may read parameters, `h`, `d` and numbers, not particle values"),
            );
            return;
        }
        let what = format!("`limit {s}` ({})", k.what());
        if !c.expect(&t, Shape::Scalar, Some(k.unit()), &what) {
            return;
        }
        let mut params = Vec::new();
        expr.for_each_name(&mut |n| {
            let n = n.to_string();
            if c.params.iter().any(|p| p.name == n) && !params.contains(&n) {
                params.push(n);
            }
        });
        // Reading a parameter only in a limit does not make it used.
        c.param_reads = before;
        self.limits.push(Limit {
            kind: k,
            expr: t,
            params,
        });
    }

    /// `d(x)/dt = expr`: positions move with the velocity, so `expr` is `u`.
    fn drift(&mut self, c: &mut Checker<'_>, expr: &Expr) {
        self.drift = true;
        if !matches!(expr, Expr::Name(n) if n == "u" || n == "u_i") {
            let r = expr.range();
            c.diag.error_range(
                r.first,
                r.last,
                "positions move with the velocity: only `d(x)/dt = u` is supported",
            );
        }
    }
}

/// Records an error, where a term first reads it, for each declared field that nothing
/// `defined` (an equation or a rate), unless a broken item mentions it.
fn undefined_reads(c: &mut Checker<'_>, def: &SchemeDef, defined: &BTreeMap<Storage, Span>) {
    for (storage, span) in &c.reads {
        let declared_field = c.fields.iter().find(|f| f.storage == *storage);
        if let Some(f) = declared_field {
            if !defined.contains_key(storage) && !def.broken_mentions(&f.name.to_string(), &[]) {
                let s = f.name.to_string();
                c.diag.error(
                    *span,
                    format!("field `{s}` is read here but nothing defines it: add an equation `{s} = ...` or a rate `d({s})/dt += ...`"),
                );
            }
        }
    }
}

/// A parameter nothing reads is a mistake (a term that was meant to use it, or a leftover);
/// `c0` and `rho0` are read by the runtime (sound speed, reference density) in any case.
fn unread_params(c: &mut Checker<'_>, def: &SchemeDef) {
    for (k, p) in c.params.iter().enumerate() {
        let name = p.name.to_string();
        if !c.param_reads.contains(&k) && name != "c0" && name != "rho0" {
            match def.inherited.as_ref().filter(|(_, names)| names.contains(&name)) {
                Some((parent, _)) => c.diag.error(
                    parent.span(),
                    format!("parameter `{name}`, inherited from `{parent}`, is never read: add it to `remove:`"),
                ),
                None => c.diag.error(
                    p.name.span(),
                    format!("parameter `{name}` is never read: use it in a term, or remove it"),
                ),
            }
        }
    }
}
