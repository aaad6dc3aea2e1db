//! Stage 4, plan: what runs, in which order, reading and writing what.
//!
//! - **equation of state**: the equation `p = f(rho)` becomes the scheme's `pressure(rho)`;
//!   its derivative (taken symbolically) gives `density(p)` by Newton's method, the sound
//!   speed `c0 = sqrt(dp/drho)` at the reference density `rho(p = 0)`;
//! - **field passes**: an equation `rho = ...` containing `sum_j` (density by summation), or
//!   the equation of an auxiliary field (`grad_rho = inverse(sum_j(outer(..))) * sum_j(..)`,
//!   Antuono's renormalised gradient), is a pass of its own, run before the equation of state
//!   and the passes that read the new values (`grad_rho_j` in the density pass) — the case
//!   where one sum needs another's result. Auxiliary fields are written for fluid and wall
//!   rows; `rho` for fluid rows;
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
//!
//! **Effects.** Every rate term may belong to a named effect. An effect whose terms contain a
//! `sum_j` is *pair-level*: switching it changes what the pair passes compute. One that only
//! adds a per-particle term (a body force) is *row-level*: it is switched by a branch per
//! row, which costs nothing per pair. [`Plan::restrict`] gives the plan of one set of effects:
//! the terms of inactive effects are dropped, and with them every sum, pair term, gathered
//! field and pass that only they needed. [`Plan::variants`] lists the sets the scheme is
//! compiled for: every valid combination of the switchable pair-level effects (always-on
//! effects and row-level effects do not multiply the count) when there are at most
//! [`MAX_VARIANTS`], otherwise the sets the block names with `specialise:`, plus a generic
//! variant with run-time switches for any other set.

use crate::builtins::{Locality, PairTerm, Shape, Storage};
use crate::check::{Checked, Effects};
use crate::diagnostics::Diagnostics;
use crate::graph::{Graph, Node, NodeId};
use crate::lowering::Lowered;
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
    /// The sums of the `after_step` position updates, run once after each step.
    AfterStep,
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

/// One term of a rate, tagged with its effect (as the graph stage lowered it).
pub use crate::lowering::Term as PlannedTerm;

/// A rate written per row: the sum of its terms, in order. The `after_step` updates are
/// planned as the "rate" of `x` (field [`Storage::X`]): added to the positions once after the
/// step instead of integrated.
#[derive(Clone, Debug)]
pub struct PlannedRate {
    pub field: Storage,
    pub terms: Vec<PlannedTerm>,
    pub access: Access,
}

/// What the plan knows about one effect.
#[derive(Clone, Debug)]
pub struct EffectPlan {
    pub name: String,
    pub always: bool,
    /// Some term of the effect has a `sum_j`.
    pub pair_level: bool,
    /// Parameters its terms read (indices into the scheme's parameters).
    pub params: Vec<usize>,
    /// Rates it adds to.
    pub rates: Vec<Storage>,
    /// Reads `body_force`.
    pub body_force: bool,
}

impl EffectPlan {
    /// True when the effect only updates positions after the step (shifting): it is
    /// switched at run time in the after-step pass and does not multiply the rate variants.
    pub fn only_after_step(&self) -> bool {
        !self.rates.is_empty() && self.rates.iter().all(|&r| r == Storage::X)
    }
}

/// Most effect sets compiled without a `specialise:` item.
pub const MAX_VARIANTS: usize = 16;

