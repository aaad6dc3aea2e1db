//! The paper's WCSPH scheme written by hand, twice, as references for generated code.
//!
//! Müller (2024), "Matrix Based SPH Formulation", §1, with the errata of the README (section "Errata of the source paper") applied:
//!
//! ```text
//! drho_i/dt = -rho_i sum_j (u_j - u_i).gradW_ij V_j
//!             + D sum_j (rho_j - rho_i) dx_ij.gradW_ij / (r_ij^2 + eta^2) V_j
//! du_i/dt   = -1/rho_i sum_j (p_j + p_i) gradW_ij V_j + g + viscous term
//! p_i       = c0^2 (rho_i - rho0)                      (the paper's §3 prints rho0^2: erratum)
//! dx_ij = x_j - x_i,  gradW_ij = F(r_ij) dx_ij,  V_j = m_j / rho_j,  eta^2 = 0.01 h^2
//! ```
//!
//! The diffusion coefficient `D` is `c0` as printed in §1 (dimensionally wrong: a length is
//! missing) or `2 delta h c0` (Molteni & Colagrossi 2009), see [`Diffusion`]. Viscous terms:
//!
//! ```text
//! paper (Monaghan 2005 form):  nu rho0/rho_i sum_j pi_ij gradW_ij V_j,
//!                              pi_ij = 2(d+2) (ug_j - u_i).dx_ij / (r^2 + eta^2)   (= 8 ... in 2D)
//! Morris et al. (1997):        nu/rho_i sum_j (rho_i + rho_j) dx_ij.gradW_ij/(r^2 + eta^2) (ug_j - u_i) V_j
//! ```
//!
//! `ug_j` is the velocity a wall shows to the viscous term (see `sph_runtime::boundary`).
//! Wall neighbours enter the density diffusion only when `diffusion_with_walls` is set
//! (one-sided diffusion at the floor lets the hydrostatic pressure drift: measured by
//! `sph study`, configuration `diffusion=diffusion_fluid` of the tank).
//!
//! - [`loop_reference`]: the per-particle neighbour loop (the paper's "common approach");
//! - [`matrix_reference`]: the literal matrix formulation of §2–4.
//!
//! And a baseline for speed, not a reference for the paper's terms:
//! [`plain_dam_break`], the dam break in one plain hand-written pass (its own textbook
//! scheme: Tait, artificial viscosity, DBC walls), which `cargo bench --bench baseline` times
//! the generated solver against.

pub mod loop_reference;
pub mod matrix_reference;
pub mod plain_dam_break;

pub use loop_reference::LoopReference;
pub use matrix_reference::MatrixReference;

use sph_runtime::effects::{EffectInfo, EffectTable};
use sph_runtime::kernel::{Kernel, SmoothingKernel};

const fn effect(
    name: &'static str,
    always: bool,
    params: &'static [&'static str],
    rates: &'static [&'static str],
    body_force: bool,
) -> EffectInfo {
    EffectInfo {
        name,
        always,
        pair_level: !body_force,
        params,
        rates,
        body_force,
    }
}

/// The effects of the hand-written references: those of the compiled
/// [`crate::schemes::Mueller2024`] plus `diffusion_printed`, the paper's §1 diffusion as printed
/// (which the compiler refuses: its units are wrong).
pub const EFFECTS: EffectTable = EffectTable {
    effects: &[
        effect("continuity", true, &[], &["rho"], false),
        effect("diffusion", false, &["delta"], &["rho"], false),
        effect("diffusion_fluid", false, &["delta"], &["rho"], false),
        effect("diffusion_printed", false, &[], &["rho"], false),
        effect("pressure", true, &["c0", "rho0"], &["u"], false),
        effect("viscosity", false, &["nu", "rho0"], &["u"], false),
        effect("viscosity_morris", false, &["nu"], &["u"], false),
        effect("gravity", false, &[], &["u"], true),
    ],
    exclusive: &[
        &["diffusion", "diffusion_fluid", "diffusion_printed"],
        &["viscosity", "viscosity_morris"],
    ],
};

