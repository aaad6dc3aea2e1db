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

/// Builds a scheme in 2D and in 3D (one closure per dimension: a compiled block is a type
/// per dimension, so the two cannot share one generic closure).
pub struct Maker {
    two: Box<dyn Fn() -> Box<dyn Scheme<2>> + Send + Sync>,
    three: Box<dyn Fn() -> Box<dyn Scheme<3>> + Send + Sync>,
}

/// [`Maker`] from one expression written once, evaluated with the constant `D` set to 2 and
/// to 3: `in_both!(|D| Box::new(Mueller2024::<D>::new(...)))`.
macro_rules! in_both {
    (|$d:ident| $body:expr) => {
        Maker::new(
            || {
                const $d: usize = 2;
                $body
            },
            || {
                const $d: usize = 3;
                $body
            },
        )
    };
}

impl Maker {
    /// A maker from its 2D and 3D closures.
    pub fn new(
        two: impl Fn() -> Box<dyn Scheme<2>> + Send + Sync + 'static,
        three: impl Fn() -> Box<dyn Scheme<3>> + Send + Sync + 'static,
    ) -> Self {
        Self {
            two: Box::new(two),
            three: Box::new(three),
        }
    }

    /// The scheme in `D` dimensions (`None` for a `D` other than 2 and 3).
    pub fn make<const D: usize>(&self) -> Option<Box<dyn Scheme<D>>> {
        type Make<const D: usize> = Box<dyn Fn() -> Box<dyn Scheme<D>> + Send + Sync>;
        let both: [&dyn std::any::Any; 2] = [&self.two, &self.three];
        both.into_iter()
            .find_map(|m| m.downcast_ref::<Make<D>>())
            .map(|m| m())
    }
}

/// One scheme of the library with one effect set.
pub struct Entry {
    pub name: &'static str,
    pub summary: &'static str,
    /// The scheme with representative parameters at `h = CHECK_H`, in 2D and 3D.
    pub scheme: Maker,
    /// The hand-written reference with the same parameters and terms, if any (the
    /// references are written for any dimension: `PaperWcsph` in `D` dimensions).
    pub reference: Option<fn(usize) -> PaperWcsph>,
    /// The library entry it is compared with effect by effect (its nearest relative).
    pub relative: Option<&'static str>,
}

impl Entry {
    /// The scheme in 2D.
    pub fn make(&self) -> Box<dyn Scheme<2>> {
        self.make_in::<2>()
    }

    /// The scheme in `D` dimensions (2 or 3; any other `D` panics: no scheme exists there).
    pub fn make_in<const D: usize>(&self) -> Box<dyn Scheme<D>> {
        self.scheme
            .make::<D>()
            .unwrap_or_else(|| panic!("`{}` is built in 2D and 3D, not in {D}D", self.name))
    }

    /// The hand-written reference in `D` dimensions (the loop form), if the entry has one.
    pub fn reference_in<const D: usize>(&self) -> Option<Box<dyn Scheme<D>>> {
        self.reference
            .map(|r| Box::new(LoopReference::new(r(D))) as Box<dyn Scheme<D>>)
    }

    /// The plan the entry's scheme runs, as text.
    pub fn plan(&self) -> String {
        match self.make().plan() {
            Some(p) => format!("{p}\n\n{}", p.text),
            None => "(hand-written scheme: no plan)".into(),
        }
    }
}

/// The hand-written scheme's parameters matching the catalog's (`c0 = 20`, `rho0 = 1000`,
/// Molteni–Colagrossi `delta = 0.1`, `h = CHECK_H`), in 2D.
pub fn paper(kernel: KernelChoice, with_walls: bool, viscosity: Viscosity) -> PaperWcsph {
    paper_in(2, kernel, with_walls, viscosity)
}

