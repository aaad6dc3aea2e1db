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

use crate::builtins::{AuxName, Func, Global, Locality, PairTerm, Shape, Storage};
use crate::diagnostics::{did_you_mean, Diagnostics};
use crate::syntax::{BinOp, Decl, Expr, Item, KernelSpec, SchemeDef, SpanRange};

pub mod kernel;
mod pair_order;
pub use crate::units::{integer_power, MAX_INTEGER_POWER};
use crate::units::{Unit, UNIT_OVERFLOW};
use proc_macro2::Span;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use syn::{Attribute, Ident, Visibility};

/// A checked expression node.
#[derive(Clone, Debug)]
pub struct Typed {
    pub kind: TKind,
    pub shape: Shape,
    pub loc: Locality,
    pub unit: Option<Unit>,
    /// The span of the node's first token.
    pub span: Span,
    /// The span of the node's last token (errors underline `span..=last`).
    pub last: Span,
}

impl Typed {
    /// True when `f` holds for this node or any node below it, the user pair definitions
    /// `pairs` it reads included.
    pub fn any(&self, pairs: &[(Ident, Typed)], f: &impl Fn(&TKind) -> bool) -> bool {
        f(&self.kind)
            || match &self.kind {
                TKind::UserPair(k) => pairs[*k].1.any(pairs, f),
                TKind::Neg(a) => a.any(pairs, f),
                TKind::Bin(_, a, b) => a.any(pairs, f) || b.any(pairs, f),
                TKind::Call(_, args) => args.iter().any(|a| a.any(pairs, f)),
                _ => false,
            }
    }

    /// The value of a node made only of literals, as the graph will fold it.
    fn constant(&self) -> Option<f64> {
        match &self.kind {
            TKind::Num(v) => Some(*v),
            TKind::Neg(a) => a.constant().map(|v| -v),
            TKind::Bin(op, a, b) => {
                let (x, y) = (a.constant()?, b.constant()?);
                match op {
                    BinOp::Add => Some(x + y),
                    BinOp::Sub => Some(x - y),
                    BinOp::Mul => Some(x * y),
                    BinOp::Div => Some(x / y),
                    _ => None,
                }
            }
            TKind::Call(Func::Pow, args) => match args[1].kind {
                TKind::Num(n) if integer_power(n).is_some() => {
                    args[0].constant().map(|v| v.powi(n as i32))
                }
                _ => Some(args[0].constant()?.powf(args[1].constant()?)),
            },
            TKind::Call(f @ (Func::Exp | Func::Ln | Func::Tanh | Func::Sqrt | Func::Abs), args) => {
                let v = args[0].constant()?;
                Some(match f {
                    Func::Exp => v.exp(),
                    Func::Ln => v.ln(),
                    Func::Tanh => v.tanh(),
                    Func::Sqrt => v.sqrt(),
                    _ => v.abs(),
                })
            }
            _ => None,
        }
    }
}

/// What a checked node is.
#[derive(Clone, Debug)]
pub enum TKind {
    Num(f64),
    Param(usize),
    H,
    /// The number of space dimensions, `dim` (2 or 3).
    Dim,
    /// The scene's body force per unit mass (gravity, possibly ramped in).
    BodyForce,
    /// The kernel at zero distance, `W(0)`.
    W0,
    /// A value of the whole step (only in `after_step` updates).
    Global(Global),
    /// A field of particle `i` (`Locality::I`) or `j` (`Locality::J`).
    Field(Storage, Locality),
    Pair(PairTerm),
    /// A user pair definition, by index into [`Checked::pairs`].
    UserPair(usize),
    Neg(Box<Typed>),
    Bin(BinOp, Box<Typed>, Box<Typed>),
    Call(Func, Vec<Typed>),
}

/// A declared parameter.
#[derive(Clone, Debug)]
pub struct ParamInfo {
    pub name: Ident,
    pub shape: Shape,
    pub unit: Option<Unit>,
}

