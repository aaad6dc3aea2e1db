//! The pair-pass executor: the one place that decides how the pair list is traversed.
//!
//! A pair pass computes, for each row `i` of a range, `acc_i = fold_j pair(i, j, acc)` over
//! the neighbours `j` of `i` in column order, starting from `init(i)`. Schemes (hand-written and
//! generated) say *what* each pair contributes; this module says *how* rows are visited:
//! serially, or in parallel over fixed chunks of rows with rayon. Because each row is folded
//! by one thread in column order, results are bit-identical for any thread count.
//!
//! Later traversal strategies (symmetric half-pair evaluation, SIMD batches, spatial
//! re-ordering) belong here, behind the same signature.

use crate::neighbours::PairList;
use rayon::prelude::*;
use std::ops::Range;

/// How a pair pass runs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Execution {
    /// One thread.
    Serial,
    /// Rows split into fixed chunks run on the rayon pool.
    #[default]
    Parallel,
}

/// What a runtime pair pass sums over: the pair list, the box it wraps in, the kernel and how
/// the rows run (the free-surface detection and the shifting passes take one).
#[derive(Clone, Copy)]
pub struct Neighbourhood<'a, const D: usize> {
    pub pairs: &'a crate::neighbours::PairList,
    pub domain: &'a crate::domain::Domain<D>,
    pub kernel: &'a crate::kernel::Kernel,
    pub exec: Execution,
}

/// Rows per parallel work item; fixed so the split never depends on the thread count.
const ROW_CHUNK: usize = 256;

/// Folds every row `i` in `rows` over its neighbours and writes the result to
/// `out[i - rows.start]`.
///
/// ```
/// use sph_runtime::neighbours::PairList;
/// use sph_runtime::pair_pass::{for_each_row, Execution};
/// // three particles, 0-1 and 1-2 are neighbours
/// let pairs = PairList::from_rows(&[vec![1u32], vec![0, 2], vec![1]]);
/// let mut count = vec![0usize; 3];
/// for_each_row(Execution::Parallel, &pairs, 0..3, &mut count, |_| 0, |_, _, n| *n += 1);
/// assert_eq!(count, [1, 2, 1]);
/// ```
pub fn for_each_row<A, I, P>(
    exec: Execution,
    pairs: &PairList,
    rows: Range<usize>,
    out: &mut [A],
    init: I,
    pair: P,
) where
    A: Send,
    I: Fn(usize) -> A + Sync,
    P: Fn(usize, usize, &mut A) + Sync,
{
    assert_eq!(
        out.len(),
        rows.len(),
        "output length must match the row range"
    );
    let start = rows.start;
    let fold_chunk = |c: usize, chunk: &mut [A]| {
        for (k, slot) in chunk.iter_mut().enumerate() {
            let i = start + c * ROW_CHUNK + k;
            let mut acc = init(i);
            for &j in pairs.row(i) {
                pair(i, j as usize, &mut acc);
            }
            *slot = acc;
        }
    };
    match exec {
        Execution::Serial => out
            .chunks_mut(ROW_CHUNK)
            .enumerate()
            .for_each(|(c, ch)| fold_chunk(c, ch)),
        Execution::Parallel => out
            .par_chunks_mut(ROW_CHUNK)
            .enumerate()
            .for_each(|(c, ch)| fold_chunk(c, ch)),
    }
}

/// Applies `f(i, &mut out[i - rows.start])` to every particle of `rows` (a particle pass).
pub fn for_each_particle<A, F>(exec: Execution, rows: Range<usize>, out: &mut [A], f: F)
where
    A: Send,
    F: Fn(usize, &mut A) + Sync,
{
    assert_eq!(
        out.len(),
        rows.len(),
        "output length must match the row range"
    );
    let start = rows.start;
    match exec {
        Execution::Serial => out
            .iter_mut()
            .enumerate()
            .for_each(|(k, a)| f(start + k, a)),
        Execution::Parallel => out
            .par_iter_mut()
            .enumerate()
            .with_min_len(ROW_CHUNK)
            .for_each(|(k, a)| f(start + k, a)),
    }
}
