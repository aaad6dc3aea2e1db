//! The `sph_scheme!` procedural macro: an adapter that hands its tokens to
//! [`sph_dsl::expand`] and returns what comes back (generated code or `compile_error!`s).
//! All logic lives in `sph-dsl`, which is an ordinary library and tested as one.

use proc_macro::TokenStream;

/// Compiles a WCSPH scheme written as equations into a type implementing
/// `sph::runtime::Scheme`. See the `sph` crate's documentation for the language.
#[proc_macro]
pub fn sph_scheme(input: TokenStream) -> TokenStream {
    sph_dsl::expand(input.into()).into()
}