/// A declared field.
#[derive(Clone, Debug)]
pub struct FieldInfo {
    pub name: Ident,
    pub storage: Storage,
    pub shape: Shape,
    pub unit: Option<Unit>,
}

/// `F = expr`, a particle equation.
#[derive(Clone, Debug)]
pub struct Equation {
    pub target: Storage,
    pub expr: Typed,
}

/// One term of `d(F)/dt`.
#[derive(Clone, Debug)]
pub struct RateTerm {
    pub effect: Option<String>,
    pub field: Storage,
    pub expr: Typed,
}

/// One named effect: the rate terms tagged `effect NAME:`.
#[derive(Clone, Debug)]
pub struct EffectDecl {
    pub name: String,
    /// Declared with `always:`.
    pub always: bool,
}

/// A scheme's effects, in order of first appearance, and the constraints between them.
#[derive(Clone, Debug, Default)]
pub struct Effects {
    pub decls: Vec<EffectDecl>,
    /// Groups (indices into `decls`) of which at most one effect may be on.
    pub exclusive: Vec<Vec<usize>>,
    /// The sets `specialise:` names, if the block has that item.
    pub specialise: Option<Vec<Vec<usize>>>,
}

impl Effects {
    /// The index of effect `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.decls.iter().position(|d| d.name == name)
    }

    /// True when `set` (a bit mask over `decls`) holds two effects of one exclusive group.
    pub fn contradicts(&self, set: u64) -> bool {
        self.exclusive
            .iter()
            .any(|g| g.iter().filter(|&&k| set & (1 << k) != 0).count() > 1)
    }
}

/// A scheme whose names, shapes, localities and units are all consistent.
pub struct Checked {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    pub kernel: kernel::CheckedKernel,
    pub params: Vec<ParamInfo>,
    pub fields: Vec<FieldInfo>,
    pub pairs: Vec<(Ident, Typed)>,
    pub equations: Vec<Equation>,
    pub rates: Vec<RateTerm>,
    /// `after_step x += ...` terms (field `X`), in order.
    pub after_step: Vec<RateTerm>,
    pub effects: Effects,
    /// What the block says its rates conserve (`conserves: momentum;`), which the generated
    /// checks hold it to.
    pub conserves: Vec<Conserved>,
    /// The time-step limits the block sets (`limit viscous: nu;`).
    pub limits: Vec<Limit>,
}

/// A quantity a block can say it conserves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Conserved {
    /// Linear momentum: every effect's `d(u)/dt` terms sum to zero over the particles (a
    /// pairwise antisymmetric form), on a periodic set without body force.
    Momentum,
}

impl Conserved {
    pub const ALL: [(&'static str, Conserved); 1] = [("momentum", Conserved::Momentum)];

    /// The name a block writes (from [`Conserved::ALL`]).
    pub fn name(self) -> &'static str {
        Conserved::ALL
            .iter()
            .find(|q| q.1 == self)
            .map_or("", |q| q.0)
    }
}

/// A time-step limit the block sets, and the value it reads.
#[derive(Clone, Debug)]
pub struct Limit {
    pub kind: LimitKind,
    /// A run constant (parameters, `h`, `dim`, numbers) in the kind's unit.
    pub expr: Typed,
    /// The parameters it reads: the limit is in force while one active effect reads them all.
    pub params: Vec<String>,
}

/// The time-step limits a block can set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitKind {
    /// The kinematic viscosity of the viscous limit `dt <= C h^2 / nu`, in m^2/s.
    Viscous,
}

impl LimitKind {
    pub const ALL: [(&'static str, LimitKind); 1] = [("viscous", LimitKind::Viscous)];

    /// The unit of the value the limit reads.
    pub fn unit(self) -> Unit {
        match self {
            LimitKind::Viscous => Unit::LENGTH.powi(2) / Unit::TIME,
        }
    }

    /// The name a block writes (from [`LimitKind::ALL`]).
    pub fn name(self) -> &'static str {
        LimitKind::ALL
            .iter()
            .find(|l| l.1 == self)
            .map_or("", |l| l.0)
    }

    fn what(self) -> &'static str {
        match self {
            LimitKind::Viscous => "the kinematic viscosity",
        }
    }
}

