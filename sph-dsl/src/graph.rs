//! Stage 3, graph: a hash-consed expression DAG.
//!
//! Every node is stored once: building the same subexpression twice returns the same id, so
//! shared subterms (a pair's `dx_ij`, `r2_ij`, kernel value, a repeated `(rho_j - rho_i)`) are
//! computed once by construction. While building, constants are folded (`2 * 0.5 -> 1`,
//! `x * 1 -> x`, `x + 0 -> x`, `x * 0 -> 0` for scalars), commutative operands are put in a canonical order (exact in
//! IEEE arithmetic for two operands), and factors that depend only on particle `i` or on
//! constants are hoisted out of `sum_j`: `sum_j(a_i * b_ij / c_i) -> sum_j(b_ij) * a_i / c_i`.
//! Inside a sum the scalar factors are multiplied (and divided) first and vector factors
//! applied last, so a vector term costs one vector multiply.
//! Ids are created children first, so increasing id order is a topological order.

use crate::builtins::{Func, Global, Locality, PairTerm, Shape, Storage};
use crate::check::{TKind, Typed};
use crate::syntax::BinOp;
use std::collections::HashMap;
use std::fmt;
use syn::Ident;

/// A node's index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);

/// One operation of the DAG.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A literal (bits of the `f64`).
    Num(u64),
    Param(usize),
    H,
    /// The number of space dimensions.
    Dim,
    /// The scene's body force per unit mass.
    BodyForce,
    /// The kernel at zero distance, `W(0)` (the self-contribution of a kernel sum).
    W0,
    /// A value of the whole step (`after_step` updates only).
    Global(Global),
    Field(Storage, Locality),
    Pair(PairTerm),
    Neg(NodeId),
    Bin(BinOp, NodeId, NodeId),
    Call(Func, Vec<NodeId>),
    Pow(NodeId, i32),
    /// `sum_j` of a pair-level body; an `i` value.
    Sum(NodeId),
}

/// Shape and locality of a node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Info {
    pub shape: Shape,
    pub loc: Locality,
}

/// The DAG.
#[derive(Clone, Default)]
pub struct Graph {
    nodes: Vec<(Node, Info)>,
    index: HashMap<Node, NodeId>,
}

