//! The order in which `pair name_ij = ...` definitions are checked: each after the
//! definitions it reads, whatever their order in the block, and every cycle (a definition
//! that reads itself, directly or through others) found and named, so that it is reported
//! as recursion rather than as an unknown name.
//!
//! A depth-first search over the "reads" relation: a definition is finished once all it reads
//! are; meeting a definition that is still open closes a cycle, which is the open path from
//! it. The definitions on a cycle are left out of the order (they are reported, and every
//! use of them is silent), and the rest come out in an order their dependencies allow.

use crate::syntax::Expr;

/// The definitions' check order and the cycles among them, as indices into the input.
#[derive(Debug, PartialEq)]
pub struct PairOrder {
    /// Definitions on no cycle, each after those it reads.
    pub order: Vec<usize>,
    /// Each cycle once, starting at its first definition in the block and listed in the
    /// order the definitions read each other (`[a, b]`: `a` reads `b`, `b` reads `a`).
    pub cycles: Vec<Vec<usize>>,
}

/// Orders the definitions `names[k] = exprs[k]`.
pub fn pair_order(names: &[String], exprs: &[&Expr]) -> PairOrder {
    let reads: Vec<Vec<usize>> = exprs
        .iter()
        .map(|e| {
            let mut used = Vec::new();
            e.for_each_name(&mut |id| {
                let s = id.to_string();
                if let Some(k) = names.iter().position(|n| *n == s) {
                    if !used.contains(&k) {
                        used.push(k);
                    }
                }
            });
            used
        })
        .collect();
    #[derive(Clone, Copy, PartialEq)]
    enum State {
        New,
        Open,
        Done,
    }
    let n = names.len();
    let mut state = vec![State::New; n];
    let mut on_cycle = vec![false; n];
    let mut order = Vec::new();
    let mut cycles: Vec<Vec<usize>> = Vec::new();
    for root in 0..n {
        if state[root] != State::New {
            continue;
        }
        // (definition, next dependency to visit); `path` is the open chain.
        let mut stack: Vec<(usize, usize)> = vec![(root, 0)];
        state[root] = State::Open;
        while let Some(&mut (k, ref mut next)) = stack.last_mut() {
            if let Some(&d) = reads[k].get(*next) {
                *next += 1;
                match state[d] {
                    State::New => {
                        state[d] = State::Open;
                        stack.push((d, 0));
                    }
                    State::Open => {
                        let from = stack
                            .iter()
                            .position(|s| s.0 == d)
                            .expect("open is on the stack");
                        let mut cycle: Vec<usize> = stack[from..].iter().map(|s| s.0).collect();
                        // Start at the member written first.
                        let first = (0..cycle.len()).min_by_key(|&i| cycle[i]).unwrap_or(0);
                        cycle.rotate_left(first);
                        for &c in &cycle {
                            on_cycle[c] = true;
                        }
                        if !cycles.contains(&cycle) {
                            cycles.push(cycle);
                        }
                    }
                    State::Done => {}
                }
            } else {
                state[k] = State::Done;
                stack.pop();
                if !on_cycle[k] {
                    order.push(k);
                }
            }
        }
    }
    cycles.sort();
    PairOrder { order, cycles }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(src: &str) -> Expr {
        let e: syn::Expr = syn::parse_str(src).unwrap();
        Expr::from_syn(&e).unwrap()
    }

    fn order_of(defs: &[(&str, &str)]) -> PairOrder {
        let names: Vec<String> = defs.iter().map(|d| d.0.to_string()).collect();
        let exprs: Vec<Expr> = defs.iter().map(|d| parse(d.1)).collect();
        let refs: Vec<&Expr> = exprs.iter().collect();
        pair_order(&names, &refs)
    }

    #[test]
    fn a_definition_comes_after_what_it_reads_whatever_the_block_order() {
        let o = order_of(&[
            ("a_ij", "b_ij * 2"),
            ("b_ij", "c_ij + r_ij"),
            ("c_ij", "W_ij"),
        ]);
        assert_eq!(o.order, vec![2, 1, 0]);
        assert!(o.cycles.is_empty());
    }

    #[test]
    fn a_definition_through_itself_is_a_cycle_of_one() {
        let o = order_of(&[("a_ij", "a_ij + 1"), ("b_ij", "W_ij")]);
        assert_eq!(o.cycles, vec![vec![0]]);
        assert_eq!(o.order, vec![1]);
    }

    #[test]
    fn a_longer_cycle_is_named_from_its_first_definition_and_its_readers_poisoned() {
        // c reads d, d reads b, b reads c; a reads the cycle; e is independent.
        let o = order_of(&[
            ("a_ij", "b_ij"),
            ("b_ij", "dot(dx_ij, dx_ij) * c_ij"),
            ("c_ij", "d_ij"),
            ("d_ij", "pow(b_ij, 2)"),
            ("e_ij", "r2_ij"),
        ]);
        assert_eq!(o.cycles, vec![vec![1, 2, 3]]);
        // `a` is on no cycle but reads one: it is ordered, and its check finds `b` poisoned.
        assert_eq!(o.order, vec![0, 4]);
    }

    #[test]
    fn two_cycles_are_both_found() {
        let o = order_of(&[("a_ij", "b_ij"), ("b_ij", "a_ij"), ("c_ij", "c_ij")]);
        assert_eq!(o.cycles, vec![vec![0, 1], vec![2]]);
        assert!(o.order.is_empty());
    }
}
