//! What a simulation that is one rank of a run over several processes asks of the others:
//! the [`Halo`] a [`crate::Simulation`] is given by [`crate::Simulation::distribute`].
//!
//! A rank stores the particles it owns and copies of the particles other ranks own within
//! reach of its own (its halo), all in one [`crate::Particles`] set sorted by kind and global
//! id, fluid first. That order is what makes a run over `P` ranks equal the single-process
//! run bit for bit: the neighbour search sorts each row by column, so a row of an owned
//! particle lists the same neighbours in the same order as it does in one process (global id
//! order), and every pair sum is folded in the same order; `j < n_fluid` still tells fluid
//! from wall.
//!
//! Everything particle-local (equation of state, kicks, drifts, moving walls) is computed on
//! halo copies too, from the same inputs, so it gives the owner's bits. What a halo copy
//! cannot compute is a pair sum: its neighbourhood is cut at the halo's edge. So after every
//! pass whose result a later step reads, the owners' results are copied over the halo copies
//! (a halo exchange): the fields defined by sums, the wall model's wall values, the rates,
//! the shifted positions and the surface classes. Global maxima (the time step's inputs, the
//! shifting's velocity scale) and the monitor's decision are reductions over all ranks, exact
//! in any order. [`crate::halo_exchange`] implements it over a
//! [`crate::transport::Transport`].

use crate::free_surface::SurfaceClass;
use crate::particles::Particles;
use crate::scheme::{RateSet, Rates};

/// A per-particle field a halo exchange copies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    /// `x`.
    Position,
    /// `u`.
    Velocity,
    /// `ug`, the velocity a wall shows the viscous terms.
    GhostVelocity,
    /// `rho`.
    Density,
    /// `p`.
    Pressure,
    /// Every auxiliary column.
    Aux,
}

/// Which halo copies an exchange updates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Copies {
    /// Fluid and wall copies.
    All,
    /// Fluid copies only.
    Fluid,
    /// Wall copies only.
    Walls,
}

/// What a rank keeps per particle and must move with it when particles change rank.
pub struct Local<'a, const D: usize> {
    pub particles: &'a mut Particles<D>,
    pub rates: &'a mut Rates<D>,
    /// The fluid particles' surface classes (empty before the first surface-aware shift).
    pub surface: &'a mut Vec<SurfaceClass>,
}

/// A simulation's link to the other ranks of its run.
pub trait Halo<const D: usize>: Send {
    /// This rank's number, `0..ranks`.
    fn rank(&self) -> usize;
    /// The number of ranks.
    fn ranks(&self) -> usize;
    /// At the start of a step (every rank at the same step): when the halo is due to be
    /// rebuilt (particles moved far enough to leave it, or `force`), moves particles to
    /// their owners, rebalances if due, and rebuilds the halo. True when the local set
    /// changed (the pair list must then be found afresh).
    fn redistribute(&mut self, local: Local<'_, D>, force: bool) -> bool;
    /// Copies the owners' values of `fields` over the halo copies of kind `copies`.
    fn copy_fields(&mut self, p: &mut Particles<D>, fields: &[Field], copies: Copies);
    /// Copies the owners' rates of `set` over the halo copies' rows.
    fn copy_rates(&mut self, rates: &mut Rates<D>, set: RateSet);
    /// Copies the owners' surface classes over the halo copies' (fluid rows).
    fn copy_classes(&mut self, classes: &mut [SurfaceClass]);
    /// Copies the owners' `values` (`width` per fluid particle, fluid rows) over the halo
    /// copies': the per-particle results of a pass that a later pass reads at neighbours.
    fn copy_fluid_values(&mut self, values: &mut [f64], width: usize);
    /// The largest `value` of all ranks.
    fn max(&mut self, value: f64) -> f64;
    /// The sums over all ranks of `values` (each rank's the same length), added in rank
    /// order: the same bits on every rank.
    fn sum(&mut self, values: &[f64]) -> Vec<f64>;
    /// The first rank (lowest number) whose `value` is `Some`, with it.
    fn first(&mut self, value: Option<u32>) -> Option<(usize, u32)>;
    /// Every rank's `bytes` at rank 0, in rank order (`None` on the others): output.
    fn gather_bytes(&mut self, bytes: &[u8]) -> Option<Vec<Vec<u8>>>;
    /// Per local particle: true for the particles this rank owns, false for halo copies.
    fn owned(&self) -> &[bool];
    /// What the halo has done so far.
    fn stats(&self) -> HaloStats;
}

/// What a rank's halo has done so far, and what it holds now.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct HaloStats {
    /// Particles this rank owns now.
    pub owned: u64,
    /// Halo copies it holds now.
    pub halo: u64,
    /// Copies of its particles the other ranks hold now (what one exchange sends).
    pub shared: u64,
    /// Bytes of one whole particle as a rebuild sends it (state, auxiliary columns, rates,
    /// surface class): what an exchange would send per copy if it shipped whole particles.
    pub record_bytes: u64,
    /// Halo rebuilds (the first distribution included).
    pub rebuilds: u64,
    /// Recuts of the key ranges (the first included).
    pub rebalances: u64,
    /// Particles this rank sent to a new owner.
    pub migrated: u64,
    /// Halo exchanges between rebuilds (each a message to every rank that copies some of
    /// this rank's particles).
    pub exchanges: u64,
    /// Messages and bytes this rank sent in them.
    pub exchange_messages: u64,
    pub exchange_bytes: u64,
    /// All-gathers (global maxima, the monitor's decision, imbalance, recuts): each costs
    /// `log2 P` latencies.
    pub reductions: u64,
    /// Messages and bytes this rank sent in rebuilds (migration and halo copies).
    pub rebuild_messages: u64,
    pub rebuild_bytes: u64,
}
