//! Stage 5, emit: `quote!` tokens for the plan, calling only the runtime API re-exported at
//! `::sph::__private::runtime` (so a block compiles in any crate that depends on `sph`).
//!
//! For `scheme Name` the output is:
//! - `NameParams<D>`: one public field per parameter (`f64`, or `Vector<D>` for `vec`);
//! - `Name<D>`: the params and the kernel, with `new(h, params)`, `with_kernel`, and the
//!   constants `PLAN` (the plan as text) and `KERNEL`;
//! - `impl Scheme<D> for Name<D>`: `pressure` from the equation of state, `density` by
//!   Newton's method on it, `rates` dispatching on the active effect set and the wanted rates
//!   to one function per compiled case.
//!
//! **Variants.** For each effect set of [`Plan::variants`] and each rate set (both rates,
//! density only, momentum only) the emitter writes one function from the restricted plan
//! ([`Plan::restrict`]): inactive effects' sums, pair terms and gathers are not in its code
//! at all, and a pass with nothing to sum is not run. Functions with identical bodies (the
//! density pass does not change when only momentum effects differ) are written once.
//! Row-level effects (a body force) are switched by a branch per row. When the compiled sets
//! do not cover every valid set, one more *generic* function per rate set computes every
//! term's pair values and adds only those of active effects.
//!
//! **Files.** [`surface`] writes the public API around the code (also the stub of a block that
//! failed); `rates.rs` the pair loops and rate assembly of the `__ratesN` functions;
//! `hooks.rs` the optional `Scheme` methods (`update_fields`, `contributions`, `after_step`);
//! `expr.rs` one graph node's expression; this file the entry point and the variants.

use crate::builtins::{Locality, Storage};
use crate::check::Checked;
use crate::cost::pass_cost;
use crate::graph::NodeId;
use crate::plan::{PassKind, Plan};
use proc_macro2::TokenStream;
use quote::{format_ident, quote, ToTokens};
use std::collections::BTreeMap;

/// Where node values come from.
#[derive(Clone, Copy, PartialEq)]
enum Env {
    /// Inside the pair loop: `i`, `j`, pair terms.
    Pair,
    /// Per row after the pass: `i` and the accumulators.
    Row,
    /// The equation of state: the argument `rho`.
    Eos,
}

fn node_ident(id: NodeId) -> proc_macro2::Ident {
    format_ident!("n{}", id.0)
}

struct Emitter<'a> {
    plan: &'a Plan,
    checked: &'a Checked,
    /// Position of each sum slot in the accumulator tuple of the function being written.
    slot_pos: BTreeMap<usize, usize>,
}

/// Which rates a generated function computes.
#[derive(Clone, Copy, PartialEq)]
enum Wanted {
    All,
    Density,
    Momentum,
}

impl Wanted {
    fn rho(self) -> bool {
        self != Wanted::Momentum
    }
    fn u(self) -> bool {
        self != Wanted::Density
    }
}

mod expr;
mod hooks;
mod rates;
pub mod surface;

