//! The rate functions: fused loops over the pair list accumulating a pass's sums, then the
//! per-row assembly of `d(rho)/dt` and `d(u)/dt` from them.

use super::{node_ident, Emitter, Env, Wanted};
use crate::builtins::{Locality, PairTerm, Shape, Storage};
use crate::graph::{Node, NodeId};
use crate::plan::{PairPass, PassKind};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use std::collections::BTreeSet;

/// How many rows a pair loop runs over: every row (a pass), or one (`contributions`), which
/// decides what is worth computing per particle before it.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Rows {
    All,
    One,
}

/// A pair loop's code: `before` the loop, then per pair `geometry`, `kernel` and `rest`.
pub(super) struct PairLoop {
    pub before: TokenStream,
    pub geometry: TokenStream,
    pub kernel: TokenStream,
    pub rest: TokenStream,
}

/// The kernel values a density pass reads, which the momentum pass before it keeps for it
/// (`sph_runtime::kernel_cache`): the column of `KernelCache` that holds them, the value
/// a momentum pass stores from its `__wf`, and the `__wf` a density pass rebuilds from the
/// stored value (the part it does not read is zero, and unread).
#[derive(Clone, Copy, PartialEq)]
pub(super) enum KernelReads {
    W,
    F,
    Both,
}

impl KernelReads {
    fn of(terms: &BTreeSet<PairTerm>) -> Option<Self> {
        match (terms.contains(&PairTerm::W), terms.contains(&PairTerm::F)) {
            (true, true) => Some(Self::Both),
            (true, false) => Some(Self::W),
            (false, true) => Some(Self::F),
            (false, false) => None,
        }
    }

    fn column(self) -> TokenStream {
        match self {
            Self::W => quote!(w),
            Self::F => quote!(f),
            Self::Both => quote!(wf),
        }
    }

    fn zero(self) -> TokenStream {
        match self {
            Self::Both => quote!((0.0f64, 0.0f64)),
            _ => quote!(0.0f64),
        }
    }

    fn stored(self) -> TokenStream {
        match self {
            Self::W => quote!(__wf.0),
            Self::F => quote!(__wf.1),
            Self::Both => quote!(__wf),
        }
    }

