//! The scheme library: WCSPH variants written as `sph_scheme!` blocks, one file per paper,
//! found by name ([`find_scheme`]) by scenes, the study, `sph explain` and `sph check`.
//!
//! | scheme | file | what it is |
//! | --- | --- | --- |
//! | [`Mueller2024`] | [`mueller2024_paper_wcsph`] | the source paper's scheme: continuity, Molteni–Colagrossi diffusion (with or without walls), pressure, the paper's or Morris's viscous term, body force — each an effect a scene switches on |
//! | [`Mueller2024AsPrinted`] | [`mueller2024_as_printed`] | the same scheme as printed in the paper's §1: Gaussian kernel, the printed diffusion term written in a unit of length `ell` |
//! | [`Antuono2010`] | [`antuono2010_delta_sph`] | δ-SPH: diffusion with the renormalised density gradient (a matrix inverted per particle, a pass before the density pass) |
//! | [`Becker2007`] | [`becker2007_summation_density`] | the paper's scheme with the density by summation, clamped at free surfaces |
//! | [`Crespo2015`] | [`crespo2015_dualsphysics`] | DualSPHysics' default: Tait EOS, Monaghan artificial viscosity on approaching pairs, Molteni–Colagrossi diffusion |
//! | [`Fourtakas2019`] | [`fourtakas2019_hydrostatic_diffusion`] | the paper's scheme with the hydrostatic density subtracted in the diffusion term |
//! | [`Ramachandran2019`] | [`ramachandran2019_edac`] | EDAC: the pressure evolved by its own equation with entropic damping, no equation of state |
//! | [`Sun2017`] | [`sun2017_delta_plus_shifting`] | the paper's scheme with δ⁺ particle shifting as an `after_step` effect |
//! | [`Monaghan2000`] | [`monaghan2000_artificial_stress`] | the paper's scheme with Monaghan's artificial stress against the tensile instability |
//!
//! **Adding a scheme is adding its file.** Each file here but this one holds one
//! `sph_scheme!` block and one `library_scheme!` item with the name a scene gives in
//! `[scheme] name` and a summary. The build script declares the modules, re-exports each
//! block's type and its parameters, and lists them in [`library`] in the order of the files'
//! names; the compiler reads the same files, so any library scheme can be extended
//! (`scheme Mine extends crespo2015 { ... }`), and [`crate::check::catalog`] checks each with
//! `sph check` against the scheme its block extends.

use sph_runtime::effects::{EffectSet, EffectTable};
use sph_runtime::kernel::{Kernel, KernelChoice};
use sph_runtime::Scheme;

/// A library scheme's name and summary, written in its file after its `sph_scheme!` block:
///
/// ```ignore
/// library_scheme! {
///     name: "crespo2015",
///     summary: "DualSPHysics (Crespo et al. 2015): Tait EOS, ...",
/// }
/// ```
///
/// It defines the module's `NAME` and `SUMMARY`, which [`library`] lists with the block.
macro_rules! library_scheme {
    (name: $name:literal, summary: $summary:literal $(,)?) => {
        /// The name a scene gives in `[scheme] name` and a block in `extends`.
        pub const NAME: &str = $name;
        /// The paper it implements, in a few words (`sph explain`).
        pub const SUMMARY: &str = $summary;
    };
}

/// Builds a scheme in `D` dimensions from a kernel, parameter values by name and an effect
/// set.
pub type Constructor<const D: usize> =
    fn(Kernel, &dyn Fn(&str) -> Option<f64>, EffectSet) -> Result<Box<dyn Scheme<D>>, String>;

