//! Strength reduction: dot products rewritten into cheaper forms of the same value.
//!
//! - a scalar factor comes out of a dot product, `dot(a, b s) = s dot(a, b)`: `D`
//!   multiplications become one (and the vector `b s` is not formed at all where nothing
//!   else reads it);
//! - `dot(dx_ij, dx_ij) = r2_ij`, which the pair list already holds.
//!
//! Together `dot(dx_ij, gradW_ij) = dot(dx, dx F)` becomes `F r2` (one multiplication for
//! `3D - 1` flops), and `dot(u_j - u_i, gradW_ij)` becomes `F dot(u_j - u_i, dx)`. The
//! values agree to rounding.

use super::rebuild;
use crate::builtins::{Func, PairTerm, Shape};
use crate::graph::{Graph, Node, NodeId};
use crate::lowering::Lowered;
use crate::syntax::BinOp;

pub fn run(lowered: &mut Lowered) {
    rebuild(lowered, |g, node, _| match node {
        Node::Call(Func::Dot, args) => Some(dot(g, args[0], args[1])),
        _ => None,
    });
}

/// `dot(a, b)`, reduced.
fn dot(g: &mut Graph, a: NodeId, b: NodeId) -> NodeId {
    if let Some((v, s)) = scaled(g, a) {
        let d = dot(g, v, b);
        return g.bin(BinOp::Mul, d, s);
    }
    if let Some((v, s)) = scaled(g, b) {
        let d = dot(g, a, v);
        return g.bin(BinOp::Mul, d, s);
    }
    let dx = |g: &Graph, n: NodeId| matches!(g.node(n), Node::Pair(PairTerm::Dx));
    if a == b && dx(g, a) {
        return g.pair(PairTerm::R2);
    }
    g.call(Func::Dot, vec![a, b], Shape::Scalar)
}

/// `v * s` with `v` a vector and `s` a scalar: `(v, s)`.
fn scaled(g: &Graph, n: NodeId) -> Option<(NodeId, NodeId)> {
    let Node::Bin(BinOp::Mul, x, y) = *g.node(n) else {
        return None;
    };
    match (g.info(x).shape, g.info(y).shape) {
        (Shape::Vector, Shape::Scalar) => Some((x, y)),
        (Shape::Scalar, Shape::Vector) => Some((y, x)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use crate::passes::rebuild::tests::inline;
    use quote::quote;

    fn rate_terms(tokens: proc_macro2::TokenStream) -> Vec<String> {
        let c = crate::compile(tokens).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
        let l = &c.graph;
        l.rates
            .iter()
            .flat_map(|r| r.terms.iter().map(|t| inline(l, t.expr)))
            .collect()
    }

    #[test]
    fn dot_of_dx_and_grad_w_is_f_times_r2() {
        let terms = rate_terms(quote! {
            pub scheme Diffusive {
                kernel: wendland_c2;
                param c0: m/s, rho0: kg/m^3;
                field rho: kg/m^3, p: Pa, u: vec m/s;
                p = c0 * c0 * (rho - rho0);
                d(rho)/dt += c0 * sum_j((rho_j - rho_i) * dot(dx_ij, gradW_ij) * V_j) / h;
                d(u)/dt += c0 * sum_j(dot(u_j - u_i, gradW_ij) * dx_ij * V_j) / h;
                d(x)/dt = u;
            }
        });
        assert!(!terms[0].contains("dot"), "{}", terms[0]);
        assert!(
            terms[0].contains("r2_ij") && terms[0].contains("F_ij"),
            "{}",
            terms[0]
        );
        // F comes out of the velocity's dot product, which is left with dx.
        assert!(
            terms[1].contains("dot(((u_j) - (u_i)), (dx_ij))"),
            "{}",
            terms[1]
        );
    }
}
