//! The expression checker: [`Checker`] gives each parsed expression a [`Typed`] tree, or
//! records an error (with its span) and gives `None`, so that one mistake causes no
//! follow-up errors.
//!
//! Where an expression appears ([`Context`]) decides what it may read: outside `sum_j(...)`
//! only constants and `i` values (`rho_i`, or bare `rho`); inside, values say whose they are
//! (`rho_i`, `rho_j`, `W_ij`), and `f_ij` is `f_i - f_j` for any field `f`; sums do not nest.
//!
//! Shapes and units follow the algebra:
//! - `+`, `-`, `min`, `max`, `clamp`, the two sides of a comparison and the branches of
//!   `select` need equal units; `+`, `-` and `select` equal shapes;
//! - `*` and `/` multiply and divide units; two vectors multiply only through `dot` or
//!   `outer`, and only a scalar divides;
//! - `sqrt` halves every exponent (each must be even); `inverse` inverts the unit;
//! - `pow` with an integer constant power `n`, `|n| <= MAX_INTEGER_POWER`, raises the unit to
//!   `n`; any other power needs a dimensionless base and power, and `exp`, `ln` and `tanh` a
//!   dimensionless argument;
//! - a node made only of literals must fold to a finite number.

use super::checked::{FieldInfo, ParamInfo};
use super::typed::{TKind, Typed};
use crate::builtins::{Func, Global, Locality, PairTerm, Shape, Storage};
use crate::diagnostics::{did_you_mean, Diagnostics};
use crate::syntax::{BinOp, Decl, Expr, SpanRange};
use crate::units::{integer_power, Unit, MAX_INTEGER_POWER, UNIT_OVERFLOW};
use proc_macro2::Span;
use std::collections::{BTreeMap, BTreeSet};
use syn::Ident;

/// Where an expression appears.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Context {
    /// A particle equation: `i` values outside sums.
    Particle,
    /// A rate term: as `Particle`, plus the run's constants `dp` and `W_dp`.
    Rate,
    /// A `pair name_ij = ...` definition: `i`, `j` and `ij` values, no sums.
    PairDef,
    /// An `after_step` update: as `Rate`, plus the step's values `dt` and `u_max`.
    AfterStep,
}

/// The check's state: the declarations and pair definitions checked so far, which the
/// expressions after them may read, and what those expressions read.
pub(super) struct Checker<'a> {
    pub(super) diag: &'a mut Diagnostics,
    pub(super) params: Vec<ParamInfo>,
    pub(super) fields: Vec<FieldInfo>,
    pub(super) pairs: Vec<(Ident, Typed)>,
    /// First span at which each declared field is read.
    pub(super) reads: BTreeMap<Storage, Span>,
    /// The parameters some expression reads (by index).
    pub(super) param_reads: BTreeSet<usize>,
    /// Names whose definition had an error (already reported): their uses fail silently,
    /// so one mistake gives one error.
    pub(super) poisoned: BTreeSet<String>,
    /// The number of space dimensions this pass of the check is for (the units of `V`, `m`,
    /// `W` and `gradW` depend on it).
    pub(super) dim: u8,
}

impl<'a> Checker<'a> {
    /// A checker for `dim` space dimensions with nothing declared yet, whose uses of the
    /// names `poisoned` are silent.
    pub(super) fn new(diag: &'a mut Diagnostics, poisoned: BTreeSet<String>, dim: u8) -> Self {
        Checker {
            diag,
            params: Vec::new(),
            fields: Vec::new(),
            pairs: Vec::new(),
            reads: BTreeMap::new(),
            param_reads: BTreeSet::new(),
            poisoned,
            dim,
        }
    }
}

