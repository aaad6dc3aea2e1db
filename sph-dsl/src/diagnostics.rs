//! Errors collected across the stages, each pointing at the exact tokens, turned into
//! `compile_error!` invocations at the end.

use proc_macro2::{Delimiter, Group, Literal, Span, TokenStream};
use quote::{quote, quote_spanned};
use syn::Ident;

pub use sph_names::{did_you_mean, suggest};

/// All errors found so far.
#[derive(Default)]
pub struct Diagnostics {
    /// First token, last token, message.
    errors: Vec<(Span, Span, String)>,
    /// The parameters of the scheme being checked, for its stub (see
    /// [`Diagnostics::record_stub_params`]).
    stub_params: Option<Vec<(Ident, bool)>>,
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

    /// Records `other`'s errors after this one's, each message after `prefix`.
    pub fn absorb(&mut self, other: Diagnostics, prefix: &str) {
        self.errors.extend(
            other
                .errors
                .into_iter()
                .map(|(first, last, m)| (first, last, format!("{prefix}{m}"))),
        );
    }

    /// The messages, in order (for tests).
    pub fn messages(&self) -> Vec<String> {
        self.errors.iter().map(|(_, _, m)| m.clone()).collect()
    }

    /// Records the parameters (name, is a vector) of the scheme being checked, so that if it
    /// fails the expansion ends with its stub API ([`crate::emit::surface::stub`], the
    /// emitter's own items with empty constants and bodies that never run): code that builds
    /// and uses the scheme then adds no errors of its own to the block's.
    pub fn record_stub_params(&mut self, params: &[(Ident, bool)]) {
        self.stub_params = Some(params.to_vec());
    }

    /// The parameters [`Diagnostics::record_stub_params`] recorded, if it was called.
    pub fn stub_params(&self) -> Option<&[(Ident, bool)]> {
        self.stub_params.as_deref()
    }

    /// One `compile_error!` per error, each spanned to its tokens.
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
            .collect()
    }
}
