//! The kernel values of a momentum pass, kept for the density pass that follows it at the
//! same positions.
//!
//! Kick-drift-kick ([`crate::integrator::kick_drift_kick`]) closes step `n` with the momentum
//! rates at `x_{n+1}` and opens step `n + 1` with the density rates at the same `x_{n+1}`, over
//! the same pair list (only the velocities were kicked in between). `W(r_ij)` and
//! `F(r_ij) = -(1/r) dW/dr` at every stored pair are therefore the same numbers in both
//! passes. A generated momentum pass asked to [`keep`](KernelCache::keep) them writes the
//! values the scheme's density pass reads into one column per value, in pair-list order (one
//! `f64` per stored pair and value); the density pass then reads them instead of a square root,
//! a branch and the kernel's polynomial per pair. The stored value is the one the momentum pass
//! computed from the same `r^2`, so the density rates are the same bits with or without it.
//!
//! Whoever moves the particles or renews the pair list must [`invalidate`](KernelCache::invalidate)
//! the values ([`crate::simulation::Simulation`] does it in its pair-list update, the one
//! place positions become a new list). A [`crate::scheme::Rates`] made by anyone else never
//! keeps values (`keep` is false by default), so a caller that moves particles between its
//! own calls is never handed stale ones.

/// Kernel values per stored pair of the rows `0..n_fluid` of the last momentum pass.
#[derive(Clone, Debug, Default)]
pub struct KernelCache {
    /// Set by the caller: the next momentum-only pass stores its kernel values.
    pub keep: bool,
    /// True once a momentum pass stored values for the current pair list and positions.
    pub valid: bool,
    /// `F` per pair (a scheme whose density pass reads `F` only).
    pub f: Vec<f64>,
    /// `W` per pair (a density pass that reads `W` only).
    pub w: Vec<f64>,
    /// `(W, F)` per pair (a density pass that reads both).
    pub wf: Vec<(f64, f64)>,
}

impl KernelCache {
    /// The stored values no longer describe the particles (they moved, or the pair list was
    /// renewed).
    pub fn invalidate(&mut self) {
        self.valid = false;
    }
}

/// A cache is never part of what two sets of rates are: they compare equal whatever either
/// holds.
impl PartialEq for KernelCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}
