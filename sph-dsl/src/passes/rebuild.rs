//! Rebuilding a lowered graph node by node, with a rule that may replace any node: what a
//! pass over the hash-consed graph is made of (nodes are immutable once interned, so a pass
//! builds a new graph and remaps the roots).

use crate::graph::{Graph, Info, Node, NodeId};
use crate::lowering::Lowered;

/// Rebuilds `lowered.graph` from its roots: every reachable node in topological order, its
/// children replaced by their rebuilt ids, then given to `rule`, which returns the node's
/// replacement (built with the graph's folding constructors, so it folds and shares like any
/// node) or `None` to keep it as it was. Nodes no root reaches are dropped.
pub fn rebuild(
    lowered: &mut Lowered,
    mut rule: impl FnMut(&mut Graph, &Node, Info) -> Option<NodeId>,
) {
    let old = &lowered.graph;
    let roots = roots(lowered);
    let mut map: Vec<Option<NodeId>> = vec![None; old.len()];
    let mut g = Graph::default();
    for id in old.reachable(&roots, false) {
        let m = |k: &NodeId| map[k.0 as usize].expect("children come first");
        let node = match old.node(id) {
            Node::Neg(a) => Node::Neg(m(a)),
            Node::Bin(op, a, b) => Node::Bin(*op, m(a), m(b)),
            Node::Call(f, args) => Node::Call(*f, args.iter().map(m).collect()),
            Node::Pow(a, n) => Node::Pow(m(a), *n),
            Node::Sum(a) => Node::Sum(m(a)),
            leaf => leaf.clone(),
        };
        let info = old.info(id);
        let new = match rule(&mut g, &node, info) {
            Some(n) => n,
            None => construct(&mut g, node, info),
        };
        map[id.0 as usize] = Some(new);
    }
    let m = |k: NodeId| map[k.0 as usize].expect("a root");
    lowered.eos = (m(lowered.eos.0), m(lowered.eos.1));
    for f in &mut lowered.fields {
        f.1 = m(f.1);
    }
    if let Some(l) = &mut lowered.viscous_limit {
        l.0 = m(l.0);
    }
    for r in &mut lowered.rates {
        for t in &mut r.terms {
            t.expr = m(t.expr);
        }
    }
    lowered.graph = g;
}

/// Every root of `lowered`.
fn roots(lowered: &Lowered) -> Vec<NodeId> {
    let mut roots = vec![lowered.eos.0, lowered.eos.1];
    roots.extend(lowered.fields.iter().map(|f| f.1));
    roots.extend(lowered.viscous_limit.iter().map(|l| l.0));
    roots.extend(
        lowered
            .rates
            .iter()
            .flat_map(|r| r.terms.iter().map(|t| t.expr)),
    );
    roots
}

/// `node` (its children already in `g`) as it was: folded where a rule made an operand a
/// literal, otherwise in its operands' order, so that a rebuild without rewrites computes
/// every value with the same operations in the same order (a sum is not re-factored).
fn construct(g: &mut Graph, node: Node, info: Info) -> NodeId {
    match node {
        Node::Num(b) => g.lit(f64::from_bits(b)),
        Node::Neg(a) => g.neg(a),
        Node::Bin(op, a, b) if g.num(a).is_some() || g.num(b).is_some() => g.bin(op, a, b),
        Node::Call(f, args) => g.call(f, args, info.shape),
        Node::Pow(a, n) => g.pow(a, n),
        other => g.as_is(other, info),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn rebuilding_without_a_rule_keeps_every_root_and_drops_unreached_nodes() {
        let c = crate::compile(quote! {
            pub scheme Plain {
                kernel: wendland_c2;
                param c0: m/s, rho0: kg/m^3;
                field rho: kg/m^3, p: Pa, u: vec m/s;
                p = c0 * c0 * (rho - rho0);
                d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
                d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
                d(x)/dt = u;
            }
        })
        .unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
        let mut l = c.graph.clone();
        let reached = l.graph.reachable(&roots(&l), false).len();
        let before: Vec<String> = roots(&l).iter().map(|&r| inline(&l, r)).collect();
        rebuild(&mut l, |_, _, _| None);
        let after: Vec<String> = roots(&l).iter().map(|&r| inline(&l, r)).collect();
        assert_eq!(before, after);
        assert_eq!(l.graph.len(), reached);
        assert!(reached <= c.graph.graph.len());
    }

    /// The expression of `id` with every child written out.
    pub(crate) fn inline(l: &Lowered, id: NodeId) -> String {
        let g = &l.graph;
        let mut text = g.describe(id, &l.param_names);
        // Larger ids first, so that `%12` is not read as `%1` followed by `2`.
        let mut children = g.children(id);
        children.sort_unstable_by(|a, b| b.cmp(a));
        for c in children {
            text = text.replace(&format!("%{}", c.0), &format!("({})", inline(l, c)));
        }
        text
    }
}
