//! Fixed-size vectors: the one place the spatial dimension `D` becomes a type.
//!
//! Every position, velocity and acceleration is a [`Vector<D>`], a stack-allocated
//! `nalgebra::SVector<f64, D>`. The runtime is written for any `D`; the scene files use
//! `D = 2`, and the library's schemes are compiled for `D = 2` and `D = 3`.

/// A `D`-component vector of `f64`.
pub type Vector<const D: usize> = nalgebra::SVector<f64, D>;

/// The 2D vector used by today's scenes.
pub type Vector2 = Vector<2>;

/// The number of space dimensions `D` as a type, for bounds: a compiled scheme `Name<D>`
/// exists only where `Dim<D>` implements the scheme's dimension trait, which the compiler
/// writes for each dimension the block was checked in (`dimensions: 2, 3;`). Using a scheme
/// in any other dimension is a compile error that names it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dim<const D: usize>;
