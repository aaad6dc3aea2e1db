//! The sums and pair passes of a set of rates: every `sum_j` of `d(rho)/dt` in the density
//! pass, of `d(u)/dt` in the momentum pass, of the field equations in a pass of their own
//! before them, of the `after_step` updates in the after-step pass.

use super::{Access, PairPass, PassKind, PlannedRate, SumSlot};
use crate::builtins::Storage;
use crate::graph::{Graph, Node, NodeId};

/// Sums and pair passes for `rates` (and the field equations).
pub(super) fn schedule(
    g: &Graph,
    fields: &[(Storage, NodeId)],
    rates: &[PlannedRate],
) -> (Vec<SumSlot>, Vec<PairPass>) {
    let mut sums: Vec<SumSlot> = Vec::new();
    let mut passes = Vec::new();
    let mut roots: Vec<(PassKind, Vec<NodeId>)> = fields
        .iter()
        .map(|&(f, e)| (PassKind::Field(f), vec![e]))
        .collect();
    // The scalar rates (density, and an evolved pressure) share the density pass.
    for (kind, fields) in [
        (PassKind::Density, &[Storage::Rho, Storage::P][..]),
        (PassKind::Momentum, &[Storage::U][..]),
        (PassKind::AfterStep, &[Storage::X][..]),
    ] {
        let terms: Vec<NodeId> = rates
            .iter()
            .filter(|r| fields.contains(&r.field))
            .flat_map(|r| r.terms.iter().map(|t| t.expr))
            .collect();
        if !terms.is_empty() {
            roots.push((kind, terms));
        }
    }
    for (kind, roots) in roots {
        let mut slots = Vec::new();
        for n in g.reachable(&roots, true) {
            if let Node::Sum(body) = *g.node(n) {
                let k = match sums.iter().position(|s| s.node == n) {
                    Some(k) => k,
                    None => {
                        sums.push(SumSlot {
                            node: n,
                            body,
                            shape: g.info(n).shape,
                            access: Access::Accumulate,
                        });
                        sums.len() - 1
                    }
                };
                slots.push(k);
            }
        }
        if slots.is_empty() {
            continue;
        }
        let bodies: Vec<NodeId> = slots.iter().map(|&k| sums[k].body).collect();
        let pair_nodes = g.reachable(&bodies, false);
        let mut pair_terms = Vec::new();
        let mut gathers = Vec::new();
        for &n in &pair_nodes {
            match *g.node(n) {
                Node::Pair(t) => pair_terms.push(t),
                Node::Field(s, l) => gathers.push((s, l)),
                _ => {}
            }
        }
        passes.push(PairPass {
            kind,
            sums: slots,
            pair_nodes,
            pair_terms,
            gathers,
        });
    }
    (sums, passes)
}
