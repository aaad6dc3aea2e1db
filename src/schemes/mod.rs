//! The scheme library: WCSPH variants written as `sph_scheme!` blocks, one file per paper.
//!
//! | scheme | file | what it is |
//! | --- | --- | --- |
//! | [`Mueller2024`] | [`mueller2024_paper_wcsph`] | the source paper's scheme with Molteni–Colagrossi diffusion (walls included) and the paper's viscous term |
//! | [`Mueller2024FluidDiffusion`] | [`mueller2024_paper_wcsph`] | the same, diffusion over fluid neighbours only |
//! | [`Mueller2024Morris`] | [`mueller2024_paper_wcsph`] | the same with the Morris et al. (1997) viscous operator |

pub mod catalog;
pub mod mueller2024_paper_wcsph;

pub use mueller2024_paper_wcsph::{
    Mueller2024, Mueller2024FluidDiffusion, Mueller2024FluidDiffusionParams, Mueller2024Morris,
    Mueller2024MorrisParams, Mueller2024Params,
};
