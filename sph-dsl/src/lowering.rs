//! Stage 3, graph: the checked scheme lowered into one hash-consed DAG ([`crate::graph`]).
//!
//! Every expression the later stages compute becomes a root of one [`Graph`], so a subterm
//! written twice (in two effects, or in a rate and an equation) is one node, computed once:
//!
//! - the equation of state `p = f(rho)` and its symbolic derivative `dp/drho` (the sound
//!   speed and `density(p)` come from it); for a scheme that evolves `p` by `d(p)/dt`, the
//!   acoustic relation `c0^2 (rho - rho0)` in its place (initial and wall states);
//! - the equations of fields with sums (density by summation, auxiliary fields);
//! - the time-step limits the block declares (`limit viscous: ...`);
//! - every rate term, tagged with its effect, and the `after_step` updates as the "rate" of
//!   `x`.
//!
//! Lowering raises no errors: everything it relies on (the equation of state reads only
//! `rho` and parameters and can be differentiated, an evolved pressure has `c0` and `rho0`,
//! a momentum equation exists) is checked before, in [`crate::check`].

use crate::builtins::{Locality, Shape, Storage};
use crate::check::{Checked, LimitKind};
use crate::graph::{Graph, Info, Node, NodeId};
use crate::syntax::BinOp;
use std::fmt;

/// One term of a rate, tagged with its effect.
#[derive(Clone, Debug)]
pub struct Term {
    pub effect: Option<String>,
    pub expr: NodeId,
}

/// The terms of one rate `d(field)/dt`, in order (field [`Storage::X`]: the `after_step`
/// updates).
#[derive(Clone, Debug)]
pub struct LoweredRate {
    pub field: Storage,
    pub terms: Vec<Term>,
}

/// The scheme as one graph, and the roots the plan reads.
#[derive(Clone)]
pub struct Lowered {
    pub graph: Graph,
    pub param_names: Vec<String>,
    /// `p(rho)` and `dp/drho` (see the module docs).
    pub eos: (NodeId, NodeId),
    /// True when `p` has a rate `d(p)/dt` instead of an equation of state.
    pub evolves_p: bool,
    /// The block's `limit viscous: ...`: the kinematic viscosity, and the parameters one
    /// active effect must read for the limit to be in force.
    pub viscous_limit: Option<(NodeId, Vec<String>)>,
    /// Fields defined by equations (other than the equation of state): `(field, value)`.
    pub fields: Vec<(Storage, NodeId)>,
    pub rates: Vec<LoweredRate>,
}

/// Lowers a checked scheme.
pub fn lower(checked: &Checked) -> Lowered {
    let mut g = Graph::default();
    let pairs = &checked.pairs;
    let param_names: Vec<String> = checked.params.iter().map(|p| p.name.to_string()).collect();
    let evolves_p = crate::check::evolves_pressure(&checked.rates);
    let fields = checked
        .equations
        .iter()
        .filter(|e| e.target != Storage::P)
        .map(|e| (e.target, g.lower(&e.expr, pairs)))
        .collect();
    let eos = match checked.equations.iter().find(|e| e.target == Storage::P) {
        Some(eq) => {
            let eos = g.lower(&eq.expr, pairs);
            let deos = g
                .derivative_rho(eos)
                .expect("the check differentiates the equation of state");
            (eos, deos)
        }
        None => acoustic_relation(&mut g, checked),
    };
    let viscous_limit = checked
        .limits
        .iter()
        .find(|l| l.kind == LimitKind::Viscous)
        .map(|l| (g.lower(&l.expr, pairs), l.params.clone()));
    let mut rates: Vec<LoweredRate> = Vec::new();
    for r in checked.rates.iter().chain(&checked.after_step) {
        let term = Term {
            effect: r.effect.clone(),
            expr: g.lower(&r.expr, pairs),
        };
        match rates.iter_mut().find(|p| p.field == r.field) {
            Some(p) => p.terms.push(term),
            None => rates.push(LoweredRate {
                field: r.field,
                terms: vec![term],
            }),
        }
    }
    Lowered {
        graph: g,
        param_names,
        eos,
        evolves_p,
        viscous_limit,
        fields,
        rates,
    }
}

/// `c0^2 (rho - rho0)` and its derivative `c0^2`, for a scheme that evolves `p` (the check
/// made sure the scalar parameters `c0` and `rho0` exist).
fn acoustic_relation(g: &mut Graph, checked: &Checked) -> (NodeId, NodeId) {
    let param = |name: &str| {
        checked
            .params
            .iter()
            .position(|p| p.name == name && p.shape == Shape::Scalar)
            .expect("the check requires `c0` and `rho0` for an evolved pressure")
    };
    let constant = Info {
        shape: Shape::Scalar,
        loc: Locality::Const,
    };
    let c0 = g.leaf(Node::Param(param("c0")), constant);
    let rho0 = g.leaf(Node::Param(param("rho0")), constant);
    let rho = g.leaf(
        Node::Field(Storage::Rho, Locality::I),
        Info {
            shape: Shape::Scalar,
            loc: Locality::I,
        },
    );
    let c2 = g.bin(BinOp::Mul, c0, c0);
    let excess = g.bin(BinOp::Sub, rho, rho0);
    (g.bin(BinOp::Mul, c2, excess), c2)
}

