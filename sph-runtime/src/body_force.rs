//! Body force per unit mass (gravity, or a driving force), optionally ramped in.
//!
//! With a ramp time `T > 0` the force is `f(t) g`, with the smooth damping factor of
//! Adami et al. (2012) as used by PySPH's hydrostatic tank:
//! `f(t) = (sin((t/T - 1/2) pi) + 1) / 2` for `t < T`, `f = 1` afterwards.

use crate::vector::Vector;
use std::f64::consts::PI;

/// A constant body force `g`, ramped in over `ramp_time` (0 for none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyForce<const D: usize> {
    pub g: Vector<D>,
    pub ramp_time: f64,
}

impl<const D: usize> BodyForce<D> {
    /// No body force.
    pub fn none() -> Self {
        Self {
            g: Vector::<D>::zeros(),
            ramp_time: 0.0,
        }
    }

    /// The ramp factor `f(t)`.
    pub fn factor(&self, t: f64) -> f64 {
        if self.ramp_time > 0.0 && t < self.ramp_time {
            0.5 * ((t / self.ramp_time - 0.5) * PI).sin() + 0.5
        } else {
            1.0
        }
    }

    /// The force at time `t`.
    pub fn at(&self, t: f64) -> Vector<D> {
        self.g * self.factor(t)
    }
}
