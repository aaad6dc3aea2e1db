//! Stage 4, plan: what runs, in which order, reading and writing what.
//!
//! - **equation of state**: the equation `p = f(rho)` becomes the scheme's `pressure(rho)`;
//!   its derivative (taken symbolically) gives `density(p)` by Newton's method, the sound
//!   speed `c0 = sqrt(dp/drho)` at the reference density `rho(p = 0)`;
//! - **field passes**: an equation `rho = ...` containing `sum_j` (density by summation) is a
//!   pass of its own, run before the equation of state and the momentum pass that reads the
//!   new values — the case where one sum needs another's result;
//! - **pair passes**: every `sum_j` of the `d(rho)/dt` terms goes into the *density* pass,
//!   every `sum_j` of `d(u)/dt` into the *momentum* pass. A pass is one loop over the pair
//!   list; each pair's geometry and kernel are evaluated once for all of its sums. Asked for
//!   both rates at once, the two passes fuse into one. Each sum is an accumulator with
//!   access mode *accumulate* (zeroed per row, `+=` per pair); each rate is *written* once per
//!   row after the pass.
//! - **rate assembly**: per row, the `i`-level expression of each rate with the sums read
//!   from the accumulators.
//!
//! Rows: density rates for fluid particles and, when walls evolve their density (DBC), for
//! wall particles; momentum rates for fluid particles.

use crate::builtins::{Locality, PairTerm, Shape, Storage};
use crate::check::Checked;
use crate::diagnostics::Diagnostics;
use crate::graph::{Graph, Node, NodeId};
use crate::syntax::BinOp;
use std::fmt;

/// How a planned value is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// Zeroed per row, `+=` once per pair.
    Accumulate,
    /// Written once per row.
    Write,
}

/// One accumulator of a pair pass.
#[derive(Clone, Debug)]
pub struct SumSlot {
    /// The `Sum` node.
    pub node: NodeId,
    /// The per-pair body.
    pub body: NodeId,
    pub shape: Shape,
    pub access: Access,
}

/// What a pass computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PassKind {
    /// A field defined by an equation with sums, written before the other passes.
    Field(Storage),
    /// The sums of `d(rho)/dt`.
    Density,
    /// The sums of `d(u)/dt`.
    Momentum,
}

/// One loop over the pair list.
#[derive(Clone, Debug)]
pub struct PairPass {
    pub kind: PassKind,
    /// Indices into [`Plan::sums`].
    pub sums: Vec<usize>,
    /// Pair-level nodes the pass evaluates per pair, in order.
    pub pair_nodes: Vec<NodeId>,
    /// Built-in pair terms the pass needs.
    pub pair_terms: Vec<PairTerm>,
    /// Fields gathered per pair (of `j`, and of `i`).
    pub gathers: Vec<(Storage, Locality)>,
}

/// One term of a rate, tagged with its effect.
#[derive(Clone, Debug)]
pub struct PlannedTerm {
    pub effect: Option<String>,
    pub expr: NodeId,
}

/// A rate written per row.
#[derive(Clone, Debug)]
pub struct PlannedRate {
    pub field: Storage,
    pub terms: Vec<PlannedTerm>,
    /// The sum of the terms.
    pub total: NodeId,
    pub access: Access,
}

/// The compiled plan of a scheme.
pub struct Plan {
    pub graph: Graph,
    pub param_names: Vec<String>,
    /// `p(rho)`, and its derivative.
    pub eos: (NodeId, NodeId),
    pub sums: Vec<SumSlot>,
    /// Field passes first, then the density and momentum passes.
    pub passes: Vec<PairPass>,
    /// Fields defined by equations with sums: `(field, expression)`, in pass order.
    pub fields: Vec<(Storage, NodeId)>,
    pub rates: Vec<PlannedRate>,
}

impl Plan {
    /// The pass of `kind`, if the scheme has one.
    pub fn pass(&self, kind: PassKind) -> Option<&PairPass> {
        self.passes.iter().find(|p| p.kind == kind)
    }

