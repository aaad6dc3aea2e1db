//! Errors collected across the stages, each pointing at the exact tokens, turned into
//! `compile_error!` invocations at the end.

use proc_macro2::{Delimiter, Group, Literal, Span, TokenStream};
use quote::{format_ident, quote, quote_spanned};
use syn::Ident;

/// All errors found so far.
#[derive(Default)]
pub struct Diagnostics {
    /// First token, last token, message.
    errors: Vec<(Span, Span, String)>,
    /// Stand-ins for what a failed scheme would have defined besides its type, emitted after
    /// the errors (see [`Diagnostics::stub_companions`]).
    companions: TokenStream,
}

impl Diagnostics {
    /// Records an error at `span` (one token).
    pub fn error(&mut self, span: Span, message: impl Into<String>) {
        self.errors.push((span, span, message.into()));
    }

    /// Records an error underlining everything from the token at `first` to the token at
    /// `last` (a whole expression, say).
    pub fn error_range(&mut self, first: Span, last: Span, message: impl Into<String>) {
        self.errors.push((first, last, message.into()));
    }

    /// True when nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.errors.is_empty()
    }

    /// The messages, in order (for tests).
    pub fn messages(&self) -> Vec<String> {
        self.errors.iter().map(|(_, _, m)| m.clone()).collect()
    }

    /// Records the scheme's name and parameters (name, is a vector) so that, if the block
    /// fails, the errors are followed by stand-ins for `NameParams`, `Name::new`,
    /// `Name::with_kernel`, `Name::dp_drho`, `PLAN`, `KERNEL`, `Clone`, `Debug` and `Scheme`
    /// (the API [`crate::emit`] generates; keep the two in step): the expansion
    /// declares the stub `struct Name<const D: usize = 2>;` itself, and with these, code that
    /// builds and uses the scheme adds no errors of its own to the block's.
    pub fn stub_companions(&mut self, name: &Ident, params: &[(Ident, bool)]) {
        let rt = quote!(::sph::__private::runtime);
        let params_ty = format_ident!("{}Params", name);
        let fields = params.iter().map(|(p, vector)| {
            let ty = if *vector {
                quote!(#rt::Vector<D>)
            } else {
                quote!(f64)
            };
            quote!(pub #p: #ty,)
        });
        let never = quote!(::core::unreachable!("this scheme did not compile"));
        self.companions = quote! {
            #[allow(dead_code)]
            #[derive(Clone, Copy, Debug, PartialEq)]
            pub struct #params_ty<const D: usize = 2> { #(#fields)* }

            #[allow(dead_code, unused_variables, clippy::all)]
            impl<const D: usize> #name<D> {
                pub const PLAN: &'static str = "";
                pub const KERNEL: #rt::kernel::KernelChoice = #rt::kernel::KernelChoice::of(&::sph::kernels::WENDLAND_C2);
                pub fn new(h: f64, params: #params_ty<D>) -> Self { #never }
                pub fn with_kernel(kernel: #rt::kernel::Kernel, params: #params_ty<D>) -> Self { #never }
                pub fn dp_drho(&self, rho: f64) -> f64 { #never }
            }

            impl<const D: usize> ::core::clone::Clone for #name<D> {
                fn clone(&self) -> Self { #never }
            }

            impl<const D: usize> ::core::fmt::Debug for #name<D> {
                fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result { #never }
            }

            #[allow(unused_variables, clippy::all)]
            impl<const D: usize> #rt::Scheme<D> for #name<D> {
                fn name(&self) -> ::std::string::String { #never }
                fn kernel(&self) -> #rt::kernel::Kernel { #never }
                fn rho0(&self) -> f64 { #never }
                fn sound_speed(&self) -> f64 { #never }
                fn kinematic_viscosity(&self) -> f64 { #never }
                fn pressure(&self, rho: f64) -> f64 { #never }
                fn density(&self, p: f64) -> f64 { #never }
                fn rates(&self, ctx: &#rt::RateContext<'_, D>, out: &mut #rt::Rates<D>) { #never }
            }
        };
    }

    /// One `compile_error!` per error, each spanned to its tokens, then the stub's companions
    /// (when [`Diagnostics::stub_companions`] was called).
    ///
    /// A span cannot be joined on stable Rust, so a range is made the way `syn::Error` makes
    /// one: the path `::core::compile_error!` carries the first token's span and the braces
    /// the last token's, and rustc reports the invocation from the one to the other.
    pub fn to_compile_errors(&self) -> TokenStream {
        self.errors
            .iter()
            .map(|(first, last, msg)| {
                let mut lit = Literal::string(msg);
                lit.set_span(*last);
                let mut body = Group::new(Delimiter::Brace, quote!(#lit));
                body.set_span(*last);
                quote_spanned! {*first=> ::core::compile_error! #body}
            })
            .chain(std::iter::once(self.companions.clone()))
            .collect()
    }
}

/// The closest of `candidates` to `name`, if it is close enough to be a likely typo.
pub fn suggest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (strsim::damerau_levenshtein(name, c), c))
        .filter(|&(d, c)| d <= 2.max(name.len() / 4) && d < c.len().max(name.len()))
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
}

/// `"; did you mean `x`?"` or nothing.
pub fn did_you_mean<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    suggest(name, candidates)
        .map(|s| format!("; did you mean `{s}`?"))
        .unwrap_or_default()
}
