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

/// A smoothing kernel written as `w(q)`: the compiler derives its gradient, checks its
/// normalisation and writes the runtime's descriptor as a `static` named after the kernel in
/// capitals (see `sph_dsl::kernel` for the item's grammar).
#[proc_macro]
pub fn sph_kernel(input: TokenStream) -> TokenStream {
    sph_dsl::kernel::expand(input.into()).into()
}