    /// The rate of `field`, if any.
    pub fn rate(&self, field: Storage) -> Option<&PlannedRate> {
        self.rates.iter().find(|r| r.field == field)
    }
}

/// Builds the plan of a checked scheme.
pub fn plan(checked: &Checked, diag: &mut Diagnostics) -> Option<Plan> {
    let mut g = Graph::default();
    let param_names: Vec<String> = checked.params.iter().map(|p| p.name.to_string()).collect();

    // Equation of state.
    let Some(eq) = checked.equations.iter().find(|e| e.target == Storage::P) else {
        diag.error(
            checked.name.span(),
            "no equation of state: add `p = ...` as a function of `rho` and parameters",
        );
        return None;
    };
    let mut fields = Vec::new();
    for e in checked.equations.iter().filter(|e| e.target != Storage::P) {
        if e.target != Storage::Rho {
            diag.error_range(
                e.expr.span,
                e.expr.last,
                format!(
                    "`{}` evolves by its rate; only `rho` and `p` may be given by equations",
                    e.target.name()
                ),
            );
            continue;
        }
        let expr = g.lower(&e.expr, checked);
        let reads_body_force = g
            .reachable(&[expr], false)
            .iter()
            .any(|&n| matches!(g.node(n), Node::BodyForce));
        if reads_body_force {
            diag.error_range(
                e.expr.span,
                e.expr.last,
                "`body_force` belongs in rate terms, not in a field equation",
            );
            continue;
        }
        fields.push((e.target, expr));
    }
    let eos = g.lower(&eq.expr, checked);
    let only_rho = g.reachable(&[eos], false).iter().all(|&n| match g.node(n) {
        Node::Field(s, _) => *s == Storage::Rho,
        Node::Sum(_) | Node::Pair(_) | Node::BodyForce => false,
        _ => true,
    });
    if !only_rho {
        diag.error_range(
            eq.expr.span,
            eq.expr.last,
            "the equation of state may depend only on `rho` and parameters",
        );
        return None;
    }
    let Some(deos) = g.derivative_rho(eos) else {
        diag.error_range(
            eq.expr.span,
            eq.expr.last,
            "cannot differentiate this equation of state (use + - * /, pow, exp, sqrt)",
        );
        return None;
    };

    // Rates, term by term.
    let mut rates: Vec<PlannedRate> = Vec::new();
    for r in &checked.rates {
        let expr = g.lower(&r.expr, checked);
        let term = PlannedTerm {
            effect: r.effect.clone(),
            expr,
        };
        match rates.iter_mut().find(|p| p.field == r.field) {
            Some(p) => {
                p.total = g.bin(BinOp::Add, p.total, expr);
                p.terms.push(term);
            }
            None => rates.push(PlannedRate {
                field: r.field,
                terms: vec![term],
                total: expr,
                access: Access::Write,
            }),
        }
    }
    if !rates.iter().any(|r| r.field == Storage::U) {
        diag.error(
            checked.name.span(),
            "no momentum equation: add terms `d(u)/dt += ...`",
        );
    }
    if !diag.is_empty() {
        return None;
    }

    // Sums and passes.
    let mut sums: Vec<SumSlot> = Vec::new();
    let mut passes = Vec::new();
    let mut roots: Vec<(PassKind, NodeId)> = fields
        .iter()
        .map(|&(f, e)| (PassKind::Field(f), e))
        .collect();
    for (field, kind) in [
        (Storage::Rho, PassKind::Density),
        (Storage::U, PassKind::Momentum),
    ] {
        if let Some(rate) = rates.iter().find(|r| r.field == field) {
            roots.push((kind, rate.total));
        }
    }
    for (kind, root) in roots {
        let mut slots = Vec::new();
        for n in g.reachable(&[root], true) {
            if let Node::Sum(body) = *g.node(n) {
                let k = match sums.iter().position(|s| s.node == n) {
                    Some(k) => k,
                    None => {
                        sums.push(SumSlot {
                            node: n,
                            body,
                            shape: g.info(n).shape,
                            access: Access::Accumulate,
                        });
                        sums.len() - 1
                    }
                };
                slots.push(k);
            }
        }
        if slots.is_empty() {
            continue;
        }
        let bodies: Vec<NodeId> = slots.iter().map(|&k| sums[k].body).collect();
        let pair_nodes = g.reachable(&bodies, false);
        let mut pair_terms = Vec::new();
        let mut gathers = Vec::new();
        for &n in &pair_nodes {
            match *g.node(n) {
                Node::Pair(t) => pair_terms.push(t),
                Node::Field(s, l) => gathers.push((s, l)),
                _ => {}
            }
        }
        passes.push(PairPass {
            kind,
            sums: slots,
            pair_nodes,
            pair_terms,
            gathers,
        });
    }
    Some(Plan {
        graph: g,
        param_names,
        eos: (eos, deos),
        sums,
        passes,
        fields,
        rates,
    })
}