impl fmt::Display for Lowered {
    /// Each root with the nodes it reaches, in node order (shared nodes appear under every
    /// root that reads them, with the same number).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let g = &self.graph;
        let nodes = |f: &mut fmt::Formatter<'_>, roots: &[NodeId]| {
            g.write_nodes(f, roots, &self.param_names)
        };
        writeln!(f, "graph: {} nodes", g.len())?;
        let what = if self.evolves_p {
            "acoustic relation (p evolved by d(p)/dt)"
        } else {
            "equation of state"
        };
        writeln!(
            f,
            "{what}: p = %{}, dp/drho = %{}",
            self.eos.0 .0, self.eos.1 .0
        )?;
        nodes(f, &[self.eos.0, self.eos.1])?;
        for (field, id) in &self.fields {
            writeln!(f, "{} = %{}", field.name(), id.0)?;
            nodes(f, &[*id])?;
        }
        if let Some((nu, _)) = &self.viscous_limit {
            writeln!(f, "limit viscous = %{}", nu.0)?;
            nodes(f, &[*nu])?;
        }
        for r in &self.rates {
            for t in &r.terms {
                let effect = t.effect.as_deref().unwrap_or("-");
                let op = if r.field == Storage::X {
                    "after_step x +=".to_string()
                } else {
                    format!("d({})/dt +=", r.field.name())
                };
                writeln!(f, "[{effect}] {op} %{}", t.expr.0)?;
                nodes(f, &[t.expr])?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::graph::Node;
    use quote::quote;

    /// The block lowered, before any pass.
    fn lowered(tokens: proc_macro2::TokenStream) -> super::Lowered {
        let c = crate::compile(tokens).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
        super::lower(&c.checked)
    }

    #[test]
    fn a_subterm_written_in_two_effects_is_one_node() {
        let l = lowered(quote! {
            pub scheme Twice {
                kernel: wendland_c2;
                param c0: m/s, rho0: kg/m^3, delta: 1;
                field rho: kg/m^3, p: Pa, u: vec m/s;
                p = c0 * c0 * (rho - rho0);
                effect a: d(rho)/dt += delta * c0 * rho0 / h * sum_j(dot(dx_ij, gradW_ij) * V_j);
                effect b: d(rho)/dt += delta * c0 * rho0 / h * sum_j(dot(dx_ij, gradW_ij) * V_j * 2);
                effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
                d(x)/dt = u;
            }
        });
        let g = &l.graph;
        let dots = (0..g.len())
            .filter(|&k| {
                matches!(
                    g.node(crate::graph::NodeId(k as u32)),
                    Node::Call(crate::builtins::Func::Dot, _)
                )
            })
            .count();
        assert_eq!(dots, 1);
        // Both effects' terms are roots of `d(rho)/dt`, and share the factor `delta c0 rho0 / h`.
        let rho = &l.rates[0];
        assert_eq!(rho.terms.len(), 2);
        let a = g.reachable(&[rho.terms[0].expr], false);
        let b = g.reachable(&[rho.terms[1].expr], false);
        assert!(a.iter().filter(|n| b.contains(n)).count() >= 8);
    }

    #[test]
    fn an_evolved_pressure_gets_the_acoustic_relation_and_its_derivative() {
        let l = lowered(quote! {
            pub scheme Evolved {
                kernel: wendland_c2;
                param c0: m/s, rho0: kg/m^3;
                field rho: kg/m^3, p: Pa, u: vec m/s;
                d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
                d(p)/dt += rho_i * c0 * c0 * sum_j(dot(u_i - u_j, gradW_ij) * V_j);
                d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
                d(x)/dt = u;
            }
        });
        assert!(l.evolves_p);
        let describe = |id| l.graph.describe(id, &l.param_names);
        let (p, dp) = l.eos;
        // dp/drho = c0 * c0, one `c0` node read twice.
        let c0 = l.graph.reachable(&[dp], false)[0];
        assert_eq!(describe(c0), "c0");
        assert_eq!(describe(dp), format!("%{0} * %{0}", c0.0));
        assert!(l
            .graph
            .reachable(&[p], false)
            .iter()
            .any(|&n| describe(n) == "rho0"));
        assert_eq!(
            l.rates.iter().map(|r| r.field.name()).collect::<Vec<_>>(),
            ["rho", "p", "u"]
        );
    }
}
