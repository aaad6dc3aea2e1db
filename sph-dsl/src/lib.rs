//! The `sph_scheme!` compiler as an ordinary library: tokens in, tokens (or errors) out.
//!
//! [`expand`] runs the whole pipeline, one stage per module, each producing a value with a
//! `Display` that can be printed or snapshot-tested:
//!
//! 1. [`syntax`]: `syn` parses the block into a spanned AST, and [`extend`] merges in the
//!    library block it `extends` ([`library`]);
//! 2. [`check`]: names, shapes, localities and units;
//! 3. [`graph`]: a hash-consed DAG with constant folding and `i`-factors hoisted out of sums;
//! 4. [`plan`]: equation of state, fused pair passes, rate assembly, access modes;
//! 5. [`emit`]: `quote!` tokens calling the runtime through `::sph::__private::runtime`.
//!
//! Errors from every stage are collected in [`diagnostics::Diagnostics`] and returned as
//! `compile_error!`s spanned to the offending tokens, followed by a stub type so that code
//! using the scheme does not add errors of its own.

pub mod builtins;
pub mod check;
pub mod cost;
pub mod diagnostics;
pub mod emit;
pub mod extend;
pub mod graph;
pub mod kernel;
pub mod library;
pub mod plan;
pub mod syntax;
pub mod units;

use diagnostics::Diagnostics;
use proc_macro2::TokenStream;
use quote::quote;

/// Every stage's result, for inspection and tests.
pub struct Compiled {
    pub syntax: syntax::SchemeDef,
    pub checked: check::Checked,
    pub plan: plan::Plan,
    pub tokens: TokenStream,
}

/// Runs the pipeline; `Err` carries every error found.
pub fn compile(input: TokenStream) -> Result<Compiled, (Diagnostics, Option<syn::Ident>)> {
    let mut diag = Diagnostics::default();
    let syntax: syntax::SchemeDef = match syn::parse2(input.clone()) {
        Ok(s) => s,
        Err(e) => {
            for err in e {
                diag.error(err.span(), err.to_string());
            }
            return Err((diag, scheme_name(input)));
        }
    };
    let name = Some(syntax.name.clone());
    for b in &syntax.broken {
        for err in b.error.clone() {
            diag.error(err.span(), err.to_string());
        }
    }
    let Some(syntax) = extend::resolve(syntax, &mut diag) else {
        return Err((diag, name));
    };
    let Some(checked) = check::check(&syntax, &mut diag) else {
        return Err((diag, name));
    };
    let Some(plan) = plan::plan(&checked, &mut diag) else {
        return Err((diag, name));
    };
    let tokens = emit::emit(&checked, &plan);
    Ok(Compiled {
        syntax,
        checked,
        plan,
        tokens,
    })
}

/// The name after `scheme` in a block that did not parse, so a stub can still be emitted.
fn scheme_name(input: TokenStream) -> Option<syn::Ident> {
    let mut tokens = input.into_iter();
    while let Some(t) = tokens.next() {
        if let proc_macro2::TokenTree::Ident(i) = &t {
            if i == "scheme" {
                if let Some(proc_macro2::TokenTree::Ident(name)) = tokens.next() {
                    return Some(name);
                }
            }
        }
    }
    None
}

/// The macro's body: the generated code, or the errors plus a stub.
pub fn expand(input: TokenStream) -> TokenStream {
    match compile(input) {
        Ok(c) => c.tokens,
        Err((diag, name)) => {
            let errors = diag.to_compile_errors();
            let stub = name.map(|n| quote!(#[allow(dead_code)] pub struct #n<const D: usize = 2>;));
            quote!(#errors #stub)
        }
    }
}