impl Graph {
    /// The node `id`.
    pub fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id.0 as usize].0
    }

    /// Shape and locality of `id`.
    pub fn info(&self, id: NodeId) -> Info {
        self.nodes[id.0 as usize].1
    }

    /// Number of distinct nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True for an empty graph.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The literal value of `id`, if it is one.
    pub fn num(&self, id: NodeId) -> Option<f64> {
        match self.node(id) {
            Node::Num(b) => Some(f64::from_bits(*b)),
            _ => None,
        }
    }

    /// Children of a node.
    pub fn children(&self, id: NodeId) -> Vec<NodeId> {
        match self.node(id) {
            Node::Neg(a) | Node::Pow(a, _) | Node::Sum(a) => vec![*a],
            Node::Bin(_, a, b) => vec![*a, *b],
            Node::Call(_, args) => args.clone(),
            _ => vec![],
        }
    }

    /// Interns `node` (no folding).
    fn intern(&mut self, node: Node, info: Info) -> NodeId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = NodeId(self.nodes.len() as u32);
        self.nodes.push((node.clone(), info));
        self.index.insert(node, id);
        id
    }

    /// A literal.
    pub fn lit(&mut self, v: f64) -> NodeId {
        // -0.0 and 0.0 fold to the same literal
        let v = if v == 0.0 { 0.0 } else { v };
        self.intern(
            Node::Num(v.to_bits()),
            Info {
                shape: Shape::Scalar,
                loc: Locality::Const,
            },
        )
    }

    /// A leaf node.
    pub fn leaf(&mut self, node: Node, info: Info) -> NodeId {
        self.intern(node, info)
    }

    /// `node` interned as it is, its operands in the given order and nothing folded: for a
    /// pass that rebuilds a graph that was already folded ([`crate::passes::rebuild`]).
    pub fn as_is(&mut self, node: Node, info: Info) -> NodeId {
        self.intern(node, info)
    }

    /// `-a`, folded.
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        if let Some(v) = self.num(a) {
            return self.lit(-v);
        }
        if let Node::Neg(inner) = self.node(a) {
            return *inner;
        }
        let info = self.info(a);
        self.intern(Node::Neg(a), info)
    }

    /// `a op b`, folded and canonicalised.
    pub fn bin(&mut self, op: BinOp, a: NodeId, b: NodeId) -> NodeId {
        let (ia, ib) = (self.info(a), self.info(b));
        if let (Some(x), Some(y)) = (self.num(a), self.num(b)) {
            let v = match op {
                BinOp::Add => Some(x + y),
                BinOp::Sub => Some(x - y),
                BinOp::Mul => Some(x * y),
                BinOp::Div => Some(x / y),
                _ => None,
            };
            if let Some(v) = v {
                return self.lit(v);
            }
        }
        match (op, self.num(a), self.num(b)) {
            // x * 0 -> 0 assumes finite operands, which parameters and fields are.
            (BinOp::Mul, Some(0.0), _) | (BinOp::Mul, _, Some(0.0)) if ia.shape == ib.shape => {
                return self.lit(0.0)
            }
            (BinOp::Add, Some(0.0), _) | (BinOp::Mul, Some(1.0), _) => return b,
            (BinOp::Add | BinOp::Sub, _, Some(0.0)) | (BinOp::Mul | BinOp::Div, _, Some(1.0)) => {
                return a
            }
            _ => {}
        }
        let (a, b) = if matches!(op, BinOp::Add | BinOp::Mul) && b < a {
            (b, a)
        } else {
            (a, b)
        };
        let shape = match op {
            BinOp::Mul if ia.shape == Shape::Vector || ib.shape == Shape::Vector => Shape::Vector,
            BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => Shape::Scalar,
            _ => ia.shape,
        };
        self.intern(
            Node::Bin(op, a, b),
            Info {
                shape,
                loc: ia.loc.join(ib.loc),
            },
        )
    }

    /// A function call (not `sum_j`); a scalar function of literals is folded.
    pub fn call(&mut self, f: Func, args: Vec<NodeId>, shape: Shape) -> NodeId {
        let lits: Option<Vec<f64>> = args.iter().map(|&a| self.num(a)).collect();
        if let Some(v) = lits.and_then(|v| fold_call(f, &v)) {
            return self.lit(v);
        }
        let loc = args
            .iter()
            .fold(Locality::Const, |l, a| l.join(self.info(*a).loc));
        self.intern(Node::Call(f, args), Info { shape, loc })
    }

    /// `a^n`.
    pub fn pow(&mut self, a: NodeId, n: i32) -> NodeId {
        match n {
            1 => a,
            _ => {
                if let Some(v) = self.num(a) {
                    return self.lit(v.powi(n));
                }
                let info = self.info(a);
                self.intern(Node::Pow(a, n), info)
            }
        }
    }

    /// `sum_j(body)` with `i`-only and constant factors hoisted out.
    pub fn sum(&mut self, body: NodeId) -> NodeId {
        let mut factors = Vec::new();
        self.factors(body, false, &mut factors);
        let (hoisted, kept): (Vec<_>, Vec<_>) = factors
            .into_iter()
            .partition(|(f, _)| self.info(*f).loc <= Locality::I);
        // Scalar factors (and divisors) first, vector factors last: one vector multiply per
        // vector factor instead of carrying every scalar operation through both components.
        let (mut kept, vectors): (Vec<_>, Vec<_>) = kept
            .into_iter()
            .partition(|(f, _)| self.info(*f).shape == Shape::Scalar);
        kept.extend(vectors);
        let mut rest: Option<NodeId> = None;
        for (f, inv) in kept {
            rest = Some(match (rest, inv) {
                (None, false) => f,
                (None, true) => {
                    let one = self.lit(1.0);
                    self.bin(BinOp::Div, one, f)
                }
                (Some(r), false) => self.bin(BinOp::Mul, r, f),
                (Some(r), true) => self.bin(BinOp::Div, r, f),
            });
        }
        let rest = rest.unwrap_or_else(|| self.lit(1.0));
        let info = Info {
            shape: self.info(rest).shape,
            loc: Locality::I,
        };
        let mut out = self.intern(Node::Sum(rest), info);
        for (f, inv) in hoisted {
            out = self.bin(if inv { BinOp::Div } else { BinOp::Mul }, out, f);
        }
        out
    }

    /// Flattens a product `a * b / c ...` into `(factor, is_divisor)` in source order.
    fn factors(&self, id: NodeId, inv: bool, out: &mut Vec<(NodeId, bool)>) {
        match self.node(id) {
            Node::Bin(BinOp::Mul, a, b) => {
                let (a, b) = (*a, *b);
                self.factors(a, inv, out);
                self.factors(b, inv, out);
            }
            Node::Bin(BinOp::Div, a, b) if !inv => {
                let (a, b) = (*a, *b);
                self.factors(a, false, out);
                out.push((b, true));
            }
            _ => out.push((id, inv)),
        }
    }

    /// Every node reachable from `roots`, in topological (id) order; does not descend into
    /// `Sum` nodes when `stop_at_sums`.
    pub fn reachable(&self, roots: &[NodeId], stop_at_sums: bool) -> Vec<NodeId> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<NodeId> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.0 as usize], true) {
                continue;
            }
            if stop_at_sums && matches!(self.node(id), Node::Sum(_)) {
                continue;
            }
            stack.extend(self.children(id));
        }
        (0..self.nodes.len())
            .filter(|&k| seen[k])
            .map(|k| NodeId(k as u32))
            .collect()
    }

    /// One line `    %id = operation` per node `roots` reach, in node order: how the stages'
    /// `Display`s list an expression.
    pub fn write_nodes(
        &self,
        f: &mut impl fmt::Write,
        roots: &[NodeId],
        param_names: &[String],
    ) -> fmt::Result {
        for n in self.reachable(roots, false) {
            writeln!(f, "    %{} = {}", n.0, self.describe(n, param_names))?;
        }
        Ok(())
    }

    /// `d(id)/d(rho_i)`, for the equation of state; `None` for operations without a rule.
    pub fn derivative_rho(&mut self, id: NodeId) -> Option<NodeId> {
        let node = self.node(id).clone();
        Some(match node {
            Node::Num(_)
            | Node::Param(_)
            | Node::H
            | Node::Dim
            | Node::BodyForce
            | Node::W0
            | Node::Global(_) => self.lit(0.0),
            Node::Field(Storage::Rho, Locality::I) => self.lit(1.0),
            Node::Field(..) | Node::Pair(_) | Node::Sum(_) => return None,
            Node::Neg(a) => {
                let da = self.derivative_rho(a)?;
                self.neg(da)
            }
            Node::Bin(op, a, b) => {
                let (da, db) = (self.derivative_rho(a)?, self.derivative_rho(b)?);
                match op {
                    BinOp::Add => self.bin(BinOp::Add, da, db),
                    BinOp::Sub => self.bin(BinOp::Sub, da, db),
                    BinOp::Mul => {
                        let (x, y) = (self.bin(BinOp::Mul, da, b), self.bin(BinOp::Mul, a, db));
                        self.bin(BinOp::Add, x, y)
                    }
                    BinOp::Div => {
                        let (x, y) = (self.bin(BinOp::Mul, da, b), self.bin(BinOp::Mul, a, db));
                        let num = self.bin(BinOp::Sub, x, y);
                        let den = self.pow(b, 2);
                        self.bin(BinOp::Div, num, den)
                    }
                    _ => return None,
                }
            }
            Node::Pow(a, n) => {
                let da = self.derivative_rho(a)?;
                let k = self.lit(n as f64);
                let p = self.pow(a, n - 1);
                let kp = self.bin(BinOp::Mul, k, p);
                self.bin(BinOp::Mul, kp, da)
            }
            Node::Call(Func::Exp, args) => {
                let da = self.derivative_rho(args[0])?;
                self.bin(BinOp::Mul, id, da)
            }
            Node::Call(Func::Ln, args) => {
                let da = self.derivative_rho(args[0])?;
                self.bin(BinOp::Div, da, args[0])
            }
            Node::Call(Func::Tanh, args) => {
                // (1 - tanh^2) da
                let da = self.derivative_rho(args[0])?;
                let one = self.lit(1.0);
                let t2 = self.pow(id, 2);
                let s = self.bin(BinOp::Sub, one, t2);
                self.bin(BinOp::Mul, s, da)
            }
            Node::Call(Func::Pow, args) => {
                // d(a^b) = b a^(b-1) da + a^b ln(a) db
                let (a, b) = (args[0], args[1]);
                let (da, db) = (self.derivative_rho(a)?, self.derivative_rho(b)?);
                let one = self.lit(1.0);
                let b1 = self.bin(BinOp::Sub, b, one);
                let p = self.call(Func::Pow, vec![a, b1], Shape::Scalar);
                let bp = self.bin(BinOp::Mul, b, p);
                let first = self.bin(BinOp::Mul, bp, da);
                if self.num(db) == Some(0.0) {
                    first
                } else {
                    let ln = self.call(Func::Ln, vec![a], Shape::Scalar);
                    let lndb = self.bin(BinOp::Mul, ln, db);
                    let second = self.bin(BinOp::Mul, id, lndb);
                    self.bin(BinOp::Add, first, second)
                }
            }
            Node::Call(Func::Sqrt, args) => {
                let da = self.derivative_rho(args[0])?;
                let two = self.lit(2.0);
                let den = self.bin(BinOp::Mul, two, id);
                self.bin(BinOp::Div, da, den)
            }
            Node::Call(..) => return None,
        })
    }

    /// Lowers a checked expression, inlining the user pair definitions `pairs`
    /// ([`crate::check::Checked::pairs`]).
    pub fn lower(&mut self, t: &Typed, pairs: &[(Ident, Typed)]) -> NodeId {
        match &t.kind {
            TKind::Num(v) => self.lit(*v),
            TKind::Param(k) => self.leaf(
                Node::Param(*k),
                Info {
                    shape: t.shape,
                    loc: Locality::Const,
                },
            ),
            TKind::H => self.leaf(
                Node::H,
                Info {
                    shape: Shape::Scalar,
                    loc: Locality::Const,
                },
            ),
            TKind::Dim => self.leaf(
                Node::Dim,
                Info {
                    shape: Shape::Scalar,
                    loc: Locality::Const,
                },
            ),
            TKind::W0 => self.leaf(
                Node::W0,
                Info {
                    shape: Shape::Scalar,
                    loc: Locality::Const,
                },
            ),
            TKind::Global(k) => self.leaf(
                Node::Global(*k),
                Info {
                    shape: Shape::Scalar,
                    loc: Locality::Const,
                },
            ),
            TKind::BodyForce => self.leaf(
                Node::BodyForce,
                Info {
                    shape: Shape::Vector,
                    loc: Locality::Const,
                },
            ),
            TKind::Field(s, l) => self.leaf(
                Node::Field(*s, *l),
                Info {
                    shape: t.shape,
                    loc: *l,
                },
            ),
            TKind::Pair(PairTerm::GradW) => {
                let dx = self.pair(PairTerm::Dx);
                let f = self.pair(PairTerm::F);
                self.bin(BinOp::Mul, dx, f)
            }
            TKind::Pair(PairTerm::R) => {
                let r2 = self.pair(PairTerm::R2);
                self.call(Func::Sqrt, vec![r2], Shape::Scalar)
            }
            TKind::Pair(p) => self.pair(*p),
            TKind::UserPair(k) => self.lower(&pairs[*k].1, pairs),
            TKind::Neg(a) => {
                let a = self.lower(a, pairs);
                self.neg(a)
            }
            TKind::Bin(op, a, b) => {
                let (a, b) = (self.lower(a, pairs), self.lower(b, pairs));
                self.bin(*op, a, b)
            }
            TKind::Call(Func::SumJ, args) => {
                let body = self.lower(&args[0], pairs);
                self.sum(body)
            }
            TKind::Call(Func::Pow, args) => {
                let a = self.lower(&args[0], pairs);
                match args[1].kind {
                    // The check hands an integer power over as one literal.
                    TKind::Num(n) if crate::check::integer_power(n).is_some() => {
                        self.pow(a, n as i32)
                    }
                    _ => {
                        let b = self.lower(&args[1], pairs);
                        self.call(Func::Pow, vec![a, b], Shape::Scalar)
                    }
                }
            }
            TKind::Call(f, args) => {
                let args = args.iter().map(|a| self.lower(a, pairs)).collect();
                self.call(*f, args, t.shape)
            }
        }
    }

    /// A built-in pair term node.
    pub fn pair(&mut self, p: PairTerm) -> NodeId {
        let shape = if p == PairTerm::Dx {
            Shape::Vector
        } else {
            Shape::Scalar
        };
        self.leaf(
            Node::Pair(p),
            Info {
                shape,
                loc: Locality::Pair,
            },
        )
    }

    /// A readable one-line form of node `id` (children as `%k`).
    pub fn describe(&self, id: NodeId, param_names: &[String]) -> String {
        match self.node(id) {
            Node::Num(b) => format!("{}", f64::from_bits(*b)),
            Node::Param(k) => param_names
                .get(*k)
                .cloned()
                .unwrap_or_else(|| format!("param#{k}")),
            Node::H => "h".into(),
            Node::Dim => "d".into(),
            Node::BodyForce => "body_force".into(),
            Node::W0 => "W0".into(),
            Node::Global(k) => k.name().into(),
            Node::Field(s, l) => format!("{}_{}", s.name(), l.name()),
            Node::Pair(p) => p.name().into(),
            Node::Neg(a) => format!("-%{}", a.0),
            Node::Bin(op, a, b) => format!("%{} {} %{}", a.0, op.symbol(), b.0),
            Node::Call(f, args) => {
                format!(
                    "{}({})",
                    f.name(),
                    args.iter()
                        .map(|a| format!("%{}", a.0))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
            Node::Pow(a, n) => format!("pow(%{}, {n})", a.0),
            Node::Sum(a) => format!("sum_j(%{})", a.0),
        }
    }
}

/// The value of the scalar function `f` at literal arguments (`None` for the functions of
/// vectors and matrices, and for `select`, whose condition is not a literal).
fn fold_call(f: Func, v: &[f64]) -> Option<f64> {
    Some(match (f, v) {
        (Func::Sqrt, [x]) => x.sqrt(),
        (Func::Exp, [x]) => x.exp(),
        (Func::Ln, [x]) => x.ln(),
        (Func::Tanh, [x]) => x.tanh(),
        (Func::Abs, [x]) => x.abs(),
        (Func::Sign, [x]) => sign(*x),
        (Func::Min, [x, y]) => x.min(*y),
        (Func::Max, [x, y]) => x.max(*y),
        (Func::Clamp, [x, lo, hi]) => x.max(*lo).min(*hi),
        (Func::Pow, [x, y]) => x.powf(*y),
        _ => return None,
    })
}

/// `sign(x)` as the language defines it: 1 above zero, -1 below, 0 at zero (and NaN stays NaN).
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x
    }
}

impl fmt::Display for Graph {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for k in 0..self.nodes.len() {
            let id = NodeId(k as u32);
            let i = self.info(id);
            writeln!(
                f,
                "%{k} = {}   : {:?} {}",
                self.describe(id, &[]),
                i.shape,
                i.loc.name()
            )?;
        }
        Ok(())
    }
}
