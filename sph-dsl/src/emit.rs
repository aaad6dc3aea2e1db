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

use crate::builtins::{AuxName, Func, Global, Locality, PairTerm, Shape, Storage};
use crate::check::Checked;
use crate::cost::pass_cost;
use crate::graph::{Node, NodeId};
use crate::plan::{PairPass, PassKind, Plan};
use crate::syntax::BinOp;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use std::collections::{BTreeMap, BTreeSet};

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

impl Emitter<'_> {
    fn field(&self, s: Storage, loc: Locality, env: Env) -> TokenStream {
        if env == Env::Eos {
            return quote!(rho);
        }
        let idx = if loc == Locality::J {
            quote!(j)
        } else {
            quote!(i)
        };
        match s {
            Storage::Rho => quote!(p.rho[#idx]),
            Storage::P => quote!(p.p[#idx]),
            Storage::U => quote!(p.u[#idx]),
            Storage::X => quote!(p.x[#idx]),
            Storage::M => quote!(p.m[#idx]),
            Storage::V => quote!((p.m[#idx] / p.rho[#idx])),
            Storage::Ug => quote!(p.ug[#idx]),
            Storage::Fluid => quote!((if #idx < nf { 1.0f64 } else { 0.0f64 })),
            Storage::Aux(name) => {
                let col = self.aux_column(name);
                match self.aux_shape(name) {
                    Shape::Vector => quote!(::sph::__private::runtime::Vector::<D>::from_fn(
                        |__d, _| p.aux[#col + __d][#idx]
                    )),
                    _ => quote!(p.aux[#col][#idx]),
                }
            }
        }
    }

    /// Shape of the auxiliary field `name`.
    fn aux_shape(&self, name: AuxName) -> Shape {
        self.checked
            .fields
            .iter()
            .find(|f| matches!(f.storage, Storage::Aux(n) if n == name))
            .map(|f| f.shape)
            .unwrap_or(Shape::Scalar)
    }

    /// The first auxiliary column of field `name`: scalars take one column, vectors `D`, in
    /// declaration order.
    fn aux_column(&self, name: AuxName) -> TokenStream {
        let (mut scalars, mut vectors) = (0usize, 0usize);
        for f in &self.checked.fields {
            match f.storage {
                Storage::Aux(n) if n == name => break,
                Storage::Aux(_) if f.shape == Shape::Vector => vectors += 1,
                Storage::Aux(_) => scalars += 1,
                _ => {}
            }
        }
        quote!((#scalars + #vectors * D))
    }

    /// Number of auxiliary columns the scheme stores.
    fn aux_columns(&self) -> TokenStream {
        let (mut scalars, mut vectors) = (0usize, 0usize);
        for f in &self.checked.fields {
            match f.storage {
                Storage::Aux(_) if f.shape == Shape::Vector => vectors += 1,
                Storage::Aux(_) => scalars += 1,
                _ => {}
            }
        }
        quote!((#scalars + #vectors * D))
    }

    /// The expression of one node, its children referred to by their bindings.
    fn expr(&self, id: NodeId, env: Env) -> TokenStream {
        let g = &self.plan.graph;
        let c = |k: &NodeId| node_ident(*k);
        match g.node(id) {
            Node::Num(b) => {
                let lit = Literal::f64_suffixed(f64::from_bits(*b));
                quote!(#lit)
            }
            Node::Param(k) => {
                let name = &self.checked.params[*k].name;
                quote!(self.params.#name)
            }
            Node::H => quote!(h),
            Node::Dim => quote!((D as f64)),
            Node::BodyForce => quote!(ctx.body_force),
            Node::Global(k) => match k {
                Global::Dt => quote!(ctx.dt),
                // Derived where it is needed: only an update that runs reads it.
                Global::UMax => quote!(p.max_speed()),
                Global::Dp => quote!(ctx.spacing),
                Global::WDp => quote!(::sph::__private::runtime::kernel::SmoothingKernel::w(
                    kernel,
                    ctx.spacing * ctx.spacing
                )),
            },
            Node::W0 => quote!(::sph::__private::runtime::kernel::SmoothingKernel::w(
                kernel, 0.0
            )),
            Node::Field(s, l) => self.field(*s, *l, env),
            Node::Pair(t) => match t {
                PairTerm::Dx => quote!(__dx),
                PairTerm::R2 => quote!(__r2),
                PairTerm::W => quote!(__wf.0),
                PairTerm::F => quote!(__wf.1),
                PairTerm::R | PairTerm::GradW => unreachable!("lowered to sqrt(r2) and dx * F"),
            },
            Node::Neg(a) => {
                let a = c(a);
                quote!(-#a)
            }
            Node::Bin(op, a, b) => {
                let (a, b) = (c(a), c(b));
                match op {
                    BinOp::Add => quote!(#a + #b),
                    BinOp::Sub => quote!(#a - #b),
                    BinOp::Mul => quote!(#a * #b),
                    BinOp::Div => quote!(#a / #b),
                    BinOp::Lt => quote!(#a < #b),
                    BinOp::Le => quote!(#a <= #b),
                    BinOp::Gt => quote!(#a > #b),
                    BinOp::Ge => quote!(#a >= #b),
                }
            }
            Node::Call(f, args) => {
                let a: Vec<_> = args.iter().map(c).collect();
                match f {
                    Func::Dot => {
                        let (x, y) = (&a[0], &a[1]);
                        quote!(#x.dot(&#y))
                    }
                    Func::Norm => {
                        let x = &a[0];
                        quote!(#x.norm())
                    }
                    Func::Sqrt | Func::Exp | Func::Ln | Func::Tanh | Func::Abs => {
                        let x = &a[0];
                        let m = format_ident!("{}", f.name());
                        quote!(#x.#m())
                    }
                    Func::Sign => {
                        let x = &a[0];
                        quote!({
                            let __s: f64 = #x;
                            if __s > 0.0 {
                                1.0
                            } else if __s < 0.0 {
                                -1.0
                            } else {
                                __s
                            }
                        })
                    }
                    Func::Clamp => {
                        // max then min: no panic on crossed bounds, unlike `f64::clamp`.
                        let (x, lo, hi) = (&a[0], &a[1], &a[2]);
                        quote!(#x.max(#lo).min(#hi))
                    }
                    Func::Pow => {
                        let (x, y) = (&a[0], &a[1]);
                        quote!(#x.powf(#y))
                    }
                    Func::Min | Func::Max => {
                        let (x, y) = (&a[0], &a[1]);
                        let m = format_ident!("{}", f.name());
                        quote!(#x.#m(#y))
                    }
                    Func::Select => {
                        let (cnd, x, y) = (&a[0], &a[1], &a[2]);
                        quote!(if #cnd { #x } else { #y })
                    }
                    Func::Outer => {
                        let (x, y) = (&a[0], &a[1]);
                        quote!((#x * #y.transpose()))
                    }
                    Func::Inverse => {
                        let x = &a[0];
                        quote!(::sph::__private::runtime::linalg::inverse_or_identity(&#x))
                    }
                    Func::SumJ => unreachable!("lowered to Sum nodes"),
                }
            }
            Node::Pow(a, n) => {
                let a = c(a);
                quote!(#a.powi(#n))
            }
            Node::Sum(_) => {
                let k = self
                    .plan
                    .sums
                    .iter()
                    .position(|s| s.node == id)
                    .expect("every sum has a slot");
                let pos = syn::Index::from(self.slot_pos[&k]);
                quote!(acc.#pos)
            }
        }
    }

    /// `let nK = ...;` for each node of `nodes` in order.
    fn bindings(&self, nodes: &[NodeId], env: Env) -> TokenStream {
        nodes
            .iter()
            .map(|&n| {
                let name = node_ident(n);
                let e = self.expr(n, env);
                quote!(let #name = #e;)
            })
            .collect()
    }

    fn zero(&self, shape: Shape) -> TokenStream {
        match shape {
            Shape::Scalar => quote!(0.0f64),
            Shape::Vector => quote!(::sph::__private::runtime::Vector::<D>::zeros()),
            Shape::Matrix => quote!(::sph::__private::runtime::linalg::Matrix::<D>::zeros()),
        }
    }

    /// The pieces of one loop over the pair list computing the sums of `passes`:
    /// `(before the loop, per pair)`. `cond(k)` guards the accumulation of slot `k`. With
    /// `min_r2`, the smallest `r2` to another particle is also folded into the accumulator's
    /// element of that index (the monitor's closest pair, at no pass of its own).
    fn pair_loop(
        &self,
        passes: &[&PairPass],
        cond: impl Fn(usize) -> TokenStream,
        min_r2: Option<usize>,
    ) -> (TokenStream, TokenStream) {
        let g = &self.plan.graph;
        let rt = quote!(::sph::__private::runtime);
        let mut pair_nodes: BTreeSet<NodeId> = BTreeSet::new();
        let mut terms: BTreeSet<PairTerm> = BTreeSet::new();
        let mut slots: BTreeSet<usize> = BTreeSet::new();
        for pass in passes {
            pair_nodes.extend(pass.pair_nodes.iter().copied());
            terms.extend(pass.pair_terms.iter().copied());
            slots.extend(pass.sums.iter().copied());
        }
        if min_r2.is_some() {
            terms.insert(PairTerm::R2);
        }
        // Close the pair terms over their inputs (gradW needs dx and F, F needs r2, ...).
        let mut stack: Vec<PairTerm> = terms.iter().copied().collect();
        while let Some(t) = stack.pop() {
            for &d in t.inputs() {
                if terms.insert(d) {
                    stack.push(d);
                }
            }
        }
        let mut per_pair = TokenStream::new();
        if terms.contains(&PairTerm::Dx) {
            per_pair.extend(quote!(let __dx = domain.delta(&p.x[i], &p.x[j]);));
        }
        if terms.contains(&PairTerm::R2) {
            per_pair.extend(quote!(let __r2 = __dx.norm_squared();));
        }
        // The block's own kernel inline (its coefficients as literals); another kernel a
        // scene chose through its descriptor's compiled evaluation.
        let reads_kernel = terms.contains(&PairTerm::W) || terms.contains(&PairTerm::F);
        if reads_kernel {
            let inline = crate::kernel::emit::evaluation(
                &self.checked.kernel.lowered,
                quote!(&__scales),
                quote!(__r2),
            );
            per_pair.extend(quote!(
                let __wf = if __own_kernel {
                    #inline
                } else {
                    #rt::kernel::SmoothingKernel::w_f(kernel, __r2)
                };
            ));
        }
        // Constants are computed once before the loop, everything else per pair.
        let (constants, pair_nodes): (Vec<NodeId>, Vec<NodeId>) = pair_nodes
            .into_iter()
            .filter(|n| !matches!(g.node(*n), Node::Sum(_)))
            .partition(|n| g.info(*n).loc == Locality::Const);
        per_pair.extend(self.bindings(&pair_nodes, Env::Pair));
        for k in slots {
            let pos = syn::Index::from(self.slot_pos[&k]);
            let body = node_ident(self.plan.sums[k].body);
            let c = cond(k);
            per_pair.extend(quote!(if #c { a.#pos += #body; }));
        }
        if let Some(k) = min_r2 {
            let pos = syn::Index::from(k);
            per_pair.extend(quote!(if j != i && __r2 < a.#pos { a.#pos = __r2; }));
        }
        let mut before = self.bindings(&constants, Env::Pair);
        if reads_kernel {
            let path = &self.checked.kernel.path;
            before.extend(quote!(
                let __own_kernel = kernel.is(&#path);
                let __scales = *kernel.scales();
            ));
        }
        (before, per_pair)
    }

    /// The accumulator tuple's type and zero for `slots`, numbering them in order; with
    /// `min_r2`, one more `f64` element after them, starting at infinity.
    fn accumulator(&mut self, slots: &BTreeSet<usize>, min_r2: bool) -> (TokenStream, TokenStream) {
        let rt = quote!(::sph::__private::runtime);
        self.slot_pos = slots.iter().enumerate().map(|(n, &k)| (k, n)).collect();
        let (mut ty, mut zero) = (TokenStream::new(), TokenStream::new());
        for &k in slots {
            let shape = self.plan.sums[k].shape;
            ty.extend(match shape {
                Shape::Scalar => quote!(f64,),
                Shape::Vector => quote!(#rt::Vector<D>,),
                Shape::Matrix => quote!(#rt::linalg::Matrix<D>,),
            });
            let z = self.zero(shape);
            zero.extend(quote!(#z,));
        }
        if min_r2 {
            ty.extend(quote!(f64,));
            zero.extend(quote!(f64::INFINITY,));
        }
        (quote!((#ty)), quote!((#zero)))
    }

    /// `self.effects.contains(k) || ...` for the effects of `names` (`-`: always true).
    fn effects_on(&self, names: &[&str]) -> TokenStream {
        let mut any = Vec::new();
        for name in names {
            match self.plan.effects.iter().position(|e| e.name == *name) {
                Some(k) if !self.plan.effects[k].always => {
                    any.push(quote!(self.effects.contains(#k)))
                }
                _ => return quote!(true),
            }
        }
        if any.is_empty() {
            quote!(true)
        } else {
            quote!((#(#any)||*))
        }
    }

    /// Per row: `out.<target>[i] = t0 + t1 + ...` over the rate's terms, a term of a
    /// switched effect computed only when the effect is on. `guard_all` also switches
    /// pair-level effects (the generic variant).
    fn rate_row(&self, field: Storage, guard_all: bool) -> Option<TokenStream> {
        let r = self.plan.rate(field)?;
        let g = &self.plan.graph;
        let switched = |t: &crate::plan::PlannedTerm| -> Option<TokenStream> {
            let k = self
                .plan
                .effects
                .iter()
                .position(|e| Some(e.name.as_str()) == t.effect.as_deref())?;
            let e = &self.plan.effects[k];
            (!e.always && (guard_all || !e.pair_level)).then(|| quote!(self.effects.contains(#k)))
        };
        let plain: Vec<NodeId> = r
            .terms
            .iter()
            .filter(|t| switched(t).is_none())
            .map(|t| t.expr)
            .collect();
        let bound: BTreeSet<NodeId> = g.reachable(&plain, true).into_iter().collect();
        let mut body = self.bindings(&bound.iter().copied().collect::<Vec<_>>(), Env::Row);
        let mut names = Vec::new();
        for (n, t) in r.terms.iter().enumerate() {
            let name = format_ident!("__t{}", n);
            match switched(t) {
                None => {
                    let e = node_ident(t.expr);
                    body.extend(quote!(let #name = #e;));
                }
                Some(on) => {
                    let own: Vec<NodeId> = g
                        .reachable(&[t.expr], true)
                        .into_iter()
                        .filter(|n| !bound.contains(n))
                        .collect();
                    let b = self.bindings(&own, Env::Row);
                    let e = node_ident(t.expr);
                    let z = self.zero(g.info(t.expr).shape);
                    body.extend(quote!(let #name = if #on { #b #e } else { #z };));
                }
            }
            names.push(name);
        }
        let target = match field {
            Storage::Rho => quote!(out.drho[i]),
            Storage::P => quote!(out.dp[i]),
            Storage::X => quote!(__dr[i]),
            _ => quote!(out.du[i]),
        };
        Some(quote!({ #body #target = #(#names)+*; }))
    }

    /// The body of one rates function for `wanted`; `generic` switches every effect at run
    /// time instead of relying on the plan being restricted.
    fn rates_body(&mut self, wanted: Wanted, generic: bool) -> TokenStream {
        let plan = self.plan;
        let rt = quote!(::sph::__private::runtime);
        let passes: Vec<&PairPass> = plan
            .passes
            .iter()
            .filter(|p| match p.kind {
                PassKind::Density => wanted.rho(),
                PassKind::Momentum => wanted.u(),
                PassKind::Field(_) | PassKind::AfterStep => false,
            })
            .collect();
        let density: BTreeSet<usize> = plan
            .pass(PassKind::Density)
            .filter(|_| wanted.rho())
            .map(|p| p.sums.iter().copied().collect())
            .unwrap_or_default();
        let slots: BTreeSet<usize> = passes.iter().flat_map(|p| p.sums.iter().copied()).collect();
        // The momentum pass also finds each row's closest neighbour (`Rates::min_r2`).
        let min_r2 = (wanted.u() && !slots.is_empty()).then_some(slots.len());
        let (acc_ty, acc_zero) = self.accumulator(&slots, min_r2.is_some());
        let rho_row = if wanted.rho() {
            let rho = self.rate_row(Storage::Rho, generic);
            let p = self.rate_row(Storage::P, generic);
            Some(quote!(#rho #p))
        } else {
            None
        };
        let u_row = if wanted.u() {
            self.rate_row(Storage::U, generic)
        } else {
            None
        };
        let u_row = u_row.map(|r| {
            if wanted.rho() {
                quote!(if i < nf #r)
            } else {
                r
            }
        });
        let n_rows = if wanted.rho() {
            quote!(if ctx.wall_density_rates {
                p.owned().end
            } else {
                nf
            })
        } else {
            quote!(nf)
        };
        let head = quote! {
            let p = ctx.particles;
            let domain = ctx.domain;
            let kernel = &self.kernel;
            let h = #rt::kernel::SmoothingKernel::h(kernel);
            let nf = p.n_fluid();
            let n_rows = #n_rows;
        };
        if slots.is_empty() {
            return quote! {
                #head
                for i in 0..n_rows {
                    #rho_row
                    #u_row
                }
            };
        }
        let fused = wanted == Wanted::All;
        let (before, per_pair) = self.pair_loop(
            &passes,
            |k| {
                let mut c = if generic {
                    self.effects_on(&plan.sum_effects(k))
                } else {
                    quote!(true)
                };
                if fused && !density.contains(&k) {
                    c = quote!(#c && i < nf);
                }
                c
            },
            min_r2,
        );
        let store_min = min_r2.map(|k| {
            let pos = syn::Index::from(k);
            quote!(out.min_r2[i] = acc.#pos;)
        });
        let clear_min = min_r2.map(|_| {
            quote! {
                out.min_r2.clear();
                out.min_r2.resize(p.len(), f64::INFINITY);
            }
        });
        quote! {
            #head
            let zero: #acc_ty = #acc_zero;
            let mut accs = ::std::vec![zero; n_rows];
            #before
            #rt::pair_pass::for_each_row(ctx.exec, ctx.pairs, 0..n_rows, &mut accs, |_| zero, |i, j, a| {
                #per_pair
            });
            #clear_min
            for (i, acc) in accs.iter().enumerate() {
                #rho_row
                #u_row
                #store_min
            }
        }
    }

    /// `contributions`: every sum of the density and momentum passes for the one row `i`,
    /// then each rate term of an active effect evaluated on its own (the whole plan, so any
    /// effect set is covered; speed does not matter for one row).
    fn contributions_fn(&mut self) -> TokenStream {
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
        let (before, per_pair) = self.pair_loop(&passes, |_| quote!(true), None);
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
    /// into a periodic box. `None` when the block has no `after_step` item.
    fn after_step_fn(&mut self) -> Option<TokenStream> {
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
        let (before, per_pair) =
            self.pair_loop(&pass, |k| self.effects_on(&plan.sum_effects(k)), None);
        let row = self.rate_row(Storage::X, true);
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
        Some(quote! {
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
    fn readers(&self, field: Storage) -> Vec<&str> {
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
    fn fields_fn(&mut self) -> Option<TokenStream> {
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
            let (before, per_pair) = self.pair_loop(&pass, |_| quote!(true), None);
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
    let vis = &checked.vis;
    let attrs = &checked.attrs;
    let params_ty = format_ident!("{}Params", name);
    let name_str = name.to_string();

    let param_fields = checked.params.iter().map(|p| {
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
    let param_names: Vec<String> = checked.params.iter().map(|p| p.name.to_string()).collect();
    let param_names_tokens = str_slice(&param_names);
    let param_from = checked.params.iter().map(|p| {
        let n = &p.name;
        let s = n.to_string();
        match p.shape {
            Shape::Scalar => quote!(#n: value(#s).ok_or(#s)?,),
            _ => quote!(#n: return ::core::result::Result::Err(#s),),
        }
    });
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
    let plan_text = plan.to_string();
    let evolves_p = plan.evolves_p;
    let fields_fn = e.fields_fn();
    let contributions_fn = e.contributions_fn();
    let after_step_fn = e.after_step_fn();
    let doc_plan = format!(
        "The plan `{name_str}` compiled into, every effect on (also printed by `sph explain`)."
    );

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

    // One function per (effect set, rate set), identical bodies written once.
    let mut bodies: Vec<(String, TokenStream)> = Vec::new();
    let mut table: Vec<[usize; 3]> = Vec::new();
    let mut infos = Vec::new();
    let mut texts = Vec::new();
    let mut ghost = Vec::new();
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
            row[n] = match bodies.iter().position(|(k, _)| *k == key) {
                Some(i) => i,
                None => {
                    bodies.push((key, body));
                    bodies.len() - 1
                }
            };
        }
        table.push(row);
        infos.push(pass_infos(p));
        let mut text = p.to_string();
        if generic {
            text = format!("generic variant: every pair term of the scheme is computed, the sums of inactive effects are skipped\n{text}");
        }
        texts.push(text);
        ghost.push(
            p.passes
                .iter()
                .any(|pass| pass.gathers.contains(&(Storage::Ug, Locality::J))),
        );
    }
    let n_specialised = plan.variants.len();
    let variant_masks = &plan.variants;
    let rate_fns = bodies.iter().enumerate().map(|(n, (_, body))| {
        let f = format_ident!("__rates{}", n);
        quote! {
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn #f(&self, ctx: &#rt::RateContext<'_, D>, out: &mut #rt::Rates<D>) {
                #body
            }
        }
    });
    let dispatch = table.iter().enumerate().flat_map(|(v, row)| {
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
    let n_functions = bodies.len();
    let doc_variants = format!(
        "Effect sets compiled into specialised code ({n_specialised}, {n_functions} rate functions){}.",
        if plan.complete { "; they cover every valid set" } else { "; other sets run the generic variant" }
    );

    quote! {
        #own_kernel

        #[doc = concat!("Parameters of [`", #name_str, "`].")]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #vis struct #params_ty<const D: usize = 2> {
            #(#param_fields)*
        }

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

        impl<const D: usize> #params_ty<D> {
            /// The parameters' names, in declaration order.
            pub const NAMES: &'static [&'static str] = #param_names_tokens;

            /// The parameters from a lookup by name; `Err(name)` for the first one it does
            /// not give (or a vector parameter, which cannot be given as one number).
            pub fn from_fn(
                mut value: impl FnMut(&'static str) -> ::core::option::Option<f64>,
            ) -> ::core::result::Result<Self, &'static str> {
                #[allow(unreachable_code)]
                ::core::result::Result::Ok(Self { #(#param_from)* })
            }
        }

        impl<const D: usize> #name<D> {
            #[doc = #doc_plan]
            pub const PLAN: &'static str = #plan_text;
            /// The kernel the scheme names.
            pub const KERNEL: #rt::kernel::KernelChoice = #kernel_choice;

            /// What the block says its rates conserve (`conserves: ...;`), which the generated
            /// checks hold it to.
            pub const CONSERVES: &'static [&'static str] = &[#(#conserves),*];

            /// The scheme's effects and which of them exclude each other.
            pub const EFFECTS: #rt::effects::EffectTable = #rt::effects::EffectTable {
                effects: &[#(#effect_infos),*],
                exclusive: &[#(#exclusive),*],
            };
            #[doc = #doc_variants]
            pub const VARIANTS: &'static [u64] = &[#(#variant_masks),*];
            const __FIXED: u64 = #fixed;
            const __GENERIC: ::core::option::Option<usize> = #generic_index;
            const __PASSES: &'static [&'static [#rt::plan_info::PassInfo]] = &[#(#infos),*];
            const __TEXTS: &'static [&'static str] = &[#(#texts),*];
            const __GHOST: &'static [bool] = &[#(#ghost),*];

            /// The scheme with its kernel at smoothing length `h`, the default effects on
            /// (all but the later alternatives of each `exclusive` group).
            pub fn new(h: f64, params: #params_ty<D>) -> Self {
                Self::with_kernel(#rt::kernel::Kernel::new(Self::KERNEL, h, D), params)
            }

            /// The scheme with another kernel, the default effects on.
            pub fn with_kernel(kernel: #rt::kernel::Kernel, params: #params_ty<D>) -> Self {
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
                #deos_b
                #deos_out
            }

            #(#rate_fns)*
        }

        impl<const D: usize> #rt::Scheme<D> for #name<D> {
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
                #nu
            }
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn pressure(&self, rho: f64) -> f64 {
                #eos_b
                #eos_out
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
            #fields_fn
            #contributions_fn
            #after_step_fn
            fn rates(&self, ctx: &#rt::RateContext<'_, D>, out: &mut #rt::Rates<D>) {
                let wanted = match ctx.set {
                    #rt::RateSet::All => 0,
                    #rt::RateSet::Density => 1,
                    #rt::RateSet::Momentum => 2,
                };
                match (self.variant, wanted) {
                    #(#dispatch)*
                    _ => ::core::unreachable!("no compiled code for variant {}", self.variant),
                }
            }
            fn reads_ghost_velocity(&self) -> bool {
                Self::__GHOST[self.variant]
            }
            fn evolves_pressure(&self) -> bool {
                #evolves_p
            }
            fn conserves(&self) -> &'static [&'static str] {
                Self::CONSERVES
            }
            fn stages(&self) -> &'static [(&'static str, &'static str)] {
                Self::STAGES
            }
            fn plan(&self) -> ::core::option::Option<#rt::plan_info::PlanInfo> {
                ::core::option::Option::Some(#rt::plan_info::PlanInfo {
                    scheme: #name_str,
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