/// Where an expression appears.
#[derive(Clone, Copy, PartialEq)]
enum Context {
    /// A particle equation: `i` values outside sums.
    Particle,
    /// A rate term: as `Particle`, plus the run's constants `dp` and `W_dp`.
    Rate,
    /// A `pair name_ij = ...` definition: `i`, `j` and `ij` values, no sums.
    PairDef,
    /// An `after_step` update: as `Rate`, plus the step's values `dt` and `u_max`.
    AfterStep,
}

struct Checker<'a> {
    diag: &'a mut Diagnostics,
    params: Vec<ParamInfo>,
    fields: Vec<FieldInfo>,
    pairs: Vec<(Ident, Typed)>,
    /// First span at which each declared field is read.
    reads: BTreeMap<Storage, Span>,
    /// The parameters some expression reads (by index).
    param_reads: BTreeSet<usize>,
    /// Names whose definition had an error (already reported): their uses fail silently,
    /// so one mistake gives one error.
    poisoned: BTreeSet<String>,
}

impl Checker<'_> {
    fn all_names(&self) -> Vec<String> {
        let mut n: Vec<String> = self.params.iter().map(|p| p.name.to_string()).collect();
        n.extend(["h", "dim", "pi", "body_force", "W0"].map(String::from));
        let field_names = self
            .fields
            .iter()
            .map(|f| f.name.to_string())
            .chain(Storage::builtin().iter().map(|b| b.0.to_string()))
            .collect::<Vec<_>>();
        for f in field_names {
            n.push(format!("{f}_i"));
            n.push(format!("{f}_j"));
            n.push(format!("{f}_ij"));
            n.push(f);
        }
        n.extend(PairTerm::registry().iter().map(|p| p.0.to_string()));
        n.extend(self.pairs.iter().map(|p| p.0.to_string()));
        n
    }

    fn field(&self, base: &str) -> Option<(Storage, Shape, Option<Unit>)> {
        if let Some(f) = self.fields.iter().find(|f| f.name == base) {
            return Some((f.storage, f.shape, f.unit));
        }
        Storage::builtin()
            .iter()
            .find(|b| b.0 == base)
            .map(|b| (b.1, b.2, Some(b.3)))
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
            "dim" => return t(TKind::Dim, Shape::Scalar, Locality::Const, Some(Unit::ONE)),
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
                    Some(Unit::LENGTH.powi(-2)),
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
        if let Some(g) = Global::registry().iter().find(|g| g.0 == s) {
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
                PairTerm::registry()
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

    fn expr(&mut self, e: &Expr, ctx: Context, in_sum: bool) -> Option<Typed> {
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

    /// Records an error unless `t` is a scalar; `what` names the place (`the argument of
    /// `sqrt``).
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
        if func == Func::SumJ {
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
            let a = self.expr(&args[0], ctx, true)?;
            return Some(Typed {
                shape: a.shape,
                loc: Locality::I,
                unit: a.unit,
                span: first,
                last,
                kind: TKind::Call(func, vec![a]),
            });
        }
        if func == Func::Select {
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
                format!(
                    "the two branches of `select` are {x} and {y}: they must have the same shape"
                )
            }) {
                return None;
            }
            if !self.same_unit(a.unit, b.unit, first, last, |ua, ub| {
                format!("unit mismatch: the branches of `select` have `{ua}` and `{ub}`")
            }) {
                return None;
            }
            let loc = cond.loc.join(a.loc).join(b.loc);
            return Some(Typed {
                shape: a.shape,
                loc,
                unit: a.unit.or(b.unit),
                span: first,
                last,
                kind: TKind::Call(func, vec![cond, a, b]),
            });
        }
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
            Func::Clamp => {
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
                (Shape::Scalar, unit)
            }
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
            Func::Pow => {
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
                        (Shape::Scalar, unit)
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
                        (Shape::Scalar, Some(Unit::ONE))
                    }
                }
            }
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
            Func::Select | Func::SumJ => unreachable!("handled above"),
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

    /// Resolves a written unit.
    fn unit(&mut self, d: &Decl) -> Option<Unit> {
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
}