/// The compiled plan of a scheme.
#[derive(Clone)]
pub struct Plan {
    pub graph: Graph,
    pub param_names: Vec<String>,
    /// `p(rho)`, and its derivative: the equation of state, or, when the pressure is evolved
    /// by its own rate, the acoustic relation `c0^2 (rho - rho0)` (initial states, wall
    /// densities and energies use it; the runtime does not apply it during the run).
    pub eos: (NodeId, NodeId),
    /// True when `p` has a rate `d(p)/dt` instead of an equation of state.
    pub evolves_p: bool,
    /// The block's `limit viscous: ...`: the kinematic viscosity's node, and the parameters
    /// one active effect must read for the limit to be in force.
    pub viscous_limit: Option<(NodeId, Vec<String>)>,
    pub sums: Vec<SumSlot>,
    /// Field passes first, then the density and momentum passes.
    pub passes: Vec<PairPass>,
    /// Fields defined by equations with sums: `(field, expression)`, in pass order.
    pub fields: Vec<(Storage, NodeId)>,
    pub rates: Vec<PlannedRate>,
    /// The scheme's effects, in the order of [`Checked::effects`].
    pub effects: Vec<EffectPlan>,
    /// Groups of which at most one effect may be on.
    pub exclusive: Vec<Vec<usize>>,
    /// The effects this plan computes (bit `k` for effect `k`); all bits for the whole scheme.
    pub active: u64,
    /// The effect sets compiled into specialised code.
    pub variants: Vec<u64>,
    /// True when `variants` covers every valid set (no generic variant is needed).
    pub complete: bool,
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

/// Builds the plan of a checked scheme from its graph.
pub fn plan(checked: &Checked, lowered: &Lowered, diag: &mut Diagnostics) -> Option<Plan> {
    let g = lowered.graph.clone();
    let fields = lowered.fields.clone();
    let rates: Vec<PlannedRate> = lowered
        .rates
        .iter()
        .map(|r| PlannedRate {
            field: r.field,
            terms: r.terms.clone(),
            access: Access::Write,
        })
        .collect();
    let effects = effect_plans(&g, checked, &rates);
    let exclusive = checked.effects.exclusive.clone();
    let (variants, complete) = variants(&effects, &checked.effects, checked, diag)?;
    let (sums, passes) = schedule(&g, &fields, &rates);
    Some(Plan {
        graph: g,
        param_names: lowered.param_names.clone(),
        eos: lowered.eos,
        evolves_p: lowered.evolves_p,
        viscous_limit: lowered.viscous_limit.clone(),
        sums,
        passes,
        fields,
        rates,
        effects,
        exclusive,
        active: u64::MAX,
        variants,
        complete,
    })
}

/// What each effect's terms need.
fn effect_plans(g: &Graph, checked: &Checked, rates: &[PlannedRate]) -> Vec<EffectPlan> {
    checked
        .effects
        .decls
        .iter()
        .map(|d| {
            let mut e = EffectPlan {
                name: d.name.clone(),
                always: d.always,
                pair_level: false,
                params: Vec::new(),
                rates: Vec::new(),
                body_force: false,
            };
            for r in rates {
                for t in r
                    .terms
                    .iter()
                    .filter(|t| t.effect.as_deref() == Some(&d.name))
                {
                    if !e.rates.contains(&r.field) {
                        e.rates.push(r.field);
                    }
                    for n in g.reachable(&[t.expr], false) {
                        match *g.node(n) {
                            Node::Sum(_) => e.pair_level = true,
                            Node::BodyForce => e.body_force = true,
                            Node::Param(k) if !e.params.contains(&k) => e.params.push(k),
                            _ => {}
                        }
                    }
                }
            }
            e.params.sort_unstable();
            e
        })
        .collect()
}

/// The effect sets to compile (see the module docs), and whether they are all the valid ones.
fn variants(
    effects: &[EffectPlan],
    decls: &Effects,
    checked: &Checked,
    diag: &mut Diagnostics,
) -> Option<(Vec<u64>, bool)> {
    let mut fixed = 0u64; // always-on, row-level and after-step effects: in every variant
    let mut free = Vec::new(); // switchable pair-level effects
    for (k, e) in effects.iter().enumerate() {
        if e.always || !e.pair_level || e.only_after_step() {
            fixed |= 1 << k;
        } else {
            free.push(k);
        }
    }
    let valid: Option<Vec<u64>> = (free.len() <= 20).then(|| {
        (0u64..1 << free.len())
            .map(|bits| {
                free.iter()
                    .enumerate()
                    .filter(|(b, _)| bits & (1 << b) != 0)
                    .fold(fixed, |m, (_, &k)| m | (1 << k))
            })
            .filter(|&m| !decls.contradicts(m))
            .collect()
    });
    match (&decls.specialise, valid) {
        (None, Some(all)) if all.len() <= MAX_VARIANTS => Some((all, true)),
        (None, _) => {
            let names: Vec<&str> = free.iter().map(|&k| effects[k].name.as_str()).collect();
            diag.error(
                checked.name.span(),
                format!(
                    "the switchable pair effects ({}) combine in more than {MAX_VARIANTS} ways: name the sets to compile with `specialise: [{}], [];` (other sets run a generic variant)",
                    names.join(", "),
                    names.first().copied().unwrap_or("")
                ),
            );
            None
        }
        (Some(sets), valid) => {
            let mut list: Vec<u64> = Vec::new();
            for set in sets {
                let m = set.iter().fold(0u64, |m, &k| m | (1 << k));
                // Only the switchable pair-level part tells variants apart.
                let m = fixed | free.iter().fold(0, |acc, &k| acc | (m & (1 << k)));
                if !list.contains(&m) {
                    list.push(m);
                }
            }
            let complete = valid.is_some_and(|v| v.iter().all(|m| list.contains(m)));
            Some((list, complete))
        }
    }
}

/// Sums and pair passes for `rates` (and the field equations).
fn schedule(
    g: &Graph,
    fields: &[(Storage, NodeId)],
    rates: &[PlannedRate],
) -> (Vec<SumSlot>, Vec<PairPass>) {
    let mut sums: Vec<SumSlot> = Vec::new();
    let mut passes = Vec::new();
    let mut roots: Vec<(PassKind, Vec<NodeId>)> = fields
        .iter()
        .map(|&(f, e)| (PassKind::Field(f), vec![e]))
        .collect();
    // The scalar rates (density, and an evolved pressure) share the density pass.
    for (kind, fields) in [
        (PassKind::Density, &[Storage::Rho, Storage::P][..]),
        (PassKind::Momentum, &[Storage::U][..]),
        (PassKind::AfterStep, &[Storage::X][..]),
    ] {
        let terms: Vec<NodeId> = rates
            .iter()
            .filter(|r| fields.contains(&r.field))
            .flat_map(|r| r.terms.iter().map(|t| t.expr))
            .collect();
        if !terms.is_empty() {
            roots.push((kind, terms));
        }
    }
    for (kind, roots) in roots {
        let mut slots = Vec::new();
        for n in g.reachable(&roots, true) {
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
    (sums, passes)
}

impl Plan {
    /// The plan of the effect set `active` (bit `k` for effect `k`): the terms of the other
    /// effects dropped, and the sums, pair terms, gathers and passes only they needed.
    pub fn restrict(&self, active: u64) -> Plan {
        let mut plan = self.clone();
        plan.active = active;
        for r in &mut plan.rates {
            let keep: Vec<PlannedTerm> = r
                .terms
                .iter()
                .filter(|t| {
                    t.effect
                        .as_deref()
                        .and_then(|e| self.effects.iter().position(|p| p.name == e))
                        .is_none_or(|k| active & (1 << k) != 0)
                })
                .cloned()
                .collect();
            r.terms = keep;
        }
        plan.rates.retain(|r| !r.terms.is_empty());
        let (sums, passes) = schedule(&plan.graph, &plan.fields, &plan.rates);
        plan.sums = sums;
        plan.passes = passes;
        plan
    }

    /// The effects (`-` for untagged terms) whose terms read sum slot `k`.
    pub fn sum_effects(&self, k: usize) -> Vec<&str> {
        let node = self.sums[k].node;
        let mut out: Vec<&str> = Vec::new();
        for r in &self.rates {
            for t in &r.terms {
                let name = t.effect.as_deref().unwrap_or("-");
                if !out.contains(&name) && self.graph.reachable(&[t.expr], true).contains(&node) {
                    out.push(name);
                }
            }
        }
        for &(_, e) in &self.fields {
            if !out.contains(&"-") && self.graph.reachable(&[e], true).contains(&node) {
                out.push("-");
            }
        }
        out
    }

    /// The names of the effects of `set`.
    pub fn effect_names(&self, set: u64) -> Vec<&str> {
        self.effects
            .iter()
            .enumerate()
            .filter(|(k, _)| set & (1 << k) != 0)
            .map(|(_, e)| e.name.as_str())
            .collect()
    }
}

impl Plan {
    /// Writes the per-row nodes of `root`, sums shown as their accumulator `S<k>`.
    fn write_assembly(&self, f: &mut fmt::Formatter<'_>, roots: &[NodeId]) -> fmt::Result {
        let g = &self.graph;
        for n in g.reachable(roots, true) {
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
        if !self.effects.is_empty() {
            let list: Vec<String> = self
                .effects
                .iter()
                .enumerate()
                .map(|(k, e)| {
                    let mut tags = Vec::new();
                    if e.always {
                        tags.push("always");
                    }
                    tags.push(if e.pair_level { "pair" } else { "per row" });
                    if self.active & (1 << k) == 0 {
                        tags.push("off");
                    }
                    format!("{} ({})", e.name, tags.join(", "))
                })
                .collect();
            writeln!(f, "effects: {}", list.join(", "))?;
        }
        let eos = if self.evolves_p {
            "pressure evolved by d(p)/dt; acoustic relation for initial and wall states"
        } else {
            "equation of state"
        };
        writeln!(
            f,
            "{eos}: p = %{}   (dp/drho = %{})",
            self.eos.0 .0, self.eos.1 .0
        )?;
        g.write_nodes(f, &[self.eos.0, self.eos.1], &self.param_names)?;
        if let Some((nu, params)) = &self.viscous_limit {
            let when = if params.is_empty() {
                "always".to_string()
            } else {
                format!("while one active effect reads {}", params.join(" and "))
            };
            writeln!(f, "viscous limit: nu = %{} ({when})", nu.0)?;
            g.write_nodes(f, &[*nu], &self.param_names)?;
        }
        for pass in &self.passes {
            let rows = match pass.kind {
                PassKind::Field(_) => "fluid rows, before the equation of state",
                PassKind::Density => "fluid rows, and wall rows when walls evolve density",
                PassKind::Momentum => "fluid rows",
                PassKind::AfterStep => "fluid rows, once after each step",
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
                    "  S{k} += %{}   ({:?}, {:?}; {})",
                    s.body.0,
                    s.shape,
                    s.access,
                    self.sum_effects(k).join(", ")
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
            self.write_assembly(f, &[expr])?;
        }
        for r in &self.rates {
            if r.field == Storage::X {
                writeln!(
                    f,
                    "after the step, x += (per fluid row, effects switched at run time):"
                )?;
            } else {
                writeln!(f, "rate d({})/dt ({:?} per row):", r.field.name(), r.access)?;
            }
            for t in &r.terms {
                let level = match t.effect.as_deref() {
                    Some(e)
                        if self
                            .effects
                            .iter()
                            .any(|p| p.name == e && !p.pair_level && !p.always) =>
                    {
                        "   (per-row term, switched at run time)"
                    }
                    _ => "",
                };
                writeln!(
                    f,
                    "  [{}] %{}{level}",
                    t.effect.as_deref().unwrap_or("-"),
                    t.expr.0
                )?;
            }
            let roots: Vec<NodeId> = r.terms.iter().map(|t| t.expr).collect();
            self.write_assembly(f, &roots)?;
            let sum: Vec<String> = roots.iter().map(|n| format!("%{}", n.0)).collect();
            if r.field == Storage::X {
                writeln!(f, "    x += {}", sum.join(" + "))?;
            } else {
                writeln!(f, "    d({})/dt = {}", r.field.name(), sum.join(" + "))?;
            }
        }
        Ok(())
    }
}
