//! Stage 5, emit: `quote!` tokens for the plan, calling only the runtime API re-exported at
//! `::sph::__private::runtime` (so a block compiles in any crate that depends on `sph`).
//!
//! For `scheme Name` the output is:
//! - `NameParams<D>`: one public field per parameter (`f64`, or `Vector<D>` for `vec`);
//! - `Name<D>`: the params and the kernel, with `new(h, params)`, `with_kernel`, and the
//!   constants `PLAN` (the plan as text) and `KERNEL`;
//! - `impl Scheme<D> for Name<D>`: `pressure` from the equation of state, `density` by
//!   Newton's method on it, `rates` dispatching to one fused pass generic over which rates
//!   are wanted (`<RHO, U>`), so the density-only and momentum-only variants drop the other
//!   sums at compile time.

use crate::builtins::{Func, Locality, PairTerm, Shape, Storage};
use crate::check::Checked;
use crate::graph::{Node, NodeId};
use crate::plan::{PairPass, PassKind, Plan};
use crate::syntax::{BinOp, KernelSpec};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use std::collections::BTreeSet;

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
        }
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
            Node::BodyForce => quote!(ctx.body_force),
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
                    Func::Sqrt | Func::Exp | Func::Abs => {
                        let x = &a[0];
                        let m = format_ident!("{}", f.name());
                        quote!(#x.#m())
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
                    Func::Pow | Func::SumJ => unreachable!("lowered to Pow and Sum nodes"),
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
                let s = format_ident!("s{}", k);
                quote!(acc.#s)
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
        }
    }

    /// The pieces of one loop over the pair list computing the sums of `passes`:
    /// `(before the loop, per pair)`. `cond(k)` guards the accumulation of slot `k`.
    fn pair_loop(
        &self,
        passes: &[&PairPass],
        cond: impl Fn(usize) -> TokenStream,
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
        if terms.contains(&PairTerm::W) || terms.contains(&PairTerm::F) {
            per_pair.extend(quote!(let __wf = #rt::kernel::SmoothingKernel::w_f(kernel, __r2);));
        }
        // Constants are computed once before the loop, everything else per pair.
        let (constants, pair_nodes): (Vec<NodeId>, Vec<NodeId>) = pair_nodes
            .into_iter()
            .filter(|n| !matches!(g.node(*n), Node::Sum(_)))
            .partition(|n| g.info(*n).loc == Locality::Const);
        per_pair.extend(self.bindings(&pair_nodes, Env::Pair));
        for k in slots {
            let s = format_ident!("s{}", k);
            let body = node_ident(self.plan.sums[k].body);
            let c = cond(k);
            per_pair.extend(quote!(if #c { a.#s += #body; }));
        }
        (self.bindings(&constants, Env::Pair), per_pair)
    }

    /// The fused rate pass, generic over which rates are wanted.
    fn pass_fn(&self, acc_ty: &proc_macro2::Ident) -> TokenStream {
        let plan = self.plan;
        let g = &plan.graph;
        let rt = quote!(::sph::__private::runtime);
        // Sum slots of each pass; a slot used by both counts as a density slot.
        let density: BTreeSet<usize> = plan
            .pass(PassKind::Density)
            .map(|p| p.sums.iter().copied().collect())
            .unwrap_or_default();
        let passes: Vec<&PairPass> = plan
            .passes
            .iter()
            .filter(|p| matches!(p.kind, PassKind::Density | PassKind::Momentum))
            .collect();
        let (before, per_pair) = self.pair_loop(&passes, |k| {
            if density.contains(&k) {
                quote!(RHO)
            } else {
                quote!(U && i < nf)
            }
        });
        let rho_rate = plan.rate(Storage::Rho).map(|r| {
            let nodes = g.reachable(&[r.total], true);
            let b = self.bindings(&nodes, Env::Row);
            let total = node_ident(r.total);
            quote!(if RHO { #b out.drho[i] = #total; })
        });
        let u_rate = plan.rate(Storage::U).map(|r| {
            let nodes = g.reachable(&[r.total], true);
            let b = self.bindings(&nodes, Env::Row);
            let total = node_ident(r.total);
            quote!(if U && i < nf { #b out.du[i] = #total; })
        });
        quote! {
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn __pass<const RHO: bool, const U: bool>(
                &self,
                ctx: &#rt::RateContext<'_, D>,
                out: &mut #rt::Rates<D>,
            ) {
                let p = ctx.particles;
                let domain = ctx.domain;
                let kernel = &self.kernel;
                let h = #rt::kernel::SmoothingKernel::h(kernel);
                let nf = p.n_fluid();
                let n_rows = if RHO && ctx.wall_density_rates { p.owned().end } else { nf };
                let zero = #acc_ty::<D>::zero();
                let mut accs = ::std::vec![zero; n_rows];
                #before
                #rt::pair_pass::for_each_row(ctx.exec, ctx.pairs, 0..n_rows, &mut accs, |_| zero, |i, j, a| {
                    #per_pair
                });
                for (i, acc) in accs.iter().enumerate() {
                    #rho_rate
                    #u_rate
                }
            }
        }
    }

    /// `update_fields`: one pass per field defined by an equation with sums, in plan order,
    /// each written to the fluid rows before the next pass reads it.
    fn fields_fn(&self, acc_ty: &proc_macro2::Ident) -> Option<TokenStream> {
        let plan = self.plan;
        if plan.fields.is_empty() {
            return None;
        }
        let g = &plan.graph;
        let rt = quote!(::sph::__private::runtime);
        let mut steps = TokenStream::new();
        for &(field, expr) in &plan.fields {
            let pass: Vec<&PairPass> = plan
                .passes
                .iter()
                .filter(|p| p.kind == PassKind::Field(field))
                .collect();
            let (before, per_pair) = self.pair_loop(&pass, |_| quote!(true));
            let nodes = g.reachable(&[expr], true);
            let b = self.bindings(&nodes, Env::Row);
            let total = node_ident(expr);
            let target = format_ident!("{}", field.name());
            steps.extend(quote! {
                let values: ::std::vec::Vec<f64> = {
                    let p: &#rt::Particles<D> = &*ctx.particles;
                    let mut accs = ::std::vec![zero; nf];
                    #before
                    #rt::pair_pass::for_each_row(ctx.exec, ctx.pairs, 0..nf, &mut accs, |_| zero, |i, j, a| {
                        #per_pair
                    });
                    accs.iter().enumerate().map(|(i, acc)| { #b #total }).collect()
                };
                ctx.particles.#target[..nf].copy_from_slice(&values);
            });
        }
        Some(quote! {
            #[allow(unused_variables, unused_parens, clippy::all)]
            fn update_fields(&self, ctx: &mut #rt::FieldContext<'_, D>) {
                let domain = ctx.domain;
                let kernel = &self.kernel;
                let h = #rt::kernel::SmoothingKernel::h(kernel);
                let nf = ctx.particles.n_fluid();
                let zero = #acc_ty::<D>::zero();
                #steps
            }
        })
    }
}

/// The tokens for a planned scheme.
pub fn emit(checked: &Checked, plan: &Plan) -> TokenStream {
    let e = Emitter { plan, checked };
    let rt = quote!(::sph::__private::runtime);
    let name = &checked.name;
    let vis = &checked.vis;
    let attrs = &checked.attrs;
    let params_ty = format_ident!("{}Params", name);
    let acc_ty = format_ident!("__{}Acc", name);
    let name_str = name.to_string();

    let param_fields = checked.params.iter().map(|p| {
        let n = &p.name;
        let unit = p
            .unit
            .map(|u| format!("Unit: `{u}`."))
            .unwrap_or_else(|| "No unit declared.".into());
        let ty = match p.shape {
            Shape::Scalar => quote!(f64),
            Shape::Vector => quote!(#rt::Vector<D>),
        };
        quote!(#[doc = #unit] pub #n: #ty,)
    });
    let acc_fields = plan.sums.iter().enumerate().map(|(k, s)| {
        let f = format_ident!("s{}", k);
        let ty = match s.shape {
            Shape::Scalar => quote!(f64),
            Shape::Vector => quote!(#rt::Vector<D>),
        };
        quote!(#f: #ty,)
    });
    let acc_zero = plan.sums.iter().enumerate().map(|(k, s)| {
        let f = format_ident!("s{}", k);
        let z = e.zero(s.shape);
        quote!(#f: #z,)
    });
    let kernel_kind = match checked.kernel {
        KernelSpec::Gaussian { cutoff } => {
            quote!(#rt::kernel::KernelKind::Gaussian { cutoff: #cutoff })
        }
        KernelSpec::WendlandC2 => quote!(#rt::kernel::KernelKind::WendlandC2),
        KernelSpec::CubicSpline => quote!(#rt::kernel::KernelKind::CubicSpline),
    };
    let g = &plan.graph;
    let eos_nodes = g.reachable(&[plan.eos.0], false);
    let eos_b = e.bindings(&eos_nodes, Env::Eos);
    let eos_out = node_ident(plan.eos.0);
    let deos_nodes = g.reachable(&[plan.eos.1], false);
    let deos_b = e.bindings(&deos_nodes, Env::Eos);
    let deos_out = node_ident(plan.eos.1);
    let nu = match checked
        .params
        .iter()
        .find(|p| p.name == "nu" && p.shape == Shape::Scalar)
    {
        Some(_) => quote!(self.params.nu),
        None => quote!(0.0),
    };
    let plan_text = plan.to_string();
    let pass_fn = e.pass_fn(&acc_ty);
    let fields_fn = e.fields_fn(&acc_ty);
    let doc_plan = format!("The plan `{name_str}` compiled into (also printed by `sph explain`).");

    quote! {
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
        }

        #[doc(hidden)]
        #[derive(Clone, Copy)]
        struct #acc_ty<const D: usize> {
            #(#acc_fields)*
        }

        impl<const D: usize> #acc_ty<D> {
            #[inline(always)]
            fn zero() -> Self {
                Self { #(#acc_zero)* }
            }
        }

        impl<const D: usize> #name<D> {
            #[doc = #doc_plan]
            pub const PLAN: &'static str = #plan_text;
            /// The kernel the scheme names.
            pub const KERNEL: #rt::kernel::KernelKind = #kernel_kind;

            /// The scheme with its kernel at smoothing length `h`.
            pub fn new(h: f64, params: #params_ty<D>) -> Self {
                Self { params, kernel: #rt::kernel::Kernel::new(Self::KERNEL, h, D) }
            }

            /// The scheme with another kernel.
            pub fn with_kernel(kernel: #rt::kernel::Kernel, params: #params_ty<D>) -> Self {
                Self { params, kernel }
            }

            /// `dp/drho` of the equation of state.
            #[allow(unused_variables, unused_parens, clippy::all)]
            pub fn dp_drho(&self, rho: f64) -> f64 {
                #deos_b
                #deos_out
            }

            #pass_fn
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
            fn rates(&self, ctx: &#rt::RateContext<'_, D>, out: &mut #rt::Rates<D>) {
                match ctx.set {
                    #rt::RateSet::All => self.__pass::<true, true>(ctx, out),
                    #rt::RateSet::Density => self.__pass::<true, false>(ctx, out),
                    #rt::RateSet::Momentum => self.__pass::<false, true>(ctx, out),
                }
            }
        }
    }
}