/// Checks a parsed scheme; `None` when any error was recorded in `diag`.
pub fn check(def: &SchemeDef, diag: &mut Diagnostics) -> Option<Checked> {
    let mut c = Checker {
        diag,
        params: Vec::new(),
        fields: Vec::new(),
        pairs: Vec::new(),
        reads: BTreeMap::new(),
        param_reads: BTreeSet::new(),
        // What a declaration that did not parse would have declared (`c0` of a broken
        // `param` item, `rho` and `rho_i` of a broken `field` item): already reported.
        poisoned: def
            .broken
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
            .collect(),
    };
    let mut kernel: Option<KernelSpec> = None;
    // Each declared name, and whether it is a field.
    let mut declared: BTreeMap<String, bool> = BTreeMap::new();
    let builtin_names = [
        "x",
        "V",
        "m",
        "ug",
        "fluid",
        "h",
        "dim",
        "pi",
        "body_force",
        "W0",
    ];

    // Declarations first, so that terms may use names declared below them.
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
                    let s = d.name.to_string();
                    if builtin_names.contains(&s.as_str()) {
                        c.diag.error(
                            d.name.span(),
                            format!("`{s}` is built in and cannot be declared"),
                        );
                        continue;
                    }
                    if let Some(&was_field) = declared.get(&s) {
                        let kind = if was_field { "a field" } else { "a parameter" };
                        c.diag.error(
                            d.name.span(),
                            format!("duplicate definition: `{s}` is already declared as {kind}"),
                        );
                        continue;
                    }
                    declared.insert(s.clone(), is_field);
                    let unit = c.unit(d);
                    let shape = if d.vector {
                        Shape::Vector
                    } else {
                        Shape::Scalar
                    };
                    if is_field {
                        match Storage::DECLARABLE.iter().find(|f| f.0 == s) {
                            Some(&(_, storage, want)) if want == shape => {
                                c.fields.push(FieldInfo {
                                    name: d.name.clone(),
                                    storage,
                                    shape,
                                    unit,
                                })
                            }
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
                            // Any other field is auxiliary: defined by an equation, stored
                            // per particle in the runtime's auxiliary columns.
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
                    } else {
                        c.params.push(ParamInfo {
                            name: d.name.clone(),
                            shape,
                            unit,
                        });
                    }
                }
            }
            _ => {}
        }
    }
    let stub_params: Vec<(Ident, bool)> = c
        .params
        .iter()
        .map(|p| (p.name.clone(), p.shape == Shape::Vector))
        .collect();
    c.diag.stub_companions(&def.name, &stub_params);
    // Pair definitions, each after those it reads (any order in the block); a cycle is
    // reported as recursion, and a definition with an error is poisoned: its uses are silent.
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
            if PairTerm::registry().iter().any(|p| p.0 == s) || c.field(base).is_some() {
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
    // Equations and rates.
    let mut equations = Vec::new();
    let mut rates = Vec::new();
    let mut after_step = Vec::new();
    let mut defined: BTreeMap<Storage, Span> = BTreeMap::new();
    // The fields each effect already adds a term to: an effect may act on several fields, but
    // a second term of one effect on the same rate is refused (it would silently double it).
    let mut effect_terms: Vec<(String, String)> = Vec::new();
    let mut drift = false;
    let mut conserves: Vec<Conserved> = Vec::new();
    let mut conserves_seen: Vec<String> = Vec::new();
    let mut limits: Vec<Limit> = Vec::new();
    for item in &def.items {
        match item {
            Item::Equation { target, expr } => {
                let s = target.to_string();
                let Some(f) = c.fields.iter().find(|f| f.name == s).cloned() else {
                    if c.poisoned.contains(&s) {
                        continue;
                    }
                    if c.params.iter().any(|p| p.name == s) {
                        c.diag.error(target.span(), format!("`{s}` is a parameter: it is set when the scheme is built and cannot be assigned"));
                    } else if builtin_names.contains(&s.as_str()) {
                        c.diag.error(
                            target.span(),
                            format!("`{s}` is built in and cannot be assigned"),
                        );
                    } else {
                        let names: Vec<String> =
                            c.fields.iter().map(|f| f.name.to_string()).collect();
                        let hint = did_you_mean(&s, names.iter().map(|n| n.as_str()));
                        c.diag
                            .error(target.span(), format!("no field `{s}` is declared{hint}"));
                    }
                    continue;
                };
                if defined.contains_key(&f.storage) {
                    c.diag.error(
                        target.span(),
                        format!("duplicate definition: `{s}` already has an equation or a rate"),
                    );
                    continue;
                }
                defined.insert(f.storage, target.span());
                if let Some(t) = c.expr(expr, Context::Particle, false) {
                    if expect(&mut c, &t, f.shape, f.unit, &format!("`{s}`")) {
                        equations.push(Equation {
                            target: f.storage,
                            expr: t,
                        });
                    }
                }
            }
            Item::Rate {
                effect,
                field,
                expr,
            } => {
                let s = field.to_string();
                if s == "x" {
                    c.diag.error(
                        field.span(),
                        "positions move with the velocity: write `d(x)/dt = u;`",
                    );
                    continue;
                }
                let Some(f) = c.fields.iter().find(|f| f.name == s).cloned() else {
                    if c.poisoned.contains(&s) {
                        continue;
                    }
                    let names: Vec<String> = c.fields.iter().map(|f| f.name.to_string()).collect();
                    let hint = did_you_mean(&s, names.iter().map(|n| n.as_str()));
                    let msg = if c.params.iter().any(|p| p.name == s) {
                        format!("rate for a parameter: `{s}` is a parameter, set when the scheme is built; only fields have rates")
                    } else if builtin_names.contains(&s.as_str()) {
                        format!("rate for a built-in value: `{s}` is computed by the runtime and has no rate")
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
                    continue;
                };
                if let Storage::Aux(name) = f.storage {
                    c.diag.error(
                        field.span(),
                        format!("`{name}` is an auxiliary field: give it an equation `{name} = ...` (only `rho`, `p` and `u` are evolved by rates)"),
                    );
                    continue;
                }
                if let Some(e) = effect {
                    if !once_per_rate(&mut c, &mut effect_terms, e, &format!("d({s})/dt")) {
                        continue;
                    }
                }
                match defined.get(&f.storage) {
                    Some(_) if equations.iter().any(|e: &Equation| e.target == f.storage) => {
                        c.diag.error(
                            field.span(),
                            format!("`{s}` already has an equation: it cannot also have a rate"),
                        );
                        continue;
                    }
                    _ => {
                        defined.insert(f.storage, field.span());
                    }
                }
                if let Some(t) = c.expr(expr, Context::Rate, false) {
                    // A declared unit has exponents within +-127, so this only fails at -128.
                    let unit = f.unit.and_then(|u| u.checked_div(Unit::TIME));
                    if expect(&mut c, &t, f.shape, unit, &format!("a term of d({s})/dt")) {
                        rates.push(RateTerm {
                            effect: effect.as_ref().map(|e| e.to_string()),
                            field: f.storage,
                            expr: t,
                        });
                    }
                }
            }
            Item::AfterStep {
                effect,
                field,
                expr,
            } => {
                if field != "x" {
                    c.diag.error(
                        field.span(),
                        "only positions are updated after a step: write `after_step x += ...;`",
                    );
                    continue;
                }
                if let Some(e) = effect {
                    if !once_per_rate(&mut c, &mut effect_terms, e, "the position update") {
                        continue;
                    }
                }
                if let Some(t) = c.expr(expr, Context::AfterStep, false) {
                    if expect(
                        &mut c,
                        &t,
                        Shape::Vector,
                        Some(Unit::LENGTH),
                        "a position update",
                    ) {
                        after_step.push(RateTerm {
                            effect: effect.as_ref().map(|e| e.to_string()),
                            field: Storage::X,
                            expr: t,
                        });
                    }
                }
            }
            Item::Conserves(names) => {
                if !conserves_seen.is_empty() {
                    c.diag.error(
                        names[0].span(),
                        "`conserves` is given twice: list every quantity in one item",
                    );
                    continue;
                }
                for n in names {
                    let s = n.to_string();
                    if s == "none" && names.len() == 1 {
                        conserves_seen.push(s);
                        continue;
                    }
                    match Conserved::ALL.iter().find(|q| q.0 == s) {
                        Some(_) if conserves_seen.contains(&s) => {
                            c.diag.error(n.span(), format!("`{s}` is listed twice"))
                        }
                        Some(&(_, q)) => {
                            conserves_seen.push(s);
                            conserves.push(q);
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
            Item::Limit { kind, expr } => {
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
                    continue;
                };
                if limits.iter().any(|l: &Limit| l.kind == k) {
                    c.diag
                        .error(kind.span(), format!("`limit {s}` is given twice"));
                    continue;
                }
                let before = c.param_reads.clone();
                let Some(t) = c.expr(expr, Context::Particle, false) else {
                    continue;
                };
                if t.loc != Locality::Const {
                    c.diag.error_range(
                        t.span,
                        t.last,
                        format!("`limit {s}` is a constant of the run: it may read parameters, `h`, `dim` and numbers, not particle values"),
                    );
                    continue;
                }
                let what = format!("`limit {s}` ({})", k.what());
                if !expect(&mut c, &t, Shape::Scalar, Some(k.unit()), &what) {
                    continue;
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
                limits.push(Limit {
                    kind: k,
                    expr: t,
                    params,
                });
            }
            Item::Drift { expr, .. } => {
                drift = true;
                if !matches!(expr, Expr::Name(n) if n == "u" || n == "u_i") {
                    let r = expr.range();
                    c.diag.error_range(
                        r.first,
                        r.last,
                        "positions move with the velocity: only `d(x)/dt = u` is supported",
                    );
                }
            }
            _ => {}
        }
    }
    let kernel = kernel::resolve(def, kernel.as_ref(), c.diag);
    if !drift && !def.broken_mentions("x", &["d"]) {
        c.diag.error(def.name.span(), "missing `d(x)/dt = u;`");
    }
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
    let effects = check_effects(&mut c, def);
    // What the lowering relies on, asked only of a block without other errors (a term dropped
    // for an error would otherwise look missing).
    if c.diag.is_empty() {
        check_lowering(&mut c, def, &equations, &rates);
    }
    // A parameter nothing reads is a mistake (a term that was meant to use it, or a leftover);
    // `c0` and `rho0` are read by the runtime (sound speed, reference density) in any case.
    // Only a block without other errors is asked: a term dropped for an error reads nothing.
    let clean = c.diag.is_empty();
    for (k, p) in c.params.iter().enumerate().filter(|_| clean) {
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
        equations,
        rates,
        after_step,
        effects,
        conserves,
        limits,
    })
}

/// The equations and rates as the graph stage needs them: an equation of state of `rho` and
/// parameters that can be differentiated (or an evolved pressure with `c0` and `rho0`),
/// equations only for fields that are not evolved, no body force outside rate terms, and a
/// momentum equation.
fn check_lowering(
    c: &mut Checker<'_>,
    def: &SchemeDef,
    equations: &[Equation],
    rates: &[RateTerm],
) {
    let evolves_p = rates.iter().any(|r| r.field == Storage::P);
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

/// Records that effect `effect` adds a term to `rate`; a second term of the same effect on the
/// same rate is an error on the effect's name (false: the term is dropped).
fn once_per_rate(
    c: &mut Checker<'_>,
    seen: &mut Vec<(String, String)>,
    effect: &Ident,
    rate: &str,
) -> bool {
    let key = (effect.to_string(), rate.to_owned());
    if seen.contains(&key) {
        c.diag.error(
            effect.span(),
            format!(
                "effect `{effect}` already adds a term to {rate}: a second would be summed with it (write the effect's terms as one, or give this one its own name)"
            ),
        );
        return false;
    }
    seen.push(key);
    true
}

/// Collects the effects the block names on its terms (rate terms first, then `after_step`
/// updates) and checks `always`, `exclusive` and `specialise`. An effect whose term has an
/// error still exists, so naming it elsewhere adds no error of its own.
fn check_effects(c: &mut Checker<'_>, def: &SchemeDef) -> Effects {
    let mut effects = Effects::default();
    let rate_effects = def.items.iter().filter_map(|item| match item {
        Item::Rate { effect, .. } => effect.as_ref(),
        _ => None,
    });
    let update_effects = def.items.iter().filter_map(|item| match item {
        Item::AfterStep { effect, .. } => effect.as_ref(),
        _ => None,
    });
    for e in rate_effects.chain(update_effects) {
        let e = e.to_string();
        if effects.index(&e).is_none() {
            effects.decls.push(EffectDecl {
                name: e,
                always: false,
            });
        }
    }
    if effects.decls.len() > 64 {
        c.diag
            .error(def.name.span(), "more than 64 effects in one scheme");
        return effects;
    }
    let names: Vec<String> = effects.decls.iter().map(|d| d.name.clone()).collect();
    let lookup = |c: &mut Checker<'_>, id: &Ident| -> Option<usize> {
        let s = id.to_string();
        let k = names.iter().position(|n| *n == s);
        if k.is_none() && !def.broken_mentions(&s, &["effect"]) {
            let hint = did_you_mean(&s, names.iter().map(|n| n.as_str()));
            let list = if names.is_empty() {
                "this scheme has no effects: tag a term with `effect NAME: d(...)/dt += ...`"
                    .to_string()
            } else {
                format!("this scheme's effects: {}", names.join(", "))
            };
            c.diag.error(
                id.span(),
                format!("no effect `{s}` in this scheme{hint} ({list})"),
            );
        }
        k
    };
    let mut always = Vec::new();
    for item in &def.items {
        if let Item::Always(ids) = item {
            for id in ids {
                if let Some(k) = lookup(c, id) {
                    effects.decls[k].always = true;
                    always.push(k);
                }
            }
        }
    }
    for item in &def.items {
        if let Item::Exclusive(ids) = item {
            let mut group = Vec::new();
            for id in ids {
                let Some(k) = lookup(c, id) else { continue };
                if always.contains(&k) {
                    c.diag.error(
                        id.span(),
                        format!("`{id}` is always on, so it cannot be one of several alternatives"),
                    );
                } else if !group.contains(&k) {
                    group.push(k);
                }
            }
            if group.len() > 1 {
                effects.exclusive.push(group);
            }
        }
    }
    for item in &def.items {
        if let Item::Specialise(sets) = item {
            let mut all = effects.specialise.take().unwrap_or_default();
            for (ids, span) in sets {
                let set: Vec<usize> = ids.iter().filter_map(|id| lookup(c, id)).collect();
                let mask = set.iter().fold(0u64, |m, &k| m | (1 << k));
                if effects.contradicts(mask) {
                    c.diag.error(
                        *span,
                        "this set switches on two alternatives of one `exclusive` group",
                    );
                }
                all.push(set);
            }
            effects.specialise = Some(all);
        }
    }
    effects
}

/// Records an error unless `t` has the given shape and (where both are known) unit.
fn expect(c: &mut Checker<'_>, t: &Typed, shape: Shape, unit: Option<Unit>, what: &str) -> bool {
    if t.shape != shape {
        c.diag.error_range(
            t.span,
            t.last,
            format!("{what} must be {}, found {}", shape.name(), t.shape.name()),
        );
        return false;
    }
    if let (Some(found), Some(want)) = (t.unit, unit) {
        if found != want {
            c.diag.error_range(
                t.span,
                t.last,
                format!("unit mismatch in {what}: found `{found}`, expected `{want}`"),
            );
            return false;
        }
    }
    true
}

impl fmt::Display for Typed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            TKind::Num(v) => write!(f, "{v}"),
            TKind::Param(k) => write!(f, "param#{k}"),
            TKind::H => write!(f, "h"),
            TKind::Dim => write!(f, "dim"),
            TKind::BodyForce => write!(f, "body_force"),
            TKind::W0 => write!(f, "W0"),
            TKind::Global(g) => write!(f, "{}", g.name()),
            TKind::Field(s, l) => write!(f, "{}_{}", s.name(), l.name()),
            TKind::Pair(p) => write!(f, "{}", p.name()),
            TKind::UserPair(k) => write!(f, "pair#{k}"),
            TKind::Neg(a) => write!(f, "-({a})"),
            TKind::Bin(op, a, b) => write!(f, "({a} {} {b})", op.symbol()),
            TKind::Call(func, args) => {
                write!(f, "{}(", func.name())?;
                for (k, a) in args.iter().enumerate() {
                    write!(f, "{}{a}", if k > 0 { ", " } else { "" })?;
                }
                write!(f, ")")
            }
        }
    }
}

fn describe(t: &Typed) -> String {
    let unit = t
        .unit
        .map(|u| format!("[{u}]"))
        .unwrap_or_else(|| "[?]".into());
    format!(
        "{}, {}, {unit}",
        match t.shape {
            Shape::Scalar => "scalar",
            Shape::Vector => "vector",
            Shape::Matrix => "matrix",
        },
        t.loc.name()
    )
}

impl fmt::Display for Checked {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "scheme {} (kernel {})", self.name, self.kernel.label())?;
        for (k, p) in self.params.iter().enumerate() {
            let unit = p.unit.map(|u| u.to_string()).unwrap_or_else(|| "?".into());
            writeln!(f, "  param#{k} {}: {:?} [{unit}]", p.name, p.shape)?;
        }
        for fi in &self.fields {
            let unit = fi.unit.map(|u| u.to_string()).unwrap_or_else(|| "?".into());
            writeln!(f, "  field {}: {:?} [{unit}]", fi.name, fi.shape)?;
        }
        for (k, (name, t)) in self.pairs.iter().enumerate() {
            writeln!(f, "  pair#{k} {name} = {t}   : {}", describe(t))?;
        }
        for e in &self.equations {
            writeln!(
                f,
                "  {} = {}   : {}",
                e.target.name(),
                e.expr,
                describe(&e.expr)
            )?;
        }
        for r in &self.rates {
            let effect = r.effect.as_deref().unwrap_or("-");
            writeln!(
                f,
                "  [{effect}] d({})/dt += {}   : {}",
                r.field.name(),
                r.expr,
                describe(&r.expr)
            )?;
        }
        for l in &self.limits {
            writeln!(
                f,
                "  limit {} = {}   : {}",
                l.kind.name(),
                l.expr,
                describe(&l.expr)
            )?;
        }
        if !self.conserves.is_empty() {
            let names: Vec<&str> = self.conserves.iter().map(|q| q.name()).collect();
            writeln!(f, "  conserves {}", names.join(", "))?;
        }
        Ok(())
    }
}