/// [`paper`] in `dimension` dimensions (the kernel normalised for it).
pub fn paper_in(
    dimension: usize,
    kernel: KernelChoice,
    with_walls: bool,
    viscosity: Viscosity,
) -> PaperWcsph {
    PaperWcsph {
        kernel: Kernel::new(kernel, CHECK_H, dimension),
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

/// The paper's block in 2D with `kernel` at `CHECK_H` and the named effects.
pub fn paper_block(kernel: KernelChoice, effects: &[&str]) -> Mueller2024 {
    Mueller2024::with_kernel(Kernel::new(kernel, CHECK_H, 2), PAPER_PARAMS)
        .with_effects(effects)
        .expect("the catalog's effect sets are valid")
}

/// [`paper_block`] in 3D.
pub fn paper_block_3d(kernel: KernelChoice, effects: &[&str]) -> Mueller2024<3> {
    let p = PAPER_PARAMS;
    let params = Mueller2024Params::<3> {
        c0: p.c0,
        rho0: p.rho0,
        nu: p.nu,
        delta: p.delta,
    };
    Mueller2024::<3>::with_kernel(Kernel::new(kernel, CHECK_H, 3), params)
        .with_effects(effects)
        .expect("the catalog's effect sets are valid")
}

/// The paper's block with `kernel` and `effects`, in 2D and 3D.
fn paper_maker(kernel: KernelChoice, effects: &'static [&'static str]) -> Maker {
    Maker::new(
        move || Box::new(paper_block(kernel, effects)),
        move || Box::new(paper_block_3d(kernel, effects)),
    )
}

/// Every scheme of the library.
pub fn catalog() -> Vec<Entry> {
    let wendland = KernelChoice::of(&crate::kernels::WENDLAND_C2);
    let gaussian = |support| KernelChoice {
        def: &crate::kernels::GAUSSIAN,
        support,
    };
    let mut entries = vec![
        Entry {
            name: "mueller2024",
            summary: "the paper's scheme: diffusion (walls included), viscosity, gravity (Wendland C2)",
            scheme: paper_maker(wendland, &["diffusion", "viscosity", "gravity"]),
            relative: None,
            reference: Some(|d| {
                paper_in(d, KernelChoice::of(&crate::kernels::WENDLAND_C2), true, Viscosity::Paper { nu: 1e-3 })
            }),
        },
        Entry {
            name: "mueller2024_fluid_diffusion",
            summary: "the paper's scheme with diffusion over fluid neighbours only (effect diffusion_fluid)",
            scheme: paper_maker(wendland, &["diffusion_fluid", "viscosity", "gravity"]),
            relative: Some("mueller2024"),
            reference: Some(|d| {
                paper_in(d, KernelChoice::of(&crate::kernels::WENDLAND_C2), false, Viscosity::Paper { nu: 1e-3 })
            }),
        },
        Entry {
            name: "mueller2024_morris",
            summary: "the paper's scheme with the Morris et al. (1997) viscous operator (effect viscosity_morris; Gaussian, cut-off 3h)",
            scheme: paper_maker(gaussian(3.0), &["diffusion", "viscosity_morris", "gravity"]),
            relative: Some("mueller2024"),
            reference: Some(|d| {
                paper_in(d, KernelChoice { def: &crate::kernels::GAUSSIAN, support: 3.0 }, true, Viscosity::Morris { nu: 1e-3 })
            }),
        },
        Entry {
            name: "mueller2024_printed",
            summary: "the paper's §1 scheme as printed: Gaussian (cut-off 2h), printed diffusion with lengths in the check's unit (ell = 1)",
            scheme: in_both!(|D| Box::new(Mueller2024AsPrinted::<D>::new(
                CHECK_H,
                Mueller2024AsPrintedParams::from_fn(value).unwrap()
            ))),
            relative: Some("mueller2024"),
            reference: Some(|d| {
                let mut p = paper_in(d, KernelChoice { def: &crate::kernels::GAUSSIAN, support: 2.0 }, true, Viscosity::Paper { nu: 1e-3 });
                p.diffusion = Diffusion::PaperPrinted;
                p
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
            scheme: Maker::new(
                move || {
                    scheme
                        .build_default(CHECK_H, &value)
                        .expect("the catalog's values cover every library parameter")
                },
                move || {
                    scheme
                        .build_default_3d(CHECK_H, &value)
                        .expect("the catalog's values cover every library parameter")
                },
            ),
        });
    }
    entries
}

/// The entry called `name`.
pub fn find(name: &str) -> Option<Entry> {
    catalog().into_iter().find(|e| e.name == name)
}
