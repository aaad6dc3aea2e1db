//! What a single check hands the monitor before it becomes a [`super::MonitorReport`]: the
//! bound broken, and the offending particles ranked worst first.

use super::report::Check;
use crate::pair_pass::Execution;
use rayon::prelude::*;
use std::ops::Range;

/// One offending particle (or pair), before positions and terms are attached.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Candidate {
    pub index: usize,
    pub field: &'static str,
    pub value: f64,
    /// For a pair: the other particle's index.
    pub partner: Option<usize>,
}

/// A breach found by one check.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Finding {
    pub check: Check,
    pub field: &'static str,
    pub value: f64,
    pub reason: String,
    /// Worst first, at most the configured number.
    pub candidates: Vec<Candidate>,
    /// How many offended in all.
    pub offending: usize,
}

impl Finding {
    /// The breach `found` describes, if it holds any candidate: ranked by [`worst_first`],
    /// with the worst candidate's field and value, and the reason `reason` gives for it.
    pub(crate) fn ranked(
        check: Check,
        found: Vec<(f64, Candidate)>,
        cap: usize,
        reason: impl FnOnce(&Candidate) -> String,
    ) -> Option<Finding> {
        if found.is_empty() {
            return None;
        }
        let (candidates, offending) = worst_first(found, cap);
        let worst = &candidates[0];
        Some(Finding {
            check,
            field: worst.field,
            value: worst.value,
            reason: reason(worst),
            candidates,
            offending,
        })
    }
}

/// The offenders among `rows`: `offends(i)` for each, kept where it gives one, in row order;
/// over the rayon pool on [`Execution::Parallel`] (the checks' scans were a serial part of a
/// parallel step), on the calling thread otherwise. The same list either way.
pub(crate) fn scan(
    exec: Execution,
    rows: Range<usize>,
    offends: impl Fn(usize) -> Option<(f64, Candidate)> + Sync,
) -> Vec<(f64, Candidate)> {
    match exec {
        Execution::Serial => rows.filter_map(offends).collect(),
        Execution::Parallel => rows.into_par_iter().filter_map(&offends).collect(),
    }
}

/// Sorts `(severity, candidate)` by severity, largest first (NaN counts as the largest; ties
/// by index, so the order does not depend on how the candidates were found), and keeps `cap`
/// (at least one, so a report always names its worst).
pub(crate) fn worst_first(mut found: Vec<(f64, Candidate)>, cap: usize) -> (Vec<Candidate>, usize) {
    let total = found.len();
    let key = |s: f64| if s.is_nan() { f64::INFINITY } else { s };
    found.sort_by(|(a, ca), (b, cb)| {
        key(*b)
            .total_cmp(&key(*a))
            .then(ca.index.cmp(&cb.index))
            .then(ca.partner.cmp(&cb.partner))
    });
    found.truncate(cap.max(1));
    (found.into_iter().map(|(_, c)| c).collect(), total)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(index: usize) -> Candidate {
        Candidate {
            index,
            field: "rho",
            value: 0.0,
            partner: None,
        }
    }

    #[test]
    fn worst_first_ranks_by_severity_then_index_and_caps() {
        let found = vec![(1.0, c(4)), (f64::NAN, c(9)), (3.0, c(2)), (1.0, c(1))];
        let (list, total) = worst_first(found, 3);
        assert_eq!(total, 4);
        let order: Vec<usize> = list.iter().map(|c| c.index).collect();
        assert_eq!(order, vec![9, 2, 1]);
        let (list, total) = worst_first(vec![(1.0, c(4)), (2.0, c(5))], 0);
        assert_eq!((list.len(), list[0].index, total), (1, 5, 2));
    }
}