impl Plan {
    /// Writes the per-row nodes of `root`, sums shown as their accumulator `S<k>`.
    fn write_assembly(&self, f: &mut fmt::Formatter<'_>, root: NodeId) -> fmt::Result {
        let g = &self.graph;
        for n in g.reachable(&[root], true) {
            let text = match g.node(n) {
                Node::Sum(_) => match self.sums.iter().position(|s| s.node == n) {
                    Some(k) => format!("S{k}"),
                    None => "S?".into(),
                },
                _ => g.describe(n, &self.param_names),
            };
            writeln!(f, "    %{} = {text}", n.0)?;
        }
        Ok(())
    }
}

impl fmt::Display for Plan {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let g = &self.graph;
        let d = |id: NodeId| g.describe(id, &self.param_names);
        writeln!(
            f,
            "equation of state: p = %{}   (dp/drho = %{})",
            self.eos.0 .0, self.eos.1 .0
        )?;
        for n in g.reachable(&[self.eos.0, self.eos.1], false) {
            writeln!(f, "    %{} = {}", n.0, d(n))?;
        }
        for pass in &self.passes {
            let rows = match pass.kind {
                PassKind::Field(_) => "fluid rows, before the equation of state",
                PassKind::Density => "fluid rows, and wall rows when walls evolve density",
                PassKind::Momentum => "fluid rows",
            };
            writeln!(f, "pair pass `{:?}` over {rows}:", pass.kind)?;
            let terms: Vec<&str> = pass.pair_terms.iter().map(|t| t.name()).collect();
            writeln!(f, "  pair terms: {}", terms.join(", "))?;
            let gathers: Vec<String> = pass
                .gathers
                .iter()
                .map(|(s, l)| format!("{}_{}", s.name(), l.name()))
                .collect();
            writeln!(f, "  gathers: {}", gathers.join(", "))?;
            writeln!(f, "  per pair:")?;
            for &n in &pass.pair_nodes {
                let i = g.info(n);
                writeln!(
                    f,
                    "    %{} = {}   : {:?} {}",
                    n.0,
                    d(n),
                    i.shape,
                    i.loc.name()
                )?;
            }
            for &k in &pass.sums {
                let s = &self.sums[k];
                writeln!(
                    f,
                    "  S{k} += %{}   ({:?}, {:?})",
                    s.body.0, s.shape, s.access
                )?;
            }
        }
        for &(field, expr) in &self.fields {
            writeln!(
                f,
                "field {} = %{} (Write per fluid row, after its pass):",
                field.name(),
                expr.0
            )?;
            self.write_assembly(f, expr)?;
        }
        for r in &self.rates {
            writeln!(f, "rate d({})/dt ({:?} per row):", r.field.name(), r.access)?;
            for t in &r.terms {
                writeln!(
                    f,
                    "  [{}] %{}",
                    t.effect.as_deref().unwrap_or("-"),
                    t.expr.0
                )?;
            }
            self.write_assembly(f, r.total)?;
        }
        Ok(())
    }
}
