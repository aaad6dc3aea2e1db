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

//!
//! **Files.** This file holds the plan's types and [`plan`]; `effects.rs` what each effect
//! needs, the effect sets compiled ([`Plan::variants`]) and [`Plan::restrict`];
//! `schedule.rs` the sums and passes of a set of rates; `display.rs` the plan as text
//! (`sph explain --stage plan`).

use crate::builtins::{Locality, PairTerm, Shape, Storage};
use crate::check::Checked;
use crate::graph::{Graph, NodeId};
use crate::lowering::Lowered;

mod display;
mod effects;
mod schedule;

use effects::{effect_plans, variants};
use schedule::schedule;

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

/// Builds the plan of a checked scheme from its graph. A checked scheme always has one:
/// every error is the check's.
pub fn plan(checked: &Checked, lowered: &Lowered) -> Plan {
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
    let (variants, complete) = variants(&effects, &checked.effects);
    let (sums, passes) = schedule(&g, &fields, &rates);
    Plan {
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
    }
}
