//! The scheme library: WCSPH variants written as `sph_scheme!` blocks, one file per paper.
//!
//! | scheme | file | what it is |
//! | --- | --- | --- |
//! | [`Mueller2024`] | [`mueller2024_paper_wcsph`] | the source paper's scheme: continuity, Molteni–Colagrossi diffusion (with or without walls), pressure, the paper's or Morris's viscous term, body force — each an effect a scene switches on |

pub mod catalog;
pub mod mueller2024_paper_wcsph;

pub use mueller2024_paper_wcsph::{Mueller2024, Mueller2024Params};
