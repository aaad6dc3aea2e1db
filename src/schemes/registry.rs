//! The library's schemes by the name a scene gives in `[scheme] name`: each with its effects,
//! its parameters and a constructor from values by name — what [`crate::scenes::effects`]
//! checks a scene against and builds.

use super::*;
use sph_runtime::effects::{EffectSet, EffectTable};
use sph_runtime::kernel::Kernel;
use sph_runtime::Scheme;

/// Builds a scheme from a kernel, parameter values by name and an effect set.
pub type Constructor =
    fn(Kernel, &dyn Fn(&str) -> Option<f64>, EffectSet) -> Result<Box<dyn Scheme<2>>, String>;

/// One scheme of the library.
pub struct LibraryScheme {
    pub name: &'static str,
    /// The paper it implements, in a few words.
    pub summary: &'static str,
    pub effects: &'static EffectTable,
    /// Its parameters, in declaration order.
    pub params: &'static [&'static str],
    /// What its block says it conserves (`conserves: momentum;`): the property tests check
    /// `sum_i m_i du_i/dt = 0` for a scheme that conserves momentum.
    pub conserves: &'static [&'static str],
    /// The scheme with `kernel`, the parameter values `value` gives, and the effects `set`.
    pub build: Constructor,
}

macro_rules! library_scheme {
    ($ty:ident, $params:ident, $name:literal, $summary:literal) => {
        LibraryScheme {
            name: $name,
            summary: $summary,
            effects: &$ty::<2>::EFFECTS,
            params: $params::<2>::NAMES,
            conserves: $ty::<2>::CONSERVES,
            build: |kernel, value, set| {
                let params = $params::from_fn(|n| value(n))
                    .map_err(|n| format!("no value for the parameter `{n}`"))?;
                let scheme = $ty::with_kernel(kernel, params)
                    .with_effect_set(set)
                    .map_err(|e| e.to_string())?;
                Ok(Box::new(scheme))
            },
        }
    };
}

/// Every scheme of the library.
pub fn library() -> Vec<LibraryScheme> {
    vec![
        library_scheme!(
            Mueller2024,
            Mueller2024Params,
            "mueller2024",
            "Müller (2024) §1 with the errata fixed: Molteni–Colagrossi diffusion, the paper's or Morris's viscosity"
        ),
        library_scheme!(
            Mueller2024AsPrinted,
            Mueller2024AsPrintedParams,
            "mueller2024_printed",
            "Müller (2024) §1 as printed: Gaussian kernel, the printed diffusion term in a unit of length `ell`"
        ),
        library_scheme!(
            Antuono2010,
            Antuono2010Params,
            "antuono2010",
            "δ-SPH (Antuono et al. 2010): diffusion with the renormalised density gradient"
        ),
        library_scheme!(
            Becker2007,
            Becker2007Params,
            "becker2007",
            "the paper's scheme with the density by summation, clamped below at `rho_floor` (Becker & Teschner 2007)"
        ),
        library_scheme!(
            Crespo2015,
            Crespo2015Params,
            "crespo2015",
            "DualSPHysics (Crespo et al. 2015): Tait EOS, Monaghan artificial viscosity, Molteni–Colagrossi diffusion"
        ),
        library_scheme!(
            Fourtakas2019,
            Fourtakas2019Params,
            "fourtakas2019",
            "the paper's scheme with Fourtakas et al. (2019) diffusion (hydrostatic density subtracted)"
        ),
        library_scheme!(
            Ramachandran2019,
            Ramachandran2019Params,
            "edac",
            "EDAC (Ramachandran & Puri 2019): pressure evolved with entropic damping, no equation of state"
        ),
        library_scheme!(
            Sun2017,
            Sun2017Params,
            "sun2017",
            "the paper's scheme with δ⁺-SPH shifting (Sun et al. 2017) written as an `after_step` effect"
        ),
        library_scheme!(
            Monaghan2000,
            Monaghan2000Params,
            "monaghan2000",
            "the paper's scheme with Monaghan's (2000) artificial stress against the tensile instability (effect artificial_stress)"
        ),
    ]
}

/// The scheme called `name`.
pub fn find_scheme(name: &str) -> Option<LibraryScheme> {
    library().into_iter().find(|s| s.name == name)
}

/// The names of the library's schemes.
pub fn scheme_names() -> Vec<&'static str> {
    library().iter().map(|s| s.name).collect()
}
