//! The checked expression: a tree of [`Typed`] nodes, each with what it is ([`TKind`]), its
//! shape (scalar, vector or matrix), its locality (constant, particle `i`, neighbour `j`,
//! pair `ij`) and its unit where one is known, as the expression checker
//! ([`super::expr`]) builds it from a parsed expression. The graph stage lowers these trees.
//!
//! A node's locality is the join of its children's (`i` with `j` is `ij`); `sum_j(...)`
//! makes an `i` value of a pair one. A unit of `None` is unknown (an undeclared one, or the
//! literal `0`, which has every unit) and agrees with any other.

use crate::builtins::{Func, Global, Locality, PairTerm, Shape, Storage};
use crate::syntax::BinOp;
use crate::units::{integer_power, Unit};
use proc_macro2::Span;
use std::fmt;
use syn::Ident;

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
    pub(super) fn constant(&self) -> Option<f64> {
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
    /// The number of space dimensions, `d` (1, 2 or 3).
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
    /// A user pair definition, by index into [`Checked::pairs`](super::Checked::pairs).
    UserPair(usize),
    Neg(Box<Typed>),
    Bin(BinOp, Box<Typed>, Box<Typed>),
    Call(Func, Vec<Typed>),
}

impl fmt::Display for Typed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            TKind::Num(v) => write!(f, "{v}"),
            TKind::Param(k) => write!(f, "param#{k}"),
            TKind::H => write!(f, "h"),
            TKind::Dim => write!(f, "d"),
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

/// The shape, locality and unit of `t`, as the `checked` stage prints them beside each term.
pub(super) fn describe(t: &Typed) -> String {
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
