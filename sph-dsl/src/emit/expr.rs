//! Node expressions: how a graph node reads a particle field (`p.rho[i]`, an auxiliary
//! column), combines its children, and is bound to a `let`.

use super::{node_ident, Emitter, Env};
use crate::builtins::{AuxName, Func, Global, Locality, PairTerm, Shape, Storage};
use crate::graph::{Node, NodeId};
use crate::syntax::BinOp;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

impl Emitter<'_> {
    pub(super) fn field(&self, s: Storage, loc: Locality, env: Env) -> TokenStream {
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
            // In a pair loop, from the volumes the loop computed before it (`pair_loop`).
            Storage::V if env == Env::Pair => quote!(__vol(#idx)),
            Storage::V => quote!((p.m[#idx] / p.rho[#idx])),
            Storage::Ug => quote!(p.ug[#idx]),
            Storage::Fluid => quote!((if #idx < nf { 1.0f64 } else { 0.0f64 })),
            // The runtime's detection, handed to `after_step` (the only place the check
            // lets them be read).
            Storage::Surface => quote!(ctx.surface.code(#idx)),
            Storage::SurfaceNormal => quote!(ctx.surface.normal(#idx)),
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
    pub(super) fn aux_shape(&self, name: AuxName) -> Shape {
        self.checked
            .fields
            .iter()
            .find(|f| matches!(f.storage, Storage::Aux(n) if n == name))
            .map(|f| f.shape)
            .unwrap_or(Shape::Scalar)
    }

    /// The first auxiliary column of field `name`: scalars take one column, vectors `D`, in
    /// declaration order.
    pub(super) fn aux_column(&self, name: AuxName) -> TokenStream {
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
    pub(super) fn aux_columns(&self) -> TokenStream {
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
    pub(super) fn expr(&self, id: NodeId, env: Env) -> TokenStream {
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
                // The runtime's, over every rank of a distributed run.
                Global::UMax => quote!(ctx.max_speed),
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
    pub(super) fn bindings(&self, nodes: &[NodeId], env: Env) -> TokenStream {
        nodes
            .iter()
            .map(|&n| {
                let name = node_ident(n);
                let e = self.expr(n, env);
                quote!(let #name = #e;)
            })
            .collect()
    }

    pub(super) fn zero(&self, shape: Shape) -> TokenStream {
        match shape {
            Shape::Scalar => quote!(0.0f64),
            Shape::Vector => quote!(::sph::__private::runtime::Vector::<D>::zeros()),
            Shape::Matrix => quote!(::sph::__private::runtime::linalg::Matrix::<D>::zeros()),
        }
    }
}