    fn rebuilt(self, value: TokenStream) -> TokenStream {
        match self {
            Self::W => quote!(let __wf = (#value, 0.0f64);),
            Self::F => quote!(let __wf = (0.0f64, #value);),
            Self::Both => quote!(let __wf = #value;),
        }
    }
}

impl Emitter<'_> {
    /// The pieces of one loop over the pair list computing the sums of `passes`:
    /// `(before the loop, per pair)`. `cond(k)` guards the accumulation of slot `k`. With
    /// `min_r2`, the smallest `r2` to another particle is also folded into the accumulator's
    /// element of that index (the monitor's closest pair, at no pass of its own).
    pub(super) fn pair_loop(
        &self,
        passes: &[&PairPass],
        cond: impl Fn(usize) -> TokenStream,
        min_r2: Option<usize>,
        rows: Rows,
    ) -> (TokenStream, TokenStream) {
        let l = self.pair_loop_parts(passes, cond, min_r2, rows);
        let (geometry, kernel, rest) = (l.geometry, l.kernel, l.rest);
        (l.before, quote!(#geometry #kernel #rest))
    }

    /// The pair terms the sums of `passes` read, closed over their inputs (gradW needs dx
    /// and F, F needs r2, ...); with `min_r2`, `r2` too.
    pub(super) fn pair_terms(&self, passes: &[&PairPass], min_r2: bool) -> BTreeSet<PairTerm> {
        let mut terms: BTreeSet<PairTerm> = passes
            .iter()
            .flat_map(|p| p.pair_terms.iter().copied())
            .collect();
        if min_r2 {
            terms.insert(PairTerm::R2);
        }
        let mut stack: Vec<PairTerm> = terms.iter().copied().collect();
        while let Some(t) = stack.pop() {
            for &d in t.inputs() {
                if terms.insert(d) {
                    stack.push(d);
                }
            }
        }
        terms
    }

    /// [`Self::pair_loop`] in its parts: the per-pair code is `geometry` (`__dx`, `__r2`),
    /// then `kernel` (`let __wf = (W, F);`, empty when no sum reads the kernel), then `rest`,
    /// so that a pass can take its kernel values from elsewhere ([`KernelReads`]).
    pub(super) fn pair_loop_parts(
        &self,
        passes: &[&PairPass],
        cond: impl Fn(usize) -> TokenStream,
        min_r2: Option<usize>,
        rows: Rows,
    ) -> PairLoop {
        let g = &self.plan.graph;
        let rt = quote!(::sph::__private::runtime);
        let mut pair_nodes: BTreeSet<NodeId> = BTreeSet::new();
        let mut slots: BTreeSet<usize> = BTreeSet::new();
        for pass in passes {
            pair_nodes.extend(pass.pair_nodes.iter().copied());
            slots.extend(pass.sums.iter().copied());
        }
        let terms = self.pair_terms(passes, min_r2.is_some());
        let mut geometry = TokenStream::new();
        if terms.contains(&PairTerm::Dx) {
            geometry.extend(quote!(let __dx = domain.delta(&p.x[i], &p.x[j]);));
        }
        if terms.contains(&PairTerm::R2) {
            geometry.extend(quote!(let __r2 = __dx.norm_squared();));
        }
        // The block's own kernel inline (its coefficients as literals); another kernel a
        // scene chose through its descriptor's compiled evaluation.
        let reads_kernel = terms.contains(&PairTerm::W) || terms.contains(&PairTerm::F);
        let mut kernel = TokenStream::new();
        if reads_kernel {
            let inline = crate::kernel::emit::evaluation(
                &self.checked.kernel.lowered,
                quote!(&__scales),
                quote!(__r2),
            );
            kernel.extend(quote!(
                let __wf = if __own_kernel {
                    #inline
                } else {
                    #rt::kernel::SmoothingKernel::w_f(kernel, __r2)
                };
            ));
        }
        let mut per_pair = TokenStream::new();
        let reads_volume = pair_nodes
            .iter()
            .any(|n| matches!(g.node(*n), Node::Field(Storage::V, _)));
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
        if reads_volume {
            // `V = m / rho` once per particle rather than a division per pair (the
            // `precomputed volume` of the pass list; the same quotient, so the same bits).
            before.extend(match rows {
                Rows::All => quote!(
                    let __vol_column: ::std::vec::Vec<f64> =
                        p.m.iter().zip(&p.rho).map(|(m, rho)| m / rho).collect();
                    let __vol = |k: usize| __vol_column[k];
                ),
                Rows::One => quote!(let __vol = |k: usize| p.m[k] / p.rho[k];),
            });
        }
        if reads_kernel {
            let path = &self.checked.kernel.path;
            before.extend(quote!(
                let __own_kernel = kernel.is(&#path);
                let __scales = *kernel.scales();
            ));
        }
        PairLoop {
            before,
            geometry,
            kernel,
            rest: per_pair,
        }
    }

    /// The accumulator tuple's type and zero for `slots`, numbering them in order; with
    /// `min_r2`, one more `f64` element after them, starting at infinity.
    pub(super) fn accumulator(
        &mut self,
        slots: &BTreeSet<usize>,
        min_r2: bool,
    ) -> (TokenStream, TokenStream) {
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
    pub(super) fn effects_on(&self, names: &[&str]) -> TokenStream {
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

    /// The constants the rows of `fields` read (parameters, `h`, globals such as `u_max`),
    /// with their bindings: computed once before a row loop, not once per row (a global like
    /// `u_max` is itself a loop over the particles, so per row it made a step `O(N^2)`). Their
    /// values do not depend on the row, so the bits are the same.
    pub(super) fn row_constants(&self, fields: &[Storage]) -> (BTreeSet<NodeId>, TokenStream) {
        let g = &self.plan.graph;
        let roots: Vec<NodeId> = fields
            .iter()
            .filter_map(|&f| self.plan.rate(f))
            .flat_map(|r| r.terms.iter().map(|t| t.expr))
            .collect();
        let constants: Vec<NodeId> = g
            .reachable(&roots, true)
            .into_iter()
            .filter(|n| g.info(*n).loc == Locality::Const)
            .collect();
        let bindings = self.bindings(&constants, Env::Row);
        (constants.into_iter().collect(), bindings)
    }

    /// Per row: `out.<target>[i] = t0 + t1 + ...` over the rate's terms, a term of a
    /// switched effect computed only when the effect is on. `guard_all` also switches
    /// pair-level effects (the generic variant). The nodes in `hoisted` are bound before the
    /// row loop ([`Self::row_constants`]), not here.
    pub(super) fn rate_row(
        &self,
        field: Storage,
        guard_all: bool,
        hoisted: &BTreeSet<NodeId>,
    ) -> Option<TokenStream> {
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
        let bound: BTreeSet<NodeId> = g
            .reachable(&plain, true)
            .into_iter()
            .filter(|n| !hoisted.contains(n))
            .collect();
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
                        .filter(|n| !bound.contains(n) && !hoisted.contains(n))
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
    pub(super) fn rates_body(&mut self, wanted: Wanted, generic: bool) -> TokenStream {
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
        let mut row_fields = Vec::new();
        if wanted.rho() {
            row_fields.extend([Storage::Rho, Storage::P]);
        }
        if wanted.u() {
            row_fields.push(Storage::U);
        }
        let (hoisted, row_consts) = self.row_constants(&row_fields);
        let rho_row = if wanted.rho() {
            let rho = self.rate_row(Storage::Rho, generic, &hoisted);
            let p = self.rate_row(Storage::P, generic, &hoisted);
            Some(quote!(#rho #p))
        } else {
            None
        };
        let u_row = if wanted.u() {
            self.rate_row(Storage::U, generic, &hoisted)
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
                #row_consts
                for i in 0..n_rows {
                    #rho_row
                    #u_row
                }
            };
        }
        let fused = wanted == Wanted::All;
        let l = self.pair_loop_parts(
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
            Rows::All,
        );
        let traversal = self.rate_traversal(wanted, &l, &acc_ty);
        let before = &l.before;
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
            #traversal
            #clear_min
            #row_consts
            for (i, acc) in accs.iter().enumerate() {
                #rho_row
                #u_row
                #store_min
            }
        }
    }
}

impl Emitter<'_> {
    /// The traversal of a rates function's pair loop `l` over the rows `0..n_rows` into
    /// `accs`. Under kick-drift-kick a momentum pass is followed by a density pass at the
    /// same positions: when the density pass reads the kernel, the momentum pass keeps the
    /// values it reads in `out.kernel_cache` (when asked to, by `keep`), and the density
    /// pass reads them back for the fluid rows while they are `valid` instead of evaluating
    /// the kernel (wall rows, which the momentum pass does not visit, evaluate it). The same
    /// values either way, so the same bits. `acc_ty` is the accumulator's type.
    fn rate_traversal(&self, wanted: Wanted, l: &PairLoop, acc_ty: &TokenStream) -> TokenStream {
        let rt = quote!(::sph::__private::runtime);
        let (geometry, kernel, rest) = (&l.geometry, &l.kernel, &l.rest);
        let plain = quote!(
            #rt::pair_pass::for_each_row(ctx.exec, ctx.pairs, 0..n_rows, &mut accs, |_| zero, |i, j, a| {
                #geometry #kernel #rest
            });
        );
        let density = self.plan.pass(PassKind::Density);
        let reads = density.and_then(|d| KernelReads::of(&self.pair_terms(&[d], false)));
        let Some(reads) = reads.filter(|_| !kernel.is_empty()) else {
            return plain;
        };
        let (column, zero, stored) = (reads.column(), reads.zero(), reads.stored());
        match wanted {
            Wanted::Momentum => quote! {
                if out.kernel_cache.keep {
                    let __cache = &mut out.kernel_cache;
                    // Every entry is written by the pass: only a longer list zero-fills.
                    __cache.#column.resize(ctx.pairs.offsets[n_rows] as usize, #zero);
                    #rt::pair_pass::for_each_row_storing(
                        ctx.exec, ctx.pairs, 0..n_rows, &mut accs, &mut __cache.#column, |_| zero,
                        |i, j, __kept, a| {
                            #geometry #kernel
                            *__kept = #stored;
                            #rest
                        },
                    );
                    __cache.valid = true;
                } else {
                    #plain
                }
            },
            Wanted::Density => {
                let rebuilt = reads.rebuilt(quote!(__kept[__k]));
                quote! {
                    // One evaluating closure for the rows without kept values (all of them,
                    // or the wall rows), one reading them.
                    let __evaluated = |i: usize, j: usize, a: &mut #acc_ty| {
                        #geometry #kernel #rest
                    };
                    let __fluid_rows = nf.min(n_rows);
                    let __kept = &out.kernel_cache.#column;
                    if out.kernel_cache.valid
                        && __kept.len() == ctx.pairs.offsets[__fluid_rows] as usize
                    {
                        let (__fluid, __walls) = accs.split_at_mut(__fluid_rows);
                        #rt::pair_pass::for_each_row_indexed(
                            ctx.exec, ctx.pairs, 0..__fluid_rows, __fluid, |_| zero,
                            |i, j, __k, a| {
                                #geometry #rebuilt #rest
                            },
                        );
                        #rt::pair_pass::for_each_row(
                            ctx.exec, ctx.pairs, __fluid_rows..n_rows, __walls, |_| zero, &__evaluated,
                        );
                    } else {
                        #rt::pair_pass::for_each_row(
                            ctx.exec, ctx.pairs, 0..n_rows, &mut accs, |_| zero, &__evaluated,
                        );
                    }
                }
            }
            Wanted::All => plain,
        }
    }
}

#[cfg(test)]
mod tests {
    use quote::quote;

    /// The volume of a pair loop comes from a column computed before it, once per particle;
    /// the one-row `contributions` divides in place (a column would cost a pass over every
    /// particle for one row).
    #[test]
    fn pair_loops_read_the_volume_from_a_column() {
        let c = crate::compile(quote! {
            pub scheme Volumes {
                kernel: wendland_c2;
                param c0: m/s, rho0: kg/m^3;
                field rho: kg/m^3, p: Pa, u: vec m/s;
                p = c0 * c0 * (rho - rho0);
                effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
                effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
                d(x)/dt = u;
            }
        })
        .unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
        let code = c.tokens.to_string();
        let (rates, contributions) = code.split_once("fn contributions").expect("both");
        assert!(rates.contains("__vol (j)"), "{rates}");
        assert!(rates.contains("__vol_column"), "{rates}");
        assert!(!rates.contains("p . m [j] / p . rho [j]"), "{rates}");
        let contributions = contributions.split("fn rates").next().unwrap();
        assert!(!contributions.contains("__vol_column"), "{contributions}");
        assert!(
            contributions.contains("let __vol = | k : usize | p . m [k] / p . rho [k]"),
            "{contributions}"
        );
    }

    /// A row loop reads its constants from before the loop: `u_max` (a loop over every
    /// particle) once per after-step pass, not once per row, which made a step with shifting
    /// `O(N^2)`; a parameter once per rates call.
    #[test]
    fn row_loops_compute_their_constants_once_before_the_loop() {
        let c = crate::compile(quote! {
            pub scheme Shifted {
                kernel: wendland_c2;
                param c0: m/s, rho0: kg/m^3;
                field rho: kg/m^3, p: Pa, u: vec m/s;
                p = c0 * c0 * (rho - rho0);
                effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
                effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j) + rho0 / rho_i * body_force;
                d(x)/dt = u;
                effect shifting: after_step x += -h * u_max * dt * sum_j(gradW_ij * V_j);
            }
        })
        .unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
        let code = c.tokens.to_string();
        // Every function with a row loop: the constant is bound before it, never inside it.
        let mut hoisted = Vec::new();
        for (function, constant) in [
            ("fn after_step", "ctx . max_speed"),
            ("fn __rates", "self . params . rho0"),
        ] {
            for body in code.split(function).skip(1) {
                let body = body.split("fn ").next().unwrap();
                let Some((before, rows)) =
                    body.split_once("for (i , acc) in accs . iter () . enumerate ()")
                else {
                    continue;
                };
                assert!(!rows.contains(constant), "{function}: {rows}");
                if before.contains(constant) {
                    hoisted.push(function);
                }
            }
        }
        assert!(hoisted.contains(&"fn after_step"), "{code}");
        assert!(hoisted.contains(&"fn __rates"), "{code}");
    }
}