/// Density diffusion term of the continuity equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Diffusion {
    /// No diffusion.
    None,
    /// The paper's §1 as printed: coefficient `c0` (units density/(length time): blows up when
    /// lengths are in metres).
    PaperPrinted,
    /// Molteni & Colagrossi (2009): coefficient `2 delta h c0`.
    MolteniColagrossi { delta: f64 },
}

/// Viscous term of the momentum equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Viscosity {
    /// No viscosity.
    None,
    /// The paper's `nu rho0/rho_i sum_j pi_ij gradW_ij V_j`.
    Paper { nu: f64 },
    /// Morris, Fox & Zhu (1997) laminar viscosity.
    Morris { nu: f64 },
}

impl Viscosity {
    /// Kinematic viscosity (0 for none).
    pub fn nu(&self) -> f64 {
        match *self {
            Viscosity::None => 0.0,
            Viscosity::Paper { nu } | Viscosity::Morris { nu } => nu,
        }
    }
}

/// Parameters of the paper's scheme, shared by both references.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperWcsph {
    pub kernel: Kernel,
    pub rho0: f64,
    pub c0: f64,
    pub diffusion: Diffusion,
    pub diffusion_with_walls: bool,
    pub viscosity: Viscosity,
}

impl PaperWcsph {
    /// The terms of the effects `on` says are switched on (names of [`EFFECTS`]), with
    /// `delta` and `nu`.
    pub fn from_effects(
        kernel: Kernel,
        rho0: f64,
        c0: f64,
        on: &dyn Fn(&str) -> bool,
        delta: f64,
        nu: f64,
    ) -> Self {
        let diffusion = if on("diffusion") || on("diffusion_fluid") {
            Diffusion::MolteniColagrossi { delta }
        } else if on("diffusion_printed") {
            Diffusion::PaperPrinted
        } else {
            Diffusion::None
        };
        let viscosity = if on("viscosity") {
            Viscosity::Paper { nu }
        } else if on("viscosity_morris") {
            Viscosity::Morris { nu }
        } else {
            Viscosity::None
        };
        Self {
            kernel,
            rho0,
            c0,
            diffusion,
            diffusion_with_walls: !on("diffusion_fluid"),
            viscosity,
        }
    }

    /// The coefficient `D` of the diffusion sum.
    pub fn diffusion_coefficient(&self) -> f64 {
        match self.diffusion {
            Diffusion::None => 0.0,
            Diffusion::PaperPrinted => self.c0,
            Diffusion::MolteniColagrossi { delta } => 2.0 * delta * self.kernel.h() * self.c0,
        }
    }

    /// The regulariser `eta^2 = 0.01 h^2` of the pair denominators.
    pub fn eta2(&self) -> f64 {
        0.01 * self.kernel.h().powi(2)
    }

    /// `p = c0^2 (rho - rho0)`.
    pub fn pressure(&self, rho: f64) -> f64 {
        self.c0 * self.c0 * (rho - self.rho0)
    }

    /// `rho = rho0 + p / c0^2`.
    pub fn density(&self, p: f64) -> f64 {
        self.rho0 + p / (self.c0 * self.c0)
    }
}

/// Implements the non-rate methods of `Scheme` by delegating to a `params: PaperWcsph` field.
macro_rules! delegate_paper_wcsph {
    () => {
        fn kernel(&self) -> sph_runtime::kernel::Kernel {
            self.params.kernel
        }
        fn rho0(&self) -> f64 {
            self.params.rho0
        }
        fn sound_speed(&self) -> f64 {
            self.params.c0
        }
        fn kinematic_viscosity(&self) -> f64 {
            self.params.viscosity.nu()
        }
        fn pressure(&self, rho: f64) -> f64 {
            self.params.pressure(rho)
        }
        fn density(&self, p: f64) -> f64 {
            self.params.density(p)
        }
    };
}
pub(crate) use delegate_paper_wcsph;
