//! The runtime's error type: what can stop a simulation from being set up or restored.
//!
//! A step that goes wrong is not an error of this kind: the monitor stops it with a
//! [`crate::monitor::MonitorReport`] naming the particle and the term, and the simulation
//! keeps its last good state.

use std::ops::Range;

/// A simulation that cannot be set up or restored, or a kernel that cannot be chosen.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// The minimum image needs each periodic axis at least twice the interaction radius.
    #[error("periodic axis {axis} has length {length}, which must be at least twice the interaction radius {radius}")]
    PeriodicAxisTooShort {
        axis: usize,
        length: f64,
        radius: f64,
    },
    /// A moving-wall group names wall particles that do not exist.
    #[error("moving wall group {group} covers walls {walls:?}, but there are {count}")]
    WallGroupOutOfRange {
        group: usize,
        walls: Range<usize>,
        count: usize,
    },
    /// A moving wall's prescribed velocity is not finite at one of its particles.
    #[error("moving wall group {group}: the velocity at {at:?} at t = 0 is not finite")]
    WallVelocityNotFinite { group: usize, at: Vec<f64> },
    /// The energy check needs a potential the force field does not have.
    #[error("the energy check needs the force field's potential (with f = -grad phi), and this field has none")]
    NoPotential,
    /// A support parameter given to a kernel whose support is fixed.
    #[error("the kernel `{kernel}` has a fixed support ({support} h) and no parameter")]
    FixedSupport { kernel: &'static str, support: f64 },
    /// A support that is not a positive multiple of `h`.
    #[error("the support of `{kernel}` is a positive multiple of h, not {support}")]
    BadSupport { kernel: &'static str, support: f64 },
    /// A state restored into a simulation it was not taken from.
    #[error("{0}")]
    StateMismatch(String),
}
