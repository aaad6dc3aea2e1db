//! The scheme's public API: `NameParams<D>` (with `NAMES` and `from_fn`), `Name<D>` (its
//! constants, constructors and effect selection) and `impl Scheme<D> for Name<D>`.
//!
//! One function, [`write()`], writes it for both outcomes of a compilation:
//! - a block that compiled: its constants and its code ([`Code`]) in place;
//! - a block with errors ([`stub`]): the same items with empty constants and bodies that
//!   never run, so that code using the scheme (`Name::new`, `NameParams { .. }`,
//!   `Name::EFFECTS`, `with_effects`, ...) adds no errors of its own to the block's. Because
//!   the stub is this function's output, it cannot fall out of step with the real API.

use crate::builtins::Shape;
use crate::units::Unit;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use syn::{Attribute, Ident};

/// One parameter of the block: name, shape, declared unit.
pub struct Param {
    pub name: Ident,
    pub shape: Shape,
    pub unit: Option<Unit>,
}

/// Values of the scheme's constants, as expressions.
pub struct Consts {
    pub plan: TokenStream,
    pub kernel: TokenStream,
    pub conserves: TokenStream,
    /// `&[Consistency { .. }, ..]`.
    pub reproduces: TokenStream,
    /// The fields of the `EffectTable`: `effects: &[...], exclusive: &[...]`.
    pub effects: TokenStream,
    pub variants: TokenStream,
    pub fixed: TokenStream,
    pub generic: TokenStream,
    pub passes: TokenStream,
    pub texts: TokenStream,
    pub ghost: TokenStream,
    pub doc_plan: String,
    pub doc_variants: String,
}

/// The block-specific code: function bodies and items.
pub struct Code {
    /// The kernel the block defines, if any (an item beside the scheme).
    pub own_kernel: TokenStream,
    pub dp_drho: TokenStream,
    pub pressure: TokenStream,
    pub kinematic_viscosity: TokenStream,
    pub evolves_pressure: TokenStream,
    /// The `__ratesN` functions.
    pub rate_fns: TokenStream,
    /// Match arms `(variant, wanted) => self.__ratesN(ctx, out),`.
    pub dispatch: TokenStream,
    /// `update_fields`, `contributions`, `after_step`, where the block has them.
    pub hooks: TokenStream,
    /// `STAGES`, when the emitter defines it (only the stub does; a compiled block's is
    /// added by [`crate::Compiled::expansion`], after every stage's text is known).
    pub stages: TokenStream,
}

/// What [`write()`] writes.
pub struct Surface<'a> {
    pub name: &'a Ident,
    /// Attributes on every item (the stub's `#[allow(dead_code)]`).
    pub item_attrs: TokenStream,
    pub vis: TokenStream,
    pub attrs: &'a [Attribute],
    pub params: Vec<Param>,
    pub consts: Consts,
    pub code: Code,
    /// The dimensions the scheme may be instantiated in (those it was checked for).
    pub dimensions: &'a [u8],
}

/// The trait `Dim<D>` implements for each dimension scheme `name` was checked for.
fn dimension_trait(name: &Ident) -> Ident {
    format_ident!("__{}Dimension", name)
}

