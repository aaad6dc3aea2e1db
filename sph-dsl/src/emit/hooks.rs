//! The optional `Scheme` methods a block may need: `contributions` (each effect's terms for
//! one row, for the per-effect tables), `after_step` (the after-step pass, e.g. shifting) and
//! `update_fields` (fields defined by equations with sums, before the equation of state).

use super::rates::Rows;
use super::{node_ident, Emitter, Env};
use crate::builtins::{Shape, Storage};
use crate::graph::{Node, NodeId};
use crate::plan::{PairPass, PassKind};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use std::collections::BTreeSet;

impl Emitter<'_> {
    /// `contributions`: every sum of the density and momentum passes for the one row `i`,
    /// then each rate term of an active effect evaluated on its own (the whole plan, so any
    /// effect set is covered; speed does not matter for one row).
    pub(super) fn contributions_fn(&mut self) -> TokenStream {
        let plan = self.plan;
        let g = &plan.graph;
        let rt = quote!(::sph::__private::runtime);
        let passes: Vec<&PairPass> = plan
            .passes
            .iter()
            .filter(|p| !matches!(p.kind, PassKind::Field(_) | PassKind::AfterStep))
            .collect();
        let slots: BTreeSet<usize> = passes.iter().flat_map(|p| p.sums.iter().copied()).collect();
        let (acc_ty, acc_zero) = self.accumulator(&slots, false);
        let (before, per_pair) = self.pair_loop(&passes, |_| quote!(true), None, Rows::One);
        let mut terms = TokenStream::new();
        for r in plan.rates.iter().filter(|r| r.field != Storage::X) {
            let field = r.field.name();
            for (n, t) in r.terms.iter().enumerate() {
                let nodes = g.reachable(&[t.expr], true);
                let b = self.bindings(&nodes, Env::Row);
                let e = node_ident(t.expr);
                let value = match g.info(t.expr).shape {
                    Shape::Scalar => quote!(::std::vec![#e]),
                    _ => quote!(#e.iter().copied().collect()),
                };
                let (label, on) = match &t.effect {
                    Some(name) => {
                        let k = plan
                            .effects
                            .iter()
                            .position(|ef| &ef.name == name)
                            .expect("every effect of a term is declared");
                        (name.clone(), quote!(self.effects.contains(#k)))
                    }
                    None => (format!("term {} of d({field})/dt", n + 1), quote!(true)),
                };
                terms.extend(quote! {
                    if #on {
                        #b
                        out.push(#rt::Contribution {
                            effect: ::std::string::String::from(#label),
                            field: #field,
                            value: #value,
                        });
                    }
                });
            }
        }
        quote! {
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn contributions(&self, ctx: &#rt::RateContext<'_, D>, i: usize) -> ::std::vec::Vec<#rt::Contribution> {
                let p = ctx.particles;
                let domain = ctx.domain;
                let kernel = &self.kernel;
                let h = #rt::kernel::SmoothingKernel::h(kernel);
                let nf = p.n_fluid();
                let mut out = ::std::vec::Vec::new();
                if i >= p.len() {
                    return out;
                }
                let zero: #acc_ty = #acc_zero;
                let mut accs = ::std::vec![zero; 1];
                #before
                #rt::pair_pass::for_each_row(#rt::pair_pass::Execution::Serial, ctx.pairs, i..i + 1, &mut accs, |_| zero, |i, j, a| {
                    #per_pair
                });
                let acc = &accs[0];
                #terms
                out
            }
        }
    }

    /// `after_step`: the sums of the after-step pass over the fluid rows, then each row's
    /// update (terms of switched effects guarded at run time) added to its position, wrapped
    /// into a periodic box; and `moves_after_step`, true when any of those effects is on (the
    /// runtime then brings the pair list up to date after the pass), and `reads_free_surface`,
    /// true when an effect that is on reads `surface_i` or `normal_i` (the runtime then
    /// detects the free surface before the pass). `None` when the block has no `after_step`
    /// item.
    pub(super) fn after_step_fn(&mut self) -> Option<TokenStream> {
        let plan = self.plan;
        plan.rate(Storage::X)?;
        let rt = quote!(::sph::__private::runtime);
        let pass: Vec<&PairPass> = plan
            .passes
            .iter()
            .filter(|p| p.kind == PassKind::AfterStep)
            .collect();
        let slots: BTreeSet<usize> = pass.iter().flat_map(|p| p.sums.iter().copied()).collect();
        let (acc_ty, acc_zero) = self.accumulator(&slots, false);
        let (before, per_pair) = self.pair_loop(
            &pass,
            |k| self.effects_on(&plan.sum_effects(k)),
            None,
            Rows::All,
        );
        let (hoisted, row_consts) = self.row_constants(&[Storage::X]);
        let row = self.rate_row(Storage::X, true, &hoisted);
        // Nothing to do, not even the pair loop, when every update's effect is off.
        let names: Vec<&str> = plan
            .rate(Storage::X)
            .map(|r| {
                r.terms
                    .iter()
                    .map(|t| t.effect.as_deref().unwrap_or("-"))
                    .collect()
            })
            .unwrap_or_default();
        let any_on = self.effects_on(&names);
        // The free-surface field, which the runtime detects before the pass only when an
        // effect that is on reads it.
        let mut surface_readers = self.readers(Storage::Surface);
        surface_readers.extend(self.readers(Storage::SurfaceNormal));
        let reads_surface = if surface_readers.is_empty() {
            quote!(false)
        } else {
            self.effects_on(&surface_readers)
        };
        Some(quote! {
            #[allow(unused_parens, clippy::all)]
            fn moves_after_step(&self) -> bool {
                #any_on
            }

            #[allow(unused_parens, clippy::all)]
            fn reads_free_surface(&self) -> bool {
                #reads_surface
            }

            #[allow(unused_variables, unused_parens, clippy::all)]
            fn after_step(&self, ctx: &mut #rt::AfterStepContext<'_, D>) {
                if !#any_on {
                    return;
                }
                let domain = ctx.domain;
                let kernel = &self.kernel;
                let h = #rt::kernel::SmoothingKernel::h(kernel);
                let nf = ctx.particles.n_fluid();
                let __dr: ::std::vec::Vec<#rt::Vector<D>> = {
                    let p: &#rt::Particles<D> = &*ctx.particles;
                    let zero: #acc_ty = #acc_zero;
                    let mut accs = ::std::vec![zero; nf];
                    #before
                    #rt::pair_pass::for_each_row(ctx.exec, ctx.pairs, 0..nf, &mut accs, |_| zero, |i, j, a| {
                        #per_pair
                    });
                    let mut __dr = ::std::vec![#rt::Vector::<D>::zeros(); nf];
                    #row_consts
                    for (i, acc) in accs.iter().enumerate() {
                        #row
                    }
                    __dr
                };
                let p = &mut *ctx.particles;
                for (i, dr) in __dr.iter().enumerate() {
                    p.x[i] += *dr;
                    domain.wrap(&mut p.x[i]);
                }
            }
        })
    }

    /// The effects (`-` for untagged terms and field equations) whose terms read `field`.
    pub(super) fn readers(&self, field: Storage) -> Vec<&str> {
        let g = &self.plan.graph;
        let reads = |root: NodeId| {
            g.reachable(&[root], false)
                .iter()
                .any(|&n| matches!(g.node(n), Node::Field(s, _) if *s == field))
        };
        let mut out: Vec<&str> = Vec::new();
        for r in &self.plan.rates {
            for t in r.terms.iter().filter(|t| reads(t.expr)) {
                let name = t.effect.as_deref().unwrap_or("-");
                if !out.contains(&name) {
                    out.push(name);
                }
            }
        }
        if self
            .plan
            .fields
            .iter()
            .any(|&(f, e)| f != field && reads(e))
        {
            out.push("-");
        }
        out
    }

    /// `update_fields`: one pass per field defined by an equation with sums, in plan order,
    /// each written to the fluid rows before the next pass reads it.
    pub(super) fn fields_fn(&mut self) -> Option<TokenStream> {
        let plan = self.plan;
        if plan.fields.is_empty() {
            return None;
        }
        let g = &plan.graph;
        let rt = quote!(::sph::__private::runtime);
        let aux_columns = self.aux_columns();
        let mut steps = TokenStream::new();
        for &(field, expr) in &plan.fields {
            let pass: Vec<&PairPass> = plan
                .passes
                .iter()
                .filter(|p| p.kind == PassKind::Field(field))
                .collect();
            let slots: BTreeSet<usize> = pass.iter().flat_map(|p| p.sums.iter().copied()).collect();
            let (acc_ty, acc_zero) = self.accumulator(&slots, false);
            let (before, per_pair) = self.pair_loop(&pass, |_| quote!(true), None, Rows::All);
            let nodes = g.reachable(&[expr], true);
            let b = self.bindings(&nodes, Env::Row);
            let total = node_ident(expr);
            let shape = g.info(expr).shape;
            let value_ty = match shape {
                Shape::Vector => quote!(#rt::Vector<D>),
                _ => quote!(f64),
            };
            // `rho` for the fluid rows; auxiliary fields for fluid and wall rows.
            let (rows, store) = match field {
                Storage::Aux(name) => {
                    let col = self.aux_column(name);
                    let store = if shape == Shape::Vector {
                        quote!(for (i, v) in values.iter().enumerate() {
                            for d in 0..D {
                                ctx.particles.aux[#col + d][i] = v[d];
                            }
                        })
                    } else {
                        quote!(ctx.particles.aux[#col][..rows].copy_from_slice(&values);)
                    };
                    (quote!(ctx.particles.owned().end), store)
                }
                _ => {
                    let target = format_ident!("{}", field.name());
                    (
                        quote!(nf),
                        quote!(ctx.particles.#target[..rows].copy_from_slice(&values);),
                    )
                }
            };
            // An auxiliary field only switched effects read is computed only when one is on.
            let needed = match field {
                Storage::Aux(_) => self.effects_on(&self.readers(field)),
                _ => quote!(true),
            };
            steps.extend(quote! {
                if #needed {
                let rows = #rows;
                let values: ::std::vec::Vec<#value_ty> = {
                    let p: &#rt::Particles<D> = &*ctx.particles;
                    let zero: #acc_ty = #acc_zero;
                    let mut accs = ::std::vec![zero; rows];
                    #before
                    #rt::pair_pass::for_each_row(ctx.exec, ctx.pairs, 0..rows, &mut accs, |_| zero, |i, j, a| {
                        #per_pair
                    });
                    accs.iter().enumerate().map(|(i, acc)| { #b #total }).collect()
                };
                #store
                }
            });
        }
        Some(quote! {
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn update_fields(&self, ctx: &mut #rt::FieldContext<'_, D>) {
                let domain = ctx.domain;
                let kernel = &self.kernel;
                let h = #rt::kernel::SmoothingKernel::h(kernel);
                let nf = ctx.particles.n_fluid();
                ctx.particles.ensure_aux(#aux_columns);
                #steps
            }
        })
    }
}
