//! The `sph_scheme!` compiler as an ordinary library: tokens in, tokens (or errors) out.
//!
//! [`expand`] runs the whole pipeline, one stage per module, each producing a value with a
//! `Display` that can be printed or snapshot-tested:
//!
//! 1. [`syntax`]: `syn` parses the block into a spanned AST, and [`extend`] merges in the
//!    library block it `extends` ([`library`]);
//! 2. [`check`]: names, shapes, localities and units, and everything the later stages rely
//!    on, the number of effect sets to compile included (the later stages raise no errors);
//! 3. [`lowering`]: the scheme as one hash-consed DAG ([`graph`]: constant folding, shared
//!    subterms, `i`-factors hoisted out of sums) with its equation of state, field
//!    equations, limits and rate terms as roots, then rewritten by the named optimisation
//!    [`passes`] (strength reduction); [`Compiled::graph`] is the graph after them;
//! 4. [`plan`]: fused pair passes, rate assembly, access modes, the effect sets to compile;
//! 5. [`emit`]: `quote!` tokens calling the runtime through `::sph::__private::runtime`.
//!
//! [`Compiled`] keeps every stage's value; [`Compiled::stage`] prints one by name (`sph
//! explain SCHEME --stage S` shows a library scheme's).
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
pub mod lowering;
pub mod passes;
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
    pub graph: lowering::Lowered,
    pub plan: plan::Plan,
    /// The emitted scheme; [`Compiled::expansion`] adds its `STAGES` constant.
    pub tokens: TokenStream,
}

/// The names of the stages [`Compiled::stage`] prints, in pipeline order.
pub const STAGES: [&str; 5] = ["syntax", "checked", "graph", "plan", "emit"];

impl Compiled {
    /// Stage `name` of [`STAGES`] as text (`emit`: [`Compiled::tokens`] on one line).
    pub fn stage(&self, name: &str) -> Option<String> {
        Some(match name {
            "syntax" => self.syntax.to_string(),
            "checked" => self.checked.to_string(),
            "graph" => self.graph.to_string(),
            "plan" => self.plan.to_string(),
            "emit" => self.tokens.to_string(),
            _ => return None,
        })
    }

    /// What the macro expands to: [`Compiled::tokens`] and the scheme's `STAGES` constant,
    /// every stage's text for `sph explain --stage`.
    pub fn expansion(&self) -> TokenStream {
        let tokens = &self.tokens;
        let stages = self.stages_const();
        quote!(#tokens #stages)
    }

    fn stages_const(&self) -> TokenStream {
        let texts: Vec<(&str, String)> = STAGES
            .iter()
            .map(|&s| (s, self.stage(s).expect("a stage of STAGES")))
            .collect();
        emit::surface::stages_const(&self.checked.name, &texts)
    }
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
    let mut graph = lowering::lower(&checked);
    passes::run_all(&mut graph);
    let plan = plan::plan(&checked, &graph);
    let tokens = emit::emit(&checked, &plan);
    Ok(Compiled {
        syntax,
        checked,
        graph,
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
        Ok(c) => c.expansion(),
        Err((diag, name)) => {
            let errors = diag.to_compile_errors();
            let stub = name.map(|n| match diag.stub_params() {
                Some(params) => emit::surface::stub(&n, params),
                None => quote!(#[allow(dead_code)] pub struct #n<const D: usize = 2>;),
            });
            quote!(#errors #stub)
        }
    }
}
