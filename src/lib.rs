//! `sph`: a symbolic SPH scheme compiler — the scheme library, the scenes and the `sph` program.
//!
//! - [`reference`]: the source paper's WCSPH scheme written by hand (loop and matrix forms);
//! - `scenes`: dam break, hydrostatic tank, Taylor–Green and Poiseuille, from TOML files.

pub mod cli;
pub mod reference;
pub mod scenes;

pub use sph_runtime as runtime;
