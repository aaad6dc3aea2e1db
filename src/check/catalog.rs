//! The library's schemes by name — one block with a chosen effect set per entry — with their
//! plans and (where one exists) the hand-written reference they are checked against: what
//! `sph explain` and `sph check` look up.
//!
//! The paper's block is here with each of its effect sets that a hand-written reference
//! covers, and the printed variant with its own reference; every other scheme of
//! [`crate::schemes::library`] is listed as it is, with its block's kernel, its default
//! effects and the catalog's parameter values ([`value`]), compared term by term with the
//! scheme its block extends. A new scheme file is checked with no line added here.

use crate::reference::{Diffusion, LoopReference, PaperWcsph, Viscosity};
use crate::schemes::{
    library, Mueller2024, Mueller2024AsPrinted, Mueller2024AsPrintedParams, Mueller2024Params,
};
use sph_runtime::kernel::{Kernel, KernelChoice};
use sph_runtime::Scheme;

/// Smoothing length and spacing of the check's random sets.
pub const CHECK_H: f64 = 0.13;
/// Particle spacing of the check's random sets.
pub const CHECK_DX: f64 = 0.1;

/// One scheme of the library with one effect set.
pub struct Entry {
    pub name: &'static str,
    pub summary: &'static str,
    /// The scheme with representative parameters at `h = CHECK_H`.
    pub make: Box<dyn Fn() -> Box<dyn Scheme<2>> + Send + Sync>,
    /// The hand-written reference with the same parameters and terms, if any.
    pub reference: Option<fn() -> Box<dyn Scheme<2>>>,
    /// The library entry it is compared with effect by effect (its nearest relative).
    pub relative: Option<&'static str>,
}

impl Entry {
    /// The plan the entry's scheme runs, as text.
    pub fn plan(&self) -> String {
        match (self.make)().plan() {
            Some(p) => format!("{p}\n\n{}", p.text),
            None => "(hand-written scheme: no plan)".into(),
        }
    }
}

/// The hand-written scheme's parameters matching the catalog's (`c0 = 20`, `rho0 = 1000`,
/// Molteni–Colagrossi `delta = 0.1`, `h = CHECK_H`).
pub fn paper(kernel: KernelChoice, with_walls: bool, viscosity: Viscosity) -> PaperWcsph {
    PaperWcsph {
        kernel: Kernel::new(kernel, CHECK_H, 2),
        rho0: 1000.0,
        c0: 20.0,
        diffusion: Diffusion::MolteniColagrossi { delta: 0.1 },
        diffusion_with_walls: with_walls,
        viscosity,
    }
}

/// The catalog's value of the parameter `name`, for any scheme: what its entries are built
/// with, e.g. `MyParams::from_fn(value)` for a block of your own compared with an entry.
pub fn value(name: &str) -> Option<f64> {
    Some(match name {
        "c0" => 20.0,
        "rho0" => 1000.0,
        "nu" => 1e-3,
        "delta" => 0.1,
        "alpha" => 0.02,
        "ell" => 1.0,
        "rho_floor" => 1000.0,
        "edac_alpha" => 0.5,
        _ => return None,
    })
}

/// The catalog's parameters of the paper's block.
pub const PAPER_PARAMS: Mueller2024Params = Mueller2024Params {
    c0: 20.0,
    rho0: 1000.0,
    nu: 1e-3,
    delta: 0.1,
};

/// The paper's block with `kernel` at `CHECK_H` and the named effects.
pub fn paper_block(kernel: KernelChoice, effects: &[&str]) -> Mueller2024 {
    Mueller2024::with_kernel(Kernel::new(kernel, CHECK_H, 2), PAPER_PARAMS)
        .with_effects(effects)
        .expect("the catalog's effect sets are valid")
}

/// Every scheme of the library.
pub fn catalog() -> Vec<Entry> {
    let mut entries = vec![
        Entry {
            name: "mueller2024",
            summary: "the paper's scheme: diffusion (walls included), viscosity, gravity (Wendland C2)",
            make: Box::new(|| Box::new(paper_block(KernelChoice::of(&crate::kernels::WENDLAND_C2), &["diffusion", "viscosity", "gravity"]))),
            relative: None,
            reference: Some(|| {
                Box::new(LoopReference::new(paper(KernelChoice::of(&crate::kernels::WENDLAND_C2), true, Viscosity::Paper { nu: 1e-3 })))
            }),
        },
        Entry {
            name: "mueller2024_fluid_diffusion",
            summary: "the paper's scheme with diffusion over fluid neighbours only (effect diffusion_fluid)",
            make: Box::new(|| Box::new(paper_block(KernelChoice::of(&crate::kernels::WENDLAND_C2), &["diffusion_fluid", "viscosity", "gravity"]))),
            relative: Some("mueller2024"),
            reference: Some(|| {
                Box::new(LoopReference::new(paper(KernelChoice::of(&crate::kernels::WENDLAND_C2), false, Viscosity::Paper { nu: 1e-3 })))
            }),
        },
        Entry {
            name: "mueller2024_morris",
            summary: "the paper's scheme with the Morris et al. (1997) viscous operator (effect viscosity_morris; Gaussian, cut-off 3h)",
            make: Box::new(|| {
                Box::new(paper_block(KernelChoice { def: &crate::kernels::GAUSSIAN, support: 3.0 }, &["diffusion", "viscosity_morris", "gravity"]))
            }),
            relative: Some("mueller2024"),
            reference: Some(|| {
                Box::new(LoopReference::new(paper(KernelChoice { def: &crate::kernels::GAUSSIAN, support: 3.0 }, true, Viscosity::Morris { nu: 1e-3 })))
            }),
        },
        Entry {
            name: "mueller2024_printed",
            summary: "the paper's §1 scheme as printed: Gaussian (cut-off 2h), printed diffusion with lengths in the check's unit (ell = 1)",
            make: Box::new(|| {
                Box::new(Mueller2024AsPrinted::new(CHECK_H, Mueller2024AsPrintedParams::from_fn(value).unwrap()))
            }),
            relative: Some("mueller2024"),
            reference: Some(|| {
                let mut p = paper(KernelChoice { def: &crate::kernels::GAUSSIAN, support: 2.0 }, true, Viscosity::Paper { nu: 1e-3 });
                p.diffusion = Diffusion::PaperPrinted;
                Box::new(LoopReference::new(p))
            }),
        },
    ];
    for scheme in library() {
        if entries.iter().any(|e| e.name == scheme.name) {
            continue;
        }
        entries.push(Entry {
            name: scheme.name,
            summary: scheme.summary,
            relative: scheme.extends,
            reference: None,
            make: Box::new(move || {
                scheme
                    .build_default(CHECK_H, &value)
                    .expect("the catalog's values cover every library parameter")
            }),
        });
    }
    entries
}

/// The entry called `name`.
pub fn find(name: &str) -> Option<Entry> {
    catalog().into_iter().find(|e| e.name == name)
}