impl Checker<'_> {
    fn all_names(&self) -> Vec<String> {
        let mut n: Vec<String> = self.params.iter().map(|p| p.name.to_string()).collect();
        n.extend(["h", "d", "pi", "body_force", "W0"].map(String::from));
        let field_names = self
            .fields
            .iter()
            .map(|f| f.name.to_string())
            .chain(Storage::builtin(self.dim).iter().map(|b| b.0.to_string()))
            .collect::<Vec<_>>();
        for f in field_names {
            n.push(format!("{f}_i"));
            n.push(format!("{f}_j"));
            n.push(format!("{f}_ij"));
            n.push(f);
        }
        n.extend(PairTerm::registry(self.dim).iter().map(|p| p.0.to_string()));
        n.extend(self.pairs.iter().map(|p| p.0.to_string()));
        n
    }

    pub(super) fn field(&self, base: &str) -> Option<(Storage, Shape, Option<Unit>)> {
        if let Some(f) = self.fields.iter().find(|f| f.name == base) {
            return Some((f.storage, f.shape, f.unit));
        }
        Storage::builtin(self.dim)
            .iter()
            .find(|b| b.0 == base)
            .map(|b| (b.1, b.2, Some(b.3)))
    }

    /// Whether `storage`, read as `s` at `loc`, may be read in `ctx`: the free-surface
    /// fields (`surface`, `normal`) are what the runtime detects once a step is taken, for
    /// each particle's own row, so only an `after_step` update reads them, and only at `i`.
    /// Records the error otherwise.
    fn after_step_field(
        &mut self,
        s: &str,
        storage: Storage,
        loc: Locality,
        ctx: Context,
        span: Span,
    ) -> bool {
        if !storage.after_step_only() {
            return true;
        }
        let name = storage.name();
        let message = if ctx != Context::AfterStep {
            format!("`{s}` is the free surface the runtime detects once a step is taken: it may appear only in `after_step` updates")
        } else if loc != Locality::I {
            format!("`{s}`: the free surface is detected for each particle's own row; read `{name}_i`, not a neighbour's value")
        } else {
            return true;
        };
        self.diag.error(span, message);
        false
    }

    fn name(&mut self, id: &Ident, ctx: Context, in_sum: bool) -> Option<Typed> {
        let s = id.to_string();
        let span = id.span();
        let t = |kind, shape, loc, unit| {
            Some(Typed {
                kind,
                shape,
                loc,
                unit,
                span,
                last: span,
            })
        };
        if let Some(k) = self.params.iter().position(|p| p.name == s) {
            self.param_reads.insert(k);
            let p = &self.params[k];
            return t(TKind::Param(k), p.shape, Locality::Const, p.unit);
        }
        match s.as_str() {
            "h" => return t(TKind::H, Shape::Scalar, Locality::Const, Some(Unit::LENGTH)),
            "d" => return t(TKind::Dim, Shape::Scalar, Locality::Const, Some(Unit::ONE)),
            "body_force" => {
                return t(
                    TKind::BodyForce,
                    Shape::Vector,
                    Locality::Const,
                    Some(Unit::LENGTH / Unit::TIME.powi(2)),
                )
            }
            "W0" => {
                return t(
                    TKind::W0,
                    Shape::Scalar,
                    Locality::Const,
                    Some(Unit::LENGTH.powi(-(self.dim as i32))),
                )
            }
            "pi" => {
                return t(
                    TKind::Num(std::f64::consts::PI),
                    Shape::Scalar,
                    Locality::Const,
                    Some(Unit::ONE),
                )
            }
            _ => {}
        }
        if let Some(g) = Global::registry(self.dim).iter().find(|g| g.0 == s) {
            let of_the_run = matches!(g.1, Global::Dp | Global::WDp);
            let allowed = ctx == Context::AfterStep || (of_the_run && ctx == Context::Rate);
            if !allowed {
                let message = if of_the_run {
                    format!("`{s}` is a constant of the run: it may appear in rate terms and `after_step` updates, not in an equation or a pair definition")
                } else {
                    format!("`{s}` is known only once a step is taken: it may appear only in `after_step` updates")
                };
                self.diag.error(span, message);
                return None;
            }
            return t(
                TKind::Global(g.1),
                Shape::Scalar,
                Locality::Const,
                Some(g.2),
            );
        }
        let inside = in_sum || ctx == Context::PairDef;
        if let Some(base) = s.strip_suffix("_ij") {
            let found = if let Some(k) = self.pairs.iter().position(|p| p.0 == s) {
                let p = &self.pairs[k].1;
                Some((TKind::UserPair(k), p.shape, p.unit))
            } else {
                PairTerm::registry(self.dim)
                    .iter()
                    .find(|p| p.0 == s)
                    .map(|p| (TKind::Pair(p.1), p.2, Some(p.3)))
            };
            if let Some((kind, shape, unit)) = found {
                if !inside {
                    self.diag.error(
                        span,
                        format!("`{s}` is a pair value: it can only appear inside `sum_j(...)`"),
                    );
                    return None;
                }
                return t(kind, shape, Locality::Pair, unit);
            }
            // The paper's difference notation: `f_ij = f_i - f_j` for any field `f`, and
            // `x_ij = x_i - x_j = -dx_ij` (minimum image, so periodic axes are right).
            if let Some((storage, shape, unit)) = self.field(base) {
                if !inside {
                    self.diag.error(
                        span,
                        format!("`{s}` is a pair value ({base}_i - {base}_j): it can only appear inside `sum_j(...)`"),
                    );
                    return None;
                }
                if !self.after_step_field(&s, storage, Locality::Pair, ctx, span) {
                    return None;
                }
                let leaf = |kind, loc| Typed {
                    kind,
                    shape,
                    loc,
                    unit,
                    span,
                    last: span,
                };
                let kind = if storage == Storage::X {
                    TKind::Neg(Box::new(leaf(TKind::Pair(PairTerm::Dx), Locality::Pair)))
                } else {
                    self.reads.entry(storage).or_insert(span);
                    TKind::Bin(
                        BinOp::Sub,
                        Box::new(leaf(TKind::Field(storage, Locality::I), Locality::I)),
                        Box::new(leaf(TKind::Field(storage, Locality::J), Locality::J)),
                    )
                };
                return t(kind, shape, Locality::Pair, unit);
            }
        }
        for (suffix, loc) in [("_i", Locality::I), ("_j", Locality::J)] {
            if let Some(base) = s.strip_suffix(suffix) {
                if let Some((storage, shape, unit)) = self.field(base) {
                    if loc == Locality::J && !inside {
                        self.diag.error(
                            span,
                            format!("`{s}` is a neighbour value: it can only appear inside `sum_j(...)`"),
                        );
                        return None;
                    }
                    if !self.after_step_field(&s, storage, loc, ctx, span) {
                        return None;
                    }
                    self.reads.entry(storage).or_insert(span);
                    return t(TKind::Field(storage, loc), shape, loc, unit);
                }
            }
        }
        if let Some((storage, shape, unit)) = self.field(&s) {
            if inside {
                self.diag.error(
                    span,
                    format!("inside `sum_j(...)` say whose value this is: `{s}_i` or `{s}_j`"),
                );
                return None;
            }
            if !self.after_step_field(&s, storage, Locality::I, ctx, span) {
                return None;
            }
            self.reads.entry(storage).or_insert(span);
            return t(TKind::Field(storage, Locality::I), shape, Locality::I, unit);
        }
        if self.poisoned.contains(&s) {
            return None;
        }
        let names = self.all_names();
        let hint = did_you_mean(&s, names.iter().map(|n| n.as_str()));
        self.diag.error(span, format!("unknown name `{s}`{hint}"));
        None
    }

    pub(super) fn expr(&mut self, e: &Expr, ctx: Context, in_sum: bool) -> Option<Typed> {
        match e {
            Expr::Num(v, span) => Some(Typed {
                kind: TKind::Num(*v),
                shape: Shape::Scalar,
                loc: Locality::Const,
                // Zero has every unit: `select(x < 0, x, 0)` compares and picks it as `x`.
                unit: if *v == 0.0 { None } else { Some(Unit::ONE) },
                span: *span,
                last: *span,
            }),
            Expr::Name(id) => self.name(id, ctx, in_sum),
            Expr::Neg(a, range) => {
                let a = self.expr(a, ctx, in_sum)?;
                Some(Typed {
                    shape: a.shape,
                    loc: a.loc,
                    unit: a.unit,
                    span: range.first,
                    last: range.last,
                    kind: TKind::Neg(Box::new(a)),
                })
            }
            Expr::Bin(op, a, b, range) => {
                let (a, b) = (self.expr(a, ctx, in_sum), self.expr(b, ctx, in_sum));
                let (a, b) = (a?, b?);
                self.binary(*op, a, b, *range)
            }
            Expr::Call(name, args, range) => self.call(name, args, *range, ctx, in_sum),
        }
    }

    /// True when two shapes agree; otherwise records `message(a, b)` (the shapes' names)
    /// over `first..last`.
    fn same_shape(
        &mut self,
        a: Shape,
        b: Shape,
        first: Span,
        last: Span,
        message: impl FnOnce(&str, &str) -> String,
    ) -> bool {
        if a != b {
            self.diag
                .error_range(first, last, message(a.name(), b.name()));
        }
        a == b
    }

    /// True when two units agree (or either is unknown); otherwise records `message(a, b)`
    /// over `first..last`.
    fn same_unit(
        &mut self,
        a: Option<Unit>,
        b: Option<Unit>,
        first: Span,
        last: Span,
        message: impl FnOnce(Unit, Unit) -> String,
    ) -> bool {
        match (a, b) {
            (Some(ua), Some(ub)) if ua != ub => {
                self.diag.error_range(first, last, message(ua, ub));
                false
            }
            _ => true,
        }
    }

    fn binary(&mut self, op: BinOp, a: Typed, b: Typed, range: SpanRange) -> Option<Typed> {
        let loc = a.loc.join(b.loc);
        let (first, last) = (range.first, range.last);
        let (shape, unit) = match op {
            BinOp::Add | BinOp::Sub => {
                let (verb, sym) = if op == BinOp::Add {
                    ("add", "+")
                } else {
                    ("subtract", "-")
                };
                if !self.same_shape(a.shape, b.shape, first, last, |x, y| {
                    format!("cannot {verb} {x} and {y}: both sides of `{sym}` must have the same shape (scalars, vectors or matrices)")
                }) {
                    return None;
                }
                if !self.same_unit(a.unit, b.unit, first, last, |ua, ub| {
                    format!("unit mismatch: cannot {verb} `{ua}` and `{ub}`: both sides of `{sym}` must have the same unit")
                }) {
                    return None;
                }
                (a.shape, a.unit.or(b.unit))
            }
            BinOp::Mul => {
                let shape = match (a.shape, b.shape) {
                    (Shape::Vector, Shape::Vector) => {
                        self.diag.error_range(
                            first,
                            last,
                            "cannot multiply two vectors: use `dot(a, b)` for the scalar product or `outer(a, b)` for the matrix",
                        );
                        return None;
                    }
                    (Shape::Vector, Shape::Matrix) => {
                        self.diag.error_range(
                            first,
                            last,
                            "a vector times a matrix: write the matrix first, `M * v`",
                        );
                        return None;
                    }
                    (Shape::Scalar, other) | (other, Shape::Scalar) => other,
                    (Shape::Matrix, other) => other,
                };
                let unit = self.combine(a.unit, b.unit, Unit::checked_mul, first, last)?;
                (shape, unit)
            }
            BinOp::Div => {
                if b.shape != Shape::Scalar {
                    self.diag.error_range(
                        b.span,
                        b.last,
                        format!("expected a scalar divisor, found {}: only a scalar can divide (use `inverse(M)` for a matrix)", b.shape.name()),
                    );
                    return None;
                }
                let unit = self.combine(a.unit, b.unit, Unit::checked_div, first, last)?;
                (a.shape, unit)
            }
            _ => {
                self.diag.error_range(
                    first,
                    last,
                    "a comparison can only be the condition of `select(condition, a, b)`",
                );
                return None;
            }
        };
        let t = Typed {
            kind: TKind::Bin(op, Box::new(a), Box::new(b)),
            shape,
            loc,
            unit,
            span: first,
            last,
        };
        self.finite(t)
    }

    /// Refuses a node made only of literals whose value is not a finite number (`1 / 0`):
    /// the graph folds it to a literal, and generated code cannot spell one that is not.
    fn finite(&mut self, t: Typed) -> Option<Typed> {
        match t.constant() {
            Some(v) if !v.is_finite() => {
                self.diag.error_range(
                    t.span,
                    t.last,
                    format!("this constant evaluates to `{v}`: expected a finite number"),
                );
                None
            }
            _ => Some(t),
        }
    }

    /// `a^n` of a known unit (unknown if it is), or an error on `first..last` when an exponent
    /// overflows.
    fn power_unit(
        &mut self,
        a: Option<Unit>,
        n: i32,
        first: Span,
        last: Span,
    ) -> Option<Option<Unit>> {
        match a {
            Some(u) => match u.checked_powi(n) {
                Some(u) => Some(Some(u)),
                None => {
                    self.diag.error_range(first, last, UNIT_OVERFLOW);
                    None
                }
            },
            None => Some(None),
        }
    }

    /// `op(a, b)` of two known units (unknown if either is), or an error on `first..last` when
    /// an exponent overflows.
    fn combine(
        &mut self,
        a: Option<Unit>,
        b: Option<Unit>,
        op: fn(Unit, Unit) -> Option<Unit>,
        first: Span,
        last: Span,
    ) -> Option<Option<Unit>> {
        match a.zip(b) {
            Some((x, y)) => match op(x, y) {
                Some(u) => Some(Some(u)),
                None => {
                    self.diag.error_range(first, last, UNIT_OVERFLOW);
                    None
                }
            },
            None => Some(None),
        }
    }

    /// Records an error on the first argument of `func` that is not a vector.
    fn vectors(&mut self, args: &[Typed], func: &str) -> bool {
        match args.iter().find(|t| t.shape != Shape::Vector) {
            Some(t) => {
                self.diag.error_range(
                    t.span,
                    t.last,
                    format!(
                        "expected a vector, found {}: the arguments of `{func}` must be vectors",
                        t.shape.name()
                    ),
                );
                false
            }
            None => true,
        }
    }

    /// True when `t` has no unit (or an unknown one); an error on `t` otherwise.
    fn dimensionless(&mut self, t: &Typed, what: &str) -> bool {
        if let Some(u) = t.unit.filter(|u| !u.is_one()) {
            self.diag.error_range(
                t.span,
                t.last,
                format!("{what} must be dimensionless, found `{u}`"),
            );
            return false;
        }
        true
    }

    /// Records an error unless `t` is a scalar; `what` names the place (`the argument of
    /// `sqrt``).
    fn scalar(&mut self, t: &Typed, what: &str) -> bool {
        if t.shape != Shape::Scalar {
            self.diag.error_range(
                t.span,
                t.last,
                format!(
                    "expected a scalar, found {}: {what} must be a scalar",
                    t.shape.name()
                ),
            );
            return false;
        }
        true
    }

    /// A call `name(args)`: a known function with its number of arguments, checked by the
    /// function's rule.
    fn call(
        &mut self,
        name: &Ident,
        args: &[Expr],
        range: SpanRange,
        ctx: Context,
        in_sum: bool,
    ) -> Option<Typed> {
        let (first, last) = (range.first, range.last);
        let s = name.to_string();
        let Some((func, arity)) = Func::lookup(&s) else {
            let hint = did_you_mean(&s, Func::ALL.iter().map(|f| f.0));
            let known = Func::ALL
                .iter()
                .map(|f| format!("`{}`", f.0))
                .collect::<Vec<_>>()
                .join(", ");
            let msg = if hint.is_empty() {
                format!("unknown function `{s}`: the functions are {known}")
            } else {
                format!("unknown function `{s}`{hint}")
            };
            self.diag.error(name.span(), msg);
            return None;
        };
        if args.len() != arity {
            let plural = if arity == 1 { "" } else { "s" };
            self.diag.error_range(
                first,
                last,
                format!("`{s}` takes {arity} argument{plural}, found {}", args.len()),
            );
            return None;
        }
        match func {
            Func::SumJ => self.sum_j(name, &args[0], range, ctx, in_sum),
            Func::Select => self.select(args, range, ctx, in_sum),
            _ => self.function(func, &s, args, range, ctx, in_sum),
        }
    }

    /// `sum_j(arg)`: a sum over the neighbours, an `i` value; sums do not nest, and a pair
    /// definition has none.
    fn sum_j(
        &mut self,
        name: &Ident,
        arg: &Expr,
        range: SpanRange,
        ctx: Context,
        in_sum: bool,
    ) -> Option<Typed> {
        let (first, last) = (range.first, range.last);
        if in_sum {
            self.diag.error(
                name.span(),
                "nested `sum_j`: a sum over neighbours cannot contain another",
            );
            return None;
        }
        if ctx == Context::PairDef {
            self.diag.error(
                name.span(),
                "a pair definition is one pair's value: it cannot contain `sum_j`",
            );
            return None;
        }
        let a = self.expr(arg, ctx, true)?;
        Some(Typed {
            shape: a.shape,
            loc: Locality::I,
            unit: a.unit,
            span: first,
            last,
            kind: TKind::Call(Func::SumJ, vec![a]),
        })
    }

    /// `select(a < b, x, y)`: a comparison of two scalars of one unit, and two branches of one
    /// shape and unit.
    fn select(
        &mut self,
        args: &[Expr],
        range: SpanRange,
        ctx: Context,
        in_sum: bool,
    ) -> Option<Typed> {
        let (first, last) = (range.first, range.last);
        let cond = match &args[0] {
            Expr::Bin(op, a, b, crange) if op.is_comparison() => {
                let (a, b) = (self.expr(a, ctx, in_sum), self.expr(b, ctx, in_sum));
                let (a, b) = (a?, b?);
                let what = format!("each side of `{}`", op.symbol());
                if !self.scalar(&a, &what) || !self.scalar(&b, &what) {
                    return None;
                }
                if !self.same_unit(a.unit, b.unit, crange.first, crange.last, |ua, ub| {
                    format!("unit mismatch: cannot compare `{ua}` and `{ub}`")
                }) {
                    return None;
                }
                let loc = a.loc.join(b.loc);
                Typed {
                    kind: TKind::Bin(*op, Box::new(a), Box::new(b)),
                    shape: Shape::Scalar,
                    loc,
                    unit: Some(Unit::ONE),
                    span: crange.first,
                    last: crange.last,
                }
            }
            other => {
                let r = other.range();
                self.diag.error_range(
                    r.first,
                    r.last,
                    "the condition of `select` is a comparison such as `a < b`",
                );
                return None;
            }
        };
        let (a, b) = (
            self.expr(&args[1], ctx, in_sum),
            self.expr(&args[2], ctx, in_sum),
        );
        let (a, b) = (a?, b?);
        if !self.same_shape(a.shape, b.shape, first, last, |x, y| {
            format!("the two branches of `select` are {x} and {y}: they must have the same shape")
        }) {
            return None;
        }
        if !self.same_unit(a.unit, b.unit, first, last, |ua, ub| {
            format!("unit mismatch: the branches of `select` have `{ua}` and `{ub}`")
        }) {
            return None;
        }
        let loc = cond.loc.join(a.loc).join(b.loc);
        Some(Typed {
            shape: a.shape,
            loc,
            unit: a.unit.or(b.unit),
            span: first,
            last,
            kind: TKind::Call(Func::Select, vec![cond, a, b]),
        })
    }

    /// Any other function: its arguments checked first, then the function's rule for their
    /// shapes and units. `s` is the function's name as written.
    fn function(
        &mut self,
        func: Func,
        s: &str,
        args: &[Expr],
        range: SpanRange,
        ctx: Context,
        in_sum: bool,
    ) -> Option<Typed> {
        let (first, last) = (range.first, range.last);
        let mut typed = Vec::new();
        for a in args {
            typed.push(self.expr(a, ctx, in_sum));
        }
        let mut typed: Vec<Typed> = typed.into_iter().collect::<Option<_>>()?;
        let loc = typed.iter().fold(Locality::Const, |l, t| l.join(t.loc));
        let (shape, unit) = match func {
            Func::Dot | Func::Outer => {
                if !self.vectors(&typed, func.name()) {
                    return None;
                }
                let unit =
                    self.combine(typed[0].unit, typed[1].unit, Unit::checked_mul, first, last)?;
                let shape = if func == Func::Dot {
                    Shape::Scalar
                } else {
                    Shape::Matrix
                };
                (shape, unit)
            }
            Func::Norm => {
                if typed[0].shape != Shape::Vector {
                    self.diag.error_range(
                        typed[0].span,
                        typed[0].last,
                        "expected a vector, found a scalar: the argument of `norm` must be a vector (use `abs` for scalars)",
                    );
                    return None;
                }
                (Shape::Scalar, typed[0].unit)
            }
            Func::Sqrt => {
                if !self.scalar(&typed[0], "the argument of `sqrt`") {
                    return None;
                }
                let unit = match typed[0].unit {
                    Some(u) => match u.sqrt() {
                        Some(r) => Some(r),
                        None => {
                            self.diag.error_range(
                                typed[0].span,
                                typed[0].last,
                                format!("cannot take the square root of `{u}`: every exponent must be even"),
                            );
                            return None;
                        }
                    },
                    None => None,
                };
                (Shape::Scalar, unit)
            }
            Func::Exp | Func::Ln | Func::Tanh => {
                if !self.scalar(&typed[0], &format!("the argument of `{s}`"))
                    || !self.dimensionless(&typed[0], &format!("the argument of `{s}`"))
                {
                    return None;
                }
                (Shape::Scalar, Some(Unit::ONE))
            }
            Func::Sign => {
                if !self.scalar(&typed[0], "the argument of `sign`") {
                    return None;
                }
                (Shape::Scalar, Some(Unit::ONE))
            }
            Func::Clamp => self.clamp(&typed)?,
            Func::Abs => {
                if !self.scalar(&typed[0], "the argument of `abs`") {
                    return None;
                }
                (Shape::Scalar, typed[0].unit)
            }
            Func::Min | Func::Max => {
                let what = format!("each argument of `{s}`");
                if !self.scalar(&typed[0], &what) || !self.scalar(&typed[1], &what) {
                    return None;
                }
                if !self.same_unit(typed[0].unit, typed[1].unit, first, last, |a, b| {
                    format!("unit mismatch: `{s}` of `{a}` and `{b}`: both arguments must have the same unit")
                }) {
                    return None;
                }
                (Shape::Scalar, typed[0].unit.or(typed[1].unit))
            }
            Func::Pow => self.pow(&mut typed, first, last)?,
            Func::Inverse => {
                if typed[0].shape != Shape::Matrix {
                    self.diag.error_range(
                        typed[0].span,
                        typed[0].last,
                        format!("expected a matrix, found {}: the argument of `inverse` must be a matrix (use `1 / x` for a scalar)", typed[0].shape.name()),
                    );
                    return None;
                }
                let unit = self.power_unit(typed[0].unit, -1, first, last)?;
                (Shape::Matrix, unit)
            }
            Func::Select | Func::SumJ => unreachable!("handled by `call`"),
        };
        let t = Typed {
            kind: TKind::Call(func, typed),
            shape,
            loc,
            unit,
            span: first,
            last,
        };
        self.finite(t)
    }

    /// The shape and unit of `clamp(x, lo, hi)`: three scalars of one unit, and bounds in order
    /// where both are constants.
    fn clamp(&mut self, typed: &[Typed]) -> Option<(Shape, Option<Unit>)> {
        let what = "each argument of `clamp`";
        if let Some(t) = typed.iter().find(|t| t.shape != Shape::Scalar) {
            self.scalar(t, what);
            return None;
        }
        for k in [1, 2] {
            if !self.same_unit(typed[0].unit, typed[k].unit, typed[k].span, typed[k].last, |a, b| {
                format!("unit mismatch: `clamp` of `{a}` between bounds in `{b}`: the value and its bounds must have the same unit")
            }) {
                return None;
            }
        }
        if let (Some(lo), Some(hi)) = (typed[1].constant(), typed[2].constant()) {
            if lo > hi {
                self.diag.error_range(
                    typed[1].span,
                    typed[2].last,
                    format!("the bounds of `clamp` are in the wrong order: {lo} > {hi}"),
                );
                return None;
            }
        }
        let unit = typed.iter().find_map(|t| t.unit);
        Some((Shape::Scalar, unit))
    }

    /// The shape and unit of `pow(base, power)`: a scalar base and power; an integer constant
    /// power (rewritten in `typed` as one literal) raises the base's unit to it, any other
    /// needs a dimensionless base and power.
    fn pow(
        &mut self,
        typed: &mut [Typed],
        first: Span,
        last: Span,
    ) -> Option<(Shape, Option<Unit>)> {
        if !self.scalar(&typed[0], "the base of `pow`")
            || !self.scalar(&typed[1], "the power of `pow`")
        {
            return None;
        }
        // An integer constant (`-2` arrives as a negation of `2`) is exact repeated
        // multiplication and keeps any unit; the graph is handed it as one literal.
        match typed[1].constant() {
            Some(v) if integer_power(v).is_some() => {
                let n = v as i32;
                typed[1].kind = TKind::Num(n as f64);
                let unit = self.power_unit(typed[0].unit, n, first, last)?;
                Some((Shape::Scalar, unit))
            }
            power => {
                // A real power: `powf`, which needs a dimensionless base (the unit
                // `m^0.5` does not exist) and a dimensionless power.
                let why = match power {
                    Some(v) => format!("the power {v} is not an integer between -{MAX_INTEGER_POWER} and {MAX_INTEGER_POWER}"),
                    None => "the power is not a constant integer".to_string(),
                };
                if let Some(u) = typed[0].unit.filter(|u| !u.is_one()) {
                    self.diag.error_range(
                        typed[0].span,
                        typed[0].last,
                        format!("the base of `pow` has unit `{u}`, but {why}: a real power needs a dimensionless base (divide by a reference value, as in `pow(rho / rho0, 1 / gamma)`)"),
                    );
                    return None;
                }
                if !self.dimensionless(&typed[1], "the power of `pow`") {
                    return None;
                }
                Some((Shape::Scalar, Some(Unit::ONE)))
            }
        }
    }

    /// Resolves a written unit.
    pub(super) fn unit(&mut self, d: &Decl) -> Option<Unit> {
        let u = d.unit.as_ref()?;
        let mut unit = Unit::ONE;
        for (sym, power) in &u.factors {
            match Unit::symbol(&sym.to_string()) {
                Some(s) => match s.checked_powi(*power).and_then(|p| unit.checked_mul(p)) {
                    Some(u) => unit = u,
                    None => {
                        self.diag.error(sym.span(), UNIT_OVERFLOW);
                        return None;
                    }
                },
                None => {
                    let hint =
                        did_you_mean(&sym.to_string(), ["m", "kg", "s", "Pa", "N", "J", "W"]);
                    self.diag
                        .error(sym.span(), format!("unknown unit `{sym}`{hint}"));
                    return None;
                }
            }
        }
        Some(unit)
    }

    /// Records an error unless `t` has the given shape and (where both are known) unit.
    pub(super) fn expect(
        &mut self,
        t: &Typed,
        shape: Shape,
        unit: Option<Unit>,
        what: &str,
    ) -> bool {
        if t.shape != shape {
            self.diag.error_range(
                t.span,
                t.last,
                format!("{what} must be {}, found {}", shape.name(), t.shape.name()),
            );
            return false;
        }
        if let (Some(found), Some(want)) = (t.unit, unit) {
            if found != want {
                self.diag.error_range(
                    t.span,
                    t.last,
                    format!("unit mismatch in {what}: found `{found}`, expected `{want}`"),
                );
                return false;
            }
        }
        true
    }
}
