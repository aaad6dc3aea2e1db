//! A body force that depends on position and time, `f(x, t)` per unit mass (a central force,
//! a tank's sloshing acceleration), besides the scheme's constant body force
//! ([`crate::body_force`]).
//!
//! The runtime adds it to every fluid particle's momentum rate after the scheme's own rates,
//! `du_i/dt += f(x_i, t)`, at the state the rates are taken at (the step's start, or its end
//! after the drift), so it enters the time-step limit on the acceleration too. Pair terms
//! that read the scheme's body force (Fourtakas' hydrostatic correction) do not see it.

use crate::vector::Vector;
use std::fmt;

/// A position- and time-dependent force per unit mass.
pub trait ForceField<const D: usize>: Send + Sync + fmt::Debug {
    fn force(&self, x: &Vector<D>, t: f64) -> Vector<D>;
}
