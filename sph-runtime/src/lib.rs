//! Runtime for SPH schemes: what generated and hand-written schemes run on.
//!
//! - [`particles`]: structure-of-arrays storage of fluid, wall and halo particles;
//! - [`kernel`]: smoothing kernels `W` and `F = -(1/r) dW/dr`;
//! - [`neighbours`]: pair lists (cell-list rebuild, the paper's incremental update, Verlet);
//! - [`domain`]: the box, periodic axes and the minimum image.

pub mod domain;
pub mod kernel;
pub mod neighbours;
pub mod particles;
pub mod vector;

pub use domain::Domain;
pub use particles::{Kind, Particle, Particles};
pub use vector::{Vector, Vector2};