/// `&["a", "b"]`.
fn str_slice<S: AsRef<str>>(items: &[S]) -> TokenStream {
    let items = items.iter().map(|s| s.as_ref());
    quote!(&[#(#items),*])
}

/// The static description of a plan's passes (`PassInfo`s) for `sph plan`.
fn pass_infos(plan: &Plan) -> TokenStream {
    let rt = quote!(::sph::__private::runtime);
    let infos = plan.passes.iter().map(|pass| {
        let (kind, rows) = match pass.kind {
            PassKind::Field(s) => (
                format!("field {}", s.name()),
                "fluid rows, before the equation of state",
            ),
            PassKind::Density => (
                "density".to_string(),
                "fluid rows (and wall rows for DBC walls)",
            ),
            PassKind::Momentum => ("momentum".to_string(), "fluid rows"),
            PassKind::AfterStep => ("after step".to_string(), "fluid rows, once after each step"),
        };
        let mut effects: Vec<&str> = Vec::new();
        for &k in &pass.sums {
            for e in plan.sum_effects(k) {
                if !effects.contains(&e) {
                    effects.push(e);
                }
            }
        }
        let effects = str_slice(&effects);
        let terms: Vec<&str> = pass.pair_terms.iter().map(|t| t.name()).collect();
        let terms = str_slice(&terms);
        let gathers: Vec<String> = pass
            .gathers
            .iter()
            .map(|(s, l)| format!("{}_{}", s.name(), l.name()))
            .collect();
        let gathers = str_slice(&gathers);
        let c2 = pass_cost(plan, pass, 2);
        let c3 = pass_cost(plan, pass, 3);
        let (f2, b2, f3, b3) = (c2.flops, c2.bytes, c3.flops, c3.bytes);
        let (reads_w, reads_f) = (c2.reads_w, c2.reads_f);
        quote!(#rt::plan_info::PassInfo {
            kind: #kind,
            rows: #rows,
            effects: #effects,
            pair_terms: #terms,
            gathers: #gathers,
            flops: if D == 3 { #f3 } else { #f2 },
            bytes: if D == 3 { #b3 } else { #b2 },
            reads_w: #reads_w,
            reads_f: #reads_f,
        })
    });
    quote!(&[#(#infos),*])
}

/// The tokens for a planned scheme.
pub fn emit(checked: &Checked, plan: &Plan) -> TokenStream {
    let mut e = Emitter {
        plan,
        checked,
        slot_pos: BTreeMap::new(),
    };
    let rt = quote!(::sph::__private::runtime);
    let name = &checked.name;
    let name_str = name.to_string();
    let param_names: Vec<String> = checked.params.iter().map(|p| p.name.to_string()).collect();
    let kernel_choice = {
        let path = &checked.kernel.path;
        let support = proc_macro2::Literal::f64_suffixed(checked.kernel.support);
        quote!(#rt::kernel::KernelChoice { def: &#path, support: #support })
    };
    // A kernel the block defines: its descriptor, beside the scheme.
    let own_kernel = checked.kernel.item.as_ref().map(|item| {
        crate::kernel::emit::descriptor(
            item,
            &checked.kernel.lowered,
            crate::kernel::emit::Placement::InBlock,
        )
    });
    let g = &plan.graph;
    let eos_nodes = g.reachable(&[plan.eos.0], false);
    let eos_b = e.bindings(&eos_nodes, Env::Eos);
    let eos_out = node_ident(plan.eos.0);
    let deos_nodes = g.reachable(&[plan.eos.1], false);
    let deos_b = e.bindings(&deos_nodes, Env::Eos);
    let deos_out = node_ident(plan.eos.1);
    // The viscous time-step limit: the block's `limit viscous: ...`, in force while one
    // active effect reads every parameter it reads.
    let nu = match &plan.viscous_limit {
        Some((id, params)) => {
            let nodes = g.reachable(&[*id], false);
            let b = e.bindings(&nodes, Env::Eos);
            let out = node_ident(*id);
            quote!(if Self::EFFECTS.params_used_together(self.effects, &[#(#params),*]) {
                let h = #rt::kernel::SmoothingKernel::h(&self.kernel);
                #b
                #out
            } else {
                0.0
            })
        }
        None => quote!(0.0),
    };
    let conserves: Vec<&str> = checked.conserves.iter().map(|q| q.name()).collect();
    let reproduces = checked.reproduces.iter().map(|c| {
        let order = match c.order {
            crate::check::Order::Constant => quote!(#rt::FieldOrder::Constant),
            crate::check::Order::Linear => quote!(#rt::FieldOrder::Linear),
        };
        let (field, effects) = (c.field, &c.effects);
        quote!(#rt::Consistency { order: #order, field: #field, effects: &[#(#effects),*] })
    });
    let plan_text = plan.to_string();
    let evolves_p = plan.evolves_p;
    let fields_fn = e.fields_fn();
    let contributions_fn = e.contributions_fn();
    let after_step_fn = e.after_step_fn();

    // The effect table.
    let effect_infos = plan.effects.iter().map(|ef| {
        let n = &ef.name;
        let (always, pair, body_force) = (ef.always, ef.pair_level, ef.body_force);
        let params: Vec<&str> = ef.params.iter().map(|&k| param_names[k].as_str()).collect();
        let params = str_slice(&params);
        let rates: Vec<&str> = ef.rates.iter().map(|r| r.name()).collect();
        let rates = str_slice(&rates);
        quote!(#rt::effects::EffectInfo {
            name: #n, always: #always, pair_level: #pair, params: #params, rates: #rates, body_force: #body_force,
        })
    });
    let exclusive = plan.exclusive.iter().map(|g| {
        let names: Vec<&str> = g.iter().map(|&k| plan.effects[k].name.as_str()).collect();
        str_slice(&names)
    });
    let fixed: u64 = plan
        .effects
        .iter()
        .enumerate()
        .filter(|(_, ef)| ef.always || !ef.pair_level || ef.only_after_step())
        .fold(0, |m, (k, _)| m | (1 << k));

    let v = variants(checked, plan);
    let n_specialised = plan.variants.len();
    let variant_masks = &plan.variants;
    let rate_fns = v.bodies.iter().enumerate().map(|(n, body)| {
        let f = format_ident!("__rates{}", n);
        quote! {
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn #f(&self, ctx: &#rt::RateContext<'_, D>, out: &mut #rt::Rates<D>) {
                #body
            }
        }
    });
    let dispatch = v.table.iter().enumerate().flat_map(|(v, row)| {
        row.iter().enumerate().map(move |(w, &f)| {
            let f = format_ident!("__rates{}", f);
            quote!((#v, #w) => self.#f(ctx, out),)
        })
    });
    let generic_index = if plan.complete {
        quote!(::core::option::Option::None)
    } else {
        quote!(::core::option::Option::Some(#n_specialised))
    };
    let (infos, texts, ghost) = (&v.infos, &v.texts, &v.ghost);
    surface::write(&surface::Surface {
        dimensions: &checked.dimensions,
        name,
        item_attrs: TokenStream::new(),
        vis: checked.vis.to_token_stream(),
        attrs: &checked.attrs,
        params: checked
            .params
            .iter()
            .map(|p| surface::Param {
                name: p.name.clone(),
                shape: p.shape,
                unit: p.unit,
            })
            .collect(),
        consts: surface::Consts {
            plan: quote!(#plan_text),
            kernel: kernel_choice,
            conserves: quote!(&[#(#conserves),*]),
            reproduces: quote!(&[#(#reproduces),*]),
            effects: quote!(effects: &[#(#effect_infos),*], exclusive: &[#(#exclusive),*]),
            variants: quote!(&[#(#variant_masks),*]),
            fixed: quote!(#fixed),
            generic: generic_index,
            passes: quote!(&[#(#infos),*]),
            texts: quote!(&[#(#texts),*]),
            ghost: quote!(&[#(#ghost),*]),
            doc_plan: format!(
                "The plan `{name_str}` compiled into, every effect on (also printed by `sph explain`)."
            ),
            doc_variants: format!(
                "Effect sets compiled into specialised code ({n_specialised}, {} rate functions){}.",
                v.bodies.len(),
                if plan.complete { "; they cover every valid set" } else { "; other sets run the generic variant" }
            ),
        },
        code: surface::Code {
            own_kernel: own_kernel.unwrap_or_default(),
            dp_drho: quote!(#deos_b #deos_out),
            pressure: quote!(#eos_b #eos_out),
            kinematic_viscosity: nu,
            evolves_pressure: quote!(#evolves_p),
            rate_fns: quote!(#(#rate_fns)*),
            dispatch: quote!(#(#dispatch)*),
            hooks: quote!(#fields_fn #contributions_fn #after_step_fn),
            stages: TokenStream::new(),
        },
    })
}

/// The compiled cases: one function per (effect set, rate set), identical bodies written
/// once.
struct Variants {
    /// The distinct function bodies.
    bodies: Vec<TokenStream>,
    /// Per variant, the body index for each rate set (all, density, momentum).
    table: Vec<[usize; 3]>,
    /// Per variant: its passes for `sph plan`, its plan text, whether it reads ghost velocity.
    infos: Vec<TokenStream>,
    texts: Vec<String>,
    ghost: Vec<bool>,
}

/// The specialised variants of [`Plan::variants`], then the generic one where they do not
/// cover every valid set (see the module docs).
fn variants(checked: &Checked, plan: &Plan) -> Variants {
    let mut keys: Vec<String> = Vec::new();
    let mut out = Variants {
        bodies: Vec::new(),
        table: Vec::new(),
        infos: Vec::new(),
        texts: Vec::new(),
        ghost: Vec::new(),
    };
    let mut cases: Vec<(&Plan, bool)> = Vec::new();
    let restricted: Vec<Plan> = plan.variants.iter().map(|&m| plan.restrict(m)).collect();
    cases.extend(restricted.iter().map(|p| (p, false)));
    if !plan.complete {
        cases.push((plan, true));
    }
    for &(p, generic) in &cases {
        let mut v = Emitter {
            plan: p,
            checked,
            slot_pos: BTreeMap::new(),
        };
        let mut row = [0; 3];
        for (n, wanted) in [Wanted::All, Wanted::Density, Wanted::Momentum]
            .into_iter()
            .enumerate()
        {
            let body = v.rates_body(wanted, generic);
            let key = body.to_string();
            row[n] = match keys.iter().position(|k| *k == key) {
                Some(i) => i,
                None => {
                    keys.push(key);
                    out.bodies.push(body);
                    out.bodies.len() - 1
                }
            };
        }
        out.table.push(row);
        out.infos.push(pass_infos(p));
        let mut text = p.to_string();
        if generic {
            text = format!("generic variant: every pair term of the scheme is computed, the sums of inactive effects are skipped\n{text}");
        }
        out.texts.push(text);
        out.ghost.push(
            p.passes
                .iter()
                .any(|pass| pass.gathers.contains(&(Storage::Ug, Locality::J))),
        );
    }
    out
}