/// `where Dim<D>: __NameDimension`, the bound on scheme `name`'s constructors and on its
/// `Scheme<D>` impl: a use in another dimension is then one error, with the trait's message,
/// at the call (a bound on the struct would add a second, "no function `new`").
fn dimension_bound(name: &Ident) -> TokenStream {
    let tr = dimension_trait(name);
    quote!(where ::sph::__private::runtime::Dim<D>: #tr)
}

/// The scheme's dimension trait and its impls for `dims`, with the error a use in any other
/// dimension gives.
fn dimension_items(name: &Ident, vis: &TokenStream, dims: &[u8]) -> TokenStream {
    let tr = dimension_trait(name);
    let listed: Vec<String> = dims.iter().map(|d| format!("{d}D")).collect();
    let message = format!(
        "`{name}` is checked for {} only, not for `{{Self}}`",
        listed.join(" and ")
    );
    let label = format!("`{name}` is used here in a dimension it was not checked for");
    let note = format!(
        "a scheme is checked (its units, its kernel's normalisation) and compiled for the dimensions its block lists in `dimensions: ...;` (default 2, 3); `{name}` lists {}",
        listed.join(", ")
    );
    let impls = dims.iter().map(|&d| {
        let d = proc_macro2::Literal::usize_unsuffixed(d as usize);
        quote!(impl #tr for ::sph::__private::runtime::Dim<#d> {})
    });
    quote! {
        #[doc(hidden)]
        #[diagnostic::on_unimplemented(message = #message, label = #label, note = #note)]
        #vis trait #tr {}
        #(#impls)*
    }
}

/// `pub const STAGES` of `name` with the given `(stage, text)` pairs.
pub fn stages_const(name: &Ident, stages: &[(&str, String)]) -> TokenStream {
    let (names, texts): (Vec<&str>, Vec<&String>) = stages.iter().map(|(n, t)| (*n, t)).unzip();
    quote! {
        impl<const D: usize> #name<D> {
            /// The compiler's stages for this block, by name: `syntax` (the block, any
            /// `extends` resolved), `checked`, `graph`, `plan` and `emit` (the generated
            /// code but this constant). `sph explain SCHEME --stage S` prints one.
            pub const STAGES: &'static [(&'static str, &'static str)] =
                &[#((#names, #texts)),*];
        }
    }
}

/// The API of a block that did not compile, for the parameters `params` (name, is a vector)
/// that were checked before the errors; see the module docs.
pub fn stub(name: &Ident, params: &[(Ident, bool)]) -> TokenStream {
    let never = quote!(::core::unreachable!("this scheme did not compile"));
    let empty = || quote!(&[]);
    let surface = Surface {
        name,
        item_attrs: quote!(#[allow(dead_code, unused_variables)]),
        vis: quote!(pub),
        attrs: &[],
        params: params
            .iter()
            .map(|(n, vector)| Param {
                name: n.clone(),
                shape: if *vector {
                    Shape::Vector
                } else {
                    Shape::Scalar
                },
                unit: None,
            })
            .collect(),
        consts: Consts {
            plan: quote!(""),
            kernel: quote!(::sph::__private::runtime::kernel::KernelChoice::of(
                &::sph::kernels::WENDLAND_C2
            )),
            conserves: empty(),
            reproduces: empty(),
            effects: quote!(effects: &[], exclusive: &[]),
            variants: empty(),
            fixed: quote!(0),
            generic: quote!(::core::option::Option::None),
            passes: empty(),
            texts: empty(),
            ghost: empty(),
            doc_plan: "The block did not compile.".into(),
            doc_variants: "The block did not compile.".into(),
        },
        code: Code {
            own_kernel: TokenStream::new(),
            dp_drho: never.clone(),
            pressure: never.clone(),
            kinematic_viscosity: never.clone(),
            evolves_pressure: never,
            rate_fns: TokenStream::new(),
            dispatch: TokenStream::new(),
            hooks: TokenStream::new(),
            stages: stages_const(name, &[]),
        },
        dimensions: &[1, 2, 3],
    };
    write(&surface)
}

/// The API's tokens.
pub fn write(s: &Surface<'_>) -> TokenStream {
    let rt = quote!(::sph::__private::runtime);
    let (name, vis, attrs, all) = (s.name, &s.vis, s.attrs, &s.item_attrs);
    let params_ty = format_ident!("{}Params", name);
    let name_str = name.to_string();
    let bound = dimension_bound(name);
    let dimension_items = dimension_items(name, vis, s.dimensions);
    let dimensions = s.dimensions.iter().map(|&d| d as usize);
    let param_fields = s.params.iter().map(|p| {
        let n = &p.name;
        let unit = p
            .unit
            .map(|u| format!("Unit: `{u}`."))
            .unwrap_or_else(|| "No unit declared.".into());
        let ty = match p.shape {
            Shape::Scalar => quote!(f64),
            _ => quote!(#rt::Vector<D>),
        };
        quote!(#[doc = #unit] pub #n: #ty,)
    });
    let param_names = s.params.iter().map(|p| p.name.to_string());
    let param_from = s.params.iter().map(|p| {
        let n = &p.name;
        let s = n.to_string();
        match p.shape {
            Shape::Scalar => quote!(#n: value(#s).ok_or(#s)?,),
            _ => quote!(#n: return ::core::result::Result::Err(#s),),
        }
    });
    let Consts {
        plan,
        kernel,
        conserves,
        reproduces,
        effects,
        variants,
        fixed,
        generic,
        passes,
        texts,
        ghost,
        doc_plan,
        doc_variants,
    } = &s.consts;
    let Code {
        own_kernel,
        dp_drho,
        pressure,
        kinematic_viscosity,
        evolves_pressure,
        rate_fns,
        dispatch,
        hooks,
        stages,
    } = &s.code;

    quote! {
        #own_kernel

        #all
        #[doc = concat!("Parameters of [`", #name_str, "`].")]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #params_ty<const D: usize = 2> {
            #(#param_fields)*
        }

        #dimension_items

        #all
        #(#attrs)*
        #[derive(Clone, Debug)]
        #vis struct #name<const D: usize = 2> {
            /// The parameters.
            pub params: #params_ty<D>,
            /// The smoothing kernel.
            pub kernel: #rt::kernel::Kernel,
            /// The effects switched on.
            effects: #rt::effects::EffectSet,
            /// Index of the compiled code for `effects`.
            variant: usize,
        }

        #all
        impl<const D: usize> #params_ty<D> {
            /// The parameters' names, in declaration order.
            pub const NAMES: &'static [&'static str] = &[#(#param_names),*];

            /// The parameters from a lookup by name; `Err(name)` for the first one it does
            /// not give (or a vector parameter, which cannot be given as one number).
            pub fn from_fn(
                mut value: impl FnMut(&'static str) -> ::core::option::Option<f64>,
            ) -> ::core::result::Result<Self, &'static str> {
                #[allow(unreachable_code)]
                ::core::result::Result::Ok(Self { #(#param_from)* })
            }
        }

        #all
        impl<const D: usize> #name<D> {
            #[doc = #doc_plan]
            pub const PLAN: &'static str = #plan;
            /// The kernel the scheme names.
            pub const KERNEL: #rt::kernel::KernelChoice = #kernel;

            /// The numbers of space dimensions the block was checked for (`dimensions: ...;`),
            /// the only `D` this scheme exists for.
            pub const DIMENSIONS: &'static [usize] = &[#(#dimensions),*];

            /// What the block says its rates conserve (`conserves: ...;`), which the generated
            /// checks hold it to.
            pub const CONSERVES: &'static [&'static str] = #conserves;

            /// The consistency the block claims (`reproduces: ...;`), which the generated
            /// checks hold the named effects to.
            pub const REPRODUCES: &'static [#rt::Consistency] = #reproduces;

            /// The scheme's effects and which of them exclude each other.
            pub const EFFECTS: #rt::effects::EffectTable = #rt::effects::EffectTable { #effects };
            #[doc = #doc_variants]
            pub const VARIANTS: &'static [u64] = #variants;
            const __FIXED: u64 = #fixed;
            const __GENERIC: ::core::option::Option<usize> = #generic;
            const __PASSES: &'static [&'static [#rt::plan_info::PassInfo]] = #passes;
            const __TEXTS: &'static [&'static str] = #texts;
            const __GHOST: &'static [bool] = #ghost;

            /// The scheme with its kernel at smoothing length `h`, the default effects on
            /// (all but the later alternatives of each `exclusive` group).
            pub fn new(h: f64, params: #params_ty<D>) -> Self #bound {
                Self::with_kernel(#rt::kernel::Kernel::new(Self::KERNEL, h, D), params)
            }

            /// The scheme with another kernel, the default effects on.
            pub fn with_kernel(kernel: #rt::kernel::Kernel, params: #params_ty<D>) -> Self #bound {
                let effects = Self::EFFECTS.default_set();
                Self { params, kernel, effects, variant: Self::variant_of(effects) }
            }

            /// The same scheme with only the named effects (and the always-on ones) switched on.
            pub fn with_effects<S: ::core::convert::AsRef<str>>(
                self,
                names: &[S],
            ) -> ::core::result::Result<Self, #rt::effects::EffectError> {
                let set = Self::EFFECTS.select(names)?;
                ::core::result::Result::Ok(Self { effects: set, variant: Self::variant_of(set), ..self })
            }

            /// The same scheme with the effect set `set` (the always-on effects added).
            pub fn with_effect_set(
                self,
                set: #rt::effects::EffectSet,
            ) -> ::core::result::Result<Self, #rt::effects::EffectError> {
                let set = #rt::effects::EffectSet(set.0 | Self::EFFECTS.always().0);
                Self::EFFECTS.check(set)?;
                ::core::result::Result::Ok(Self { effects: set, variant: Self::variant_of(set), ..self })
            }

            /// The effects switched on.
            pub fn effects(&self) -> #rt::effects::EffectSet {
                self.effects
            }

            /// True when `effects` runs code specialised for it (not the generic variant).
            pub fn is_specialised(&self) -> bool {
                self.variant < Self::VARIANTS.len()
            }

            fn variant_of(set: #rt::effects::EffectSet) -> usize {
                let key = set.0 | Self::__FIXED;
                match Self::VARIANTS.iter().position(|&m| m == key) {
                    ::core::option::Option::Some(v) => v,
                    // Only valid sets reach here; with every valid set compiled, they all match.
                    ::core::option::Option::None => Self::__GENERIC.unwrap_or(0),
                }
            }

            /// `dp/drho` of the equation of state.
            #[allow(unused_variables, unused_parens, clippy::all)]
            pub fn dp_drho(&self, rho: f64) -> f64 {
                #dp_drho
            }

            #rate_fns
        }

        #stages

        #all
        impl<const D: usize> #rt::Scheme<D> for #name<D> #bound {
            fn name(&self) -> ::std::string::String {
                ::std::string::String::from(#name_str)
            }
            fn kernel(&self) -> #rt::kernel::Kernel {
                self.kernel
            }
            fn rho0(&self) -> f64 {
                self.density(0.0)
            }
            fn sound_speed(&self) -> f64 {
                self.dp_drho(self.density(0.0)).sqrt()
            }
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn kinematic_viscosity(&self) -> f64 {
                #kinematic_viscosity
            }
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn pressure(&self, rho: f64) -> f64 {
                #pressure
            }
            fn density(&self, p: f64) -> f64 {
                // Safeguarded Newton on p(rho) = p for an increasing equation of state: bracket
                // the root by doubling or halving from 1, then Newton steps that stay inside the
                // bracket (bisection otherwise). Exact after one step for a linear one.
                let f = |rho: f64| self.pressure(rho) - p;
                let (mut lo, mut hi) = (1.0f64, 1.0f64);
                if f(1.0) < 0.0 {
                    while f(hi) < 0.0 && hi < 1e300 {
                        lo = hi;
                        hi *= 2.0;
                    }
                } else {
                    while f(lo) > 0.0 && lo > 1e-300 {
                        hi = lo;
                        lo *= 0.5;
                    }
                }
                let mut rho = hi;
                for _ in 0..200 {
                    let fr = f(rho);
                    if fr == 0.0 {
                        break;
                    }
                    if fr < 0.0 { lo = rho } else { hi = rho }
                    let mut next = rho - fr / self.dp_drho(rho);
                    if !(next >= lo && next <= hi) {
                        next = 0.5 * (lo + hi);
                    }
                    let done = (next - rho).abs() <= 1e-15 * next.abs();
                    rho = next;
                    if done {
                        break;
                    }
                }
                rho
            }
            #hooks
            fn rates(&self, ctx: &#rt::RateContext<'_, D>, out: &mut #rt::Rates<D>) {
                let wanted = match ctx.set {
                    #rt::RateSet::All => 0,
                    #rt::RateSet::Density => 1,
                    #rt::RateSet::Momentum => 2,
                };
                match (self.variant, wanted) {
                    #dispatch
                    _ => ::core::unreachable!("no compiled code for variant {}", self.variant),
                }
            }
            fn reads_ghost_velocity(&self) -> bool {
                Self::__GHOST[self.variant]
            }
            fn evolves_pressure(&self) -> bool {
                #evolves_pressure
            }
            fn conserves(&self) -> &'static [&'static str] {
                Self::CONSERVES
            }
            fn reproduces(&self) -> &'static [#rt::Consistency] {
                Self::REPRODUCES
            }
            fn stages(&self) -> &'static [(&'static str, &'static str)] {
                Self::STAGES
            }
            fn plan(&self) -> ::core::option::Option<#rt::plan_info::PlanInfo> {
                ::core::option::Option::Some(#rt::plan_info::PlanInfo {
                    scheme: #name_str,
                    dimension: D,
                    checked_in: Self::DIMENSIONS,
                    kernel: self.kernel.choice(),
                    effects: self.effects.names(&Self::EFFECTS),
                    specialised: self.is_specialised(),
                    variants: Self::VARIANTS.len(),
                    passes: Self::__PASSES[self.variant],
                    text: Self::__TEXTS[self.variant],
                })
            }
        }
    }
}
