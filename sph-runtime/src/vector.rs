//! Fixed-size vectors: the one place the spatial dimension `D` becomes a type.
//!
//! Every position, velocity and acceleration is a [`Vector<D>`], a stack-allocated
//! `nalgebra::SVector<f64, D>`. The runtime is written for any `D`; the scenes and schemes
//! shipped today use `D = 2`.

/// A `D`-component vector of `f64`.
pub type Vector<const D: usize> = nalgebra::SVector<f64, D>;

/// The 2D vector used by today's scenes.
pub type Vector2 = Vector<2>;
