//! `sph`: a symbolic SPH scheme compiler — the scheme library, the scenes and the `sph` program.
//!
//! - [`sph_scheme!`]: write a WCSPH variant as equations; get a type implementing
//!   [`runtime::Scheme`]; the language is described in [`language`];
//! - [`schemes`]: the library of variants written that way;
//! - [`reference`](mod@reference): the source paper's WCSPH scheme written by hand (loop and matrix forms);
//! - [`check`]: compare any scheme's rates with a reference on random particle sets;
//! - [`scenes`]: dam break, hydrostatic tank, Taylor–Green and Poiseuille, and any case built
//!   from bodies (shapes, initial fields as [`expr`] expressions, probes), from TOML files;
//! - [`study`]: what accuracy costs in time, measured on the scenes with a known answer;
//! - `plot`: the pictures (frames, diagnostics, study plots; feature `plots`);
//! - [`data`]: the reference data the scenes are compared with;
//! - [`distributed`]: a simulation run over several ranks (threads here, processes under
//!   `mpirun`);
//! - `cli`: the `sph` program (feature `cli`, on by default: without it, `default-features =
//!   false`, the library compiles neither clap, indicatif nor plotters).

// Generated code names the runtime as `::sph::__private::runtime`; this makes that path
// resolve inside this crate too.
extern crate self as sph;

pub mod check;
#[cfg(feature = "cli")]
pub mod cli;
pub mod data;
pub mod distributed;
pub mod error;
pub mod expr;
pub mod format;
pub mod kernels;
#[doc = include_str!("language.md")]
pub mod language {}
#[cfg(feature = "plots")]
pub mod plot;
pub mod reference;
pub mod scenes;
pub mod schemes;
pub mod study;

pub use error::Error;
pub use sph_macros::sph_scheme;
pub use sph_runtime as runtime;

/// What generated code calls. Not a public API: it may change with any release.
#[doc(hidden)]
pub mod __private {
    pub use sph_runtime as runtime;
}

/// The README's Rust examples, compiled as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