/// One scheme of the library.
#[derive(Clone, Copy)]
pub struct LibraryScheme {
    pub name: &'static str,
    /// The paper it implements, in a few words.
    pub summary: &'static str,
    /// The library scheme its block extends (its nearest relative), if any.
    pub extends: Option<&'static str>,
    /// The block's own kernel (`kernel: NAME;`).
    pub kernel: KernelChoice,
    pub effects: &'static EffectTable,
    /// Its parameters, in declaration order.
    pub params: &'static [&'static str],
    /// What its block says it conserves (`conserves: momentum;`): the property tests check
    /// `sum_i m_i du_i/dt = 0` for a scheme that conserves momentum.
    pub conserves: &'static [&'static str],
    /// The numbers of space dimensions its block is checked for (`dimensions: ...;`).
    pub dimensions: &'static [usize],
    /// The scheme with `kernel`, the parameter values `value` gives, and the effects `set`.
    pub build: Constructor<2>,
    /// The same in 3D (every library block is checked for 2D and 3D, which the library
    /// suite asserts).
    pub build_3d: Constructor<3>,
}

impl LibraryScheme {
    /// Its constructor for `D` dimensions: [`LibraryScheme::build`] for 2,
    /// [`LibraryScheme::build_3d`] for 3, `None` for any other `D`.
    pub fn constructor<const D: usize>(&self) -> Option<Constructor<D>> {
        let both: [&dyn std::any::Any; 2] = [&self.build, &self.build_3d];
        both.into_iter()
            .find_map(|c| c.downcast_ref::<Constructor<D>>().copied())
    }

    /// The scheme in `D` dimensions with its own kernel at smoothing length `h` (normalised
    /// for `D`), the parameter values `value` gives and its default effects.
    pub fn build_default_in<const D: usize>(
        &self,
        h: f64,
        value: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<Box<dyn Scheme<D>>, String> {
        let build = self
            .constructor::<D>()
            .ok_or_else(|| format!("`{}` is built in 2D and 3D, not in {D}D", self.name))?;
        build(
            Kernel::new(self.kernel, h, D),
            value,
            self.effects.default_set(),
        )
    }

    /// [`LibraryScheme::build_default_in`] in 2D.
    pub fn build_default(
        &self,
        h: f64,
        value: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<Box<dyn Scheme<2>>, String> {
        self.build_default_in::<2>(h, value)
    }

    /// [`LibraryScheme::build_default_in`] in 3D.
    pub fn build_default_3d(
        &self,
        h: f64,
        value: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<Box<dyn Scheme<3>>, String> {
        self.build_default_in::<3>(h, value)
    }
}

/// The [`LibraryScheme`] of the module `$module`, whose block defines `$ty` and `$params`.
macro_rules! library_entry {
    ($module:ident, $ty:ident, $params:ident, $extends:expr) => {
        LibraryScheme {
            name: $module::NAME,
            summary: $module::SUMMARY,
            extends: $extends,
            kernel: $ty::<2>::KERNEL,
            effects: &$ty::<2>::EFFECTS,
            params: $params::<2>::NAMES,
            conserves: $ty::<2>::CONSERVES,
            dimensions: $ty::<2>::DIMENSIONS,
            build: library_constructor!($ty, $params, 2),
            build_3d: library_constructor!($ty, $params, 3),
        }
    };
}

/// The [`Constructor`] in `$d` dimensions of the block that defines `$ty` and `$params`.
macro_rules! library_constructor {
    ($ty:ident, $params:ident, $d:literal) => {
        |kernel, value, set| {
            let params = $params::<$d>::from_fn(|n| value(n))
                .map_err(|n| format!("no value for the parameter `{n}`"))?;
            let scheme = $ty::<$d>::with_kernel(kernel, params)
                .with_effect_set(set)
                .map_err(|e| e.to_string())?;
            Ok(Box::new(scheme))
        }
    };
}

// The modules, their re-exports and `library()`, from the compiler's listing of this folder.
include!(concat!(env!("OUT_DIR"), "/scheme_library.rs"));

/// The scheme called `name`.
pub fn find_scheme(name: &str) -> Option<LibraryScheme> {
    library().into_iter().find(|s| s.name == name)
}

/// The names of the library's schemes.
pub fn scheme_names() -> Vec<&'static str> {
    library().iter().map(|s| s.name).collect()
}
