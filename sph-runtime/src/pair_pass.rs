//! The pair-pass executor: the one place that decides how the pair list is traversed.
//!
//! A pair pass computes, for each row `i` of a range, `acc_i = fold_j pair(i, j, acc)` over
//! the neighbours `j` of `i` in column order, starting from `init(i)`. Schemes (hand-written and
//! generated) say *what* each pair contributes; this module says *how* rows are visited:
//! serially, or in parallel over fixed chunks of rows with rayon. Because each row is folded
//! by one thread in column order, results are bit-identical for any thread count.
//!
//! [`for_each_row_indexed`] also hands the pass each pair's place in the list, and
//! [`for_each_row_storing`] a value to write per pair (the kernel values a momentum pass keeps
//! for the next density pass, [`crate::kernel_cache`]). Later traversal strategies (symmetric
//! half-pair evaluation, SIMD batches, spatial re-ordering) belong here, behind the same
//! signature.

use crate::neighbours::PairList;
use crate::vector::Vector;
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
    let start = rows.start;
    run_chunks(exec, rows, out, |c, chunk| {
        for (k, slot) in chunk.iter_mut().enumerate() {
            let i = start + c * ROW_CHUNK + k;
            let mut acc = init(i);
            for &j in pairs.row(i) {
                pair(i, j as usize, &mut acc);
            }
            *slot = acc;
        }
    });
}

/// [`for_each_row`] with each pair's place in the list: `pair(i, j, k, acc)` where
/// `pairs.cols[k] == j` (a pass that reads a value stored per pair, such as the kernel values
/// of [`crate::kernel_cache`]).
///
/// ```
/// use sph_runtime::neighbours::PairList;
/// use sph_runtime::pair_pass::{for_each_row_indexed, Execution};
/// let pairs = PairList::from_rows(&[vec![1u32], vec![0, 2], vec![1]]);
/// let per_pair = [10.0, 20.0, 30.0, 40.0];
/// let mut sums = vec![0.0; 3];
/// for_each_row_indexed(Execution::Serial, &pairs, 0..3, &mut sums, |_| 0.0, |_, _, k, s| {
///     *s += per_pair[k]
/// });
/// assert_eq!(sums, [10.0, 50.0, 40.0]);
/// ```
pub fn for_each_row_indexed<A, I, P>(
    exec: Execution,
    pairs: &PairList,
    rows: Range<usize>,
    out: &mut [A],
    init: I,
    pair: P,
) where
    A: Send,
    I: Fn(usize) -> A + Sync,
    P: Fn(usize, usize, usize, &mut A) + Sync,
{
    let start = rows.start;
    run_chunks(exec, rows, out, |c, chunk| {
        for (k, slot) in chunk.iter_mut().enumerate() {
            let i = start + c * ROW_CHUNK + k;
            let first = pairs.offsets[i] as usize;
            let mut acc = init(i);
            for (n, &j) in pairs.row(i).iter().enumerate() {
                pair(i, j as usize, first + n, &mut acc);
            }
            *slot = acc;
        }
    });
}

/// [`for_each_row`] that also writes one value per pair: `pair(i, j, value, acc)` with
/// `value = &mut store[k - pairs.offsets[rows.start]]` for the pair at `k` of the list, so
/// `store` holds the rows' pairs in list order (its length must be their number). The chunks
/// of rows own disjoint ranges of `store`, so it runs in parallel like [`for_each_row`] and
/// writes the same values for any thread count.
///
/// ```
/// use sph_runtime::neighbours::PairList;
/// use sph_runtime::pair_pass::{for_each_row_storing, Execution};
/// let pairs = PairList::from_rows(&[vec![1u32], vec![0, 2], vec![1]]);
/// let (mut count, mut stored) = (vec![0usize; 3], vec![0usize; 4]);
/// for_each_row_storing(Execution::Parallel, &pairs, 0..3, &mut count, &mut stored, |_| 0,
///     |i, j, value, n| {
///         *value = 10 * i + j;
///         *n += 1;
///     });
/// assert_eq!((count, stored), (vec![1, 2, 1], vec![1, 10, 12, 21]));
/// ```
pub fn for_each_row_storing<A, E, I, P>(
    exec: Execution,
    pairs: &PairList,
    rows: Range<usize>,
    out: &mut [A],
    store: &mut [E],
    init: I,
    pair: P,
) where
    A: Send,
    E: Send,
    I: Fn(usize) -> A + Sync,
    P: Fn(usize, usize, &mut E, &mut A) + Sync,
{
    let offset = |i: usize| pairs.offsets[i] as usize;
    assert_eq!(
        store.len(),
        offset(rows.end) - offset(rows.start),
        "the store must hold one value per pair of the rows"
    );
    assert_eq!(
        out.len(),
        rows.len(),
        "output length must match the row range"
    );
    // Each chunk of rows with the range of `store` its pairs own.
    let mut pieces = Vec::with_capacity(rows.len().div_ceil(ROW_CHUNK));
    let mut rest = store;
    for a in rows.clone().step_by(ROW_CHUNK) {
        let b = (a + ROW_CHUNK).min(rows.end);
        let (piece, tail) = rest.split_at_mut(offset(b) - offset(a));
        pieces.push((a, piece));
        rest = tail;
    }
    let fold = |(a, piece): (usize, &mut [E]), chunk: &mut [A]| {
        let mut at = 0;
        for (k, slot) in chunk.iter_mut().enumerate() {
            let i = a + k;
            let row = pairs.row(i);
            let mut acc = init(i);
            for (&j, value) in row.iter().zip(&mut piece[at..at + row.len()]) {
                pair(i, j as usize, value, &mut acc);
            }
            at += row.len();
            *slot = acc;
        }
    };
    match exec {
        Execution::Serial => pieces
            .into_iter()
            .zip(out.chunks_mut(ROW_CHUNK))
            .for_each(|(piece, chunk)| fold(piece, chunk)),
        Execution::Parallel => pieces
            .into_par_iter()
            .zip(out.par_chunks_mut(ROW_CHUNK))
            .for_each(|(piece, chunk)| fold(piece, chunk)),
    }
}

/// A neighbour `j` of a row `i`, with the pair's geometry and the kernel at it.
#[derive(Clone, Copy, Debug)]
pub struct Neighbour<const D: usize> {
    pub j: usize,
    /// `dx_ij = x_j - x_i`, across a periodic boundary where the box has one.
    pub dx: Vector<D>,
    /// `r^2 = |dx_ij|^2`.
    pub r2: f64,
    /// `W(r)` and `F(r) = -(1/r) dW/dr`.
    pub w: f64,
    pub f: f64,
}

/// [`for_each_row`] for a pass that reads the kernel at each pair: the row's `dx_ij` and
/// `r^2` are gathered first, the kernel is evaluated over the whole row in one call
/// ([`crate::kernel::Kernel::w_f_row`]), and then `pair(i, &neighbour, acc)` folds the row in
/// column order. The kernel's values are the same bits as one call per pair; what changes is
/// that the fold loop holds no call, so its sums stay in registers. It pays only for a pass
/// that reads the kernel at every pair and holds many sums: the shifting pass (surface-aware
/// shifting 80-84% -> 74-76% above the unshifted step, `cargo bench --bench shifting`). A
/// light pass is faster with a call per pair (the free-surface detection, by about 4%), and
/// so is a pass that skips most of its pairs: Adami's wall rows, whose wall neighbours do not
/// contribute, took 10% of a dam-break step batched against 3.2% per pair (`sph bench`).
///
/// ```
/// use sph_runtime::kernel::{Kernel, KernelChoice, KernelDef};
/// use sph_runtime::neighbours::PairList;
/// use sph_runtime::pair_pass::{for_each_row_with_kernel, Execution, Neighbourhood};
/// use sph_runtime::{Domain, Vector2};
///
/// /// The kernel sums `sum_j W_ij` of two particles half a smoothing length apart.
/// fn kernel_sums(def: &'static KernelDef) -> Vec<f64> {
///     let x = [Vector2::new(0.0, 0.0), Vector2::new(0.5, 0.0)];
///     let pairs = PairList::from_rows(&[vec![1u32], vec![0]]);
///     let domain = Domain::new(Vector2::new(-1.0, -1.0), Vector2::new(2.0, 1.0));
///     let kernel = Kernel::new(KernelChoice::of(def), 1.0, 2);
///     let around = Neighbourhood { pairs: &pairs, domain: &domain, kernel: &kernel,
///                                  exec: Execution::Serial };
///     let mut sums = vec![0.0; 2];
///     for_each_row_with_kernel(&around, &x, 0..2, &mut sums, |_| 0.0, |_, n, s| *s += n.w);
///     sums
/// }
/// ```
pub fn for_each_row_with_kernel<const D: usize, A, I, P>(
    around: &Neighbourhood<'_, D>,
    x: &[Vector<D>],
    rows: Range<usize>,
    out: &mut [A],
    init: I,
    pair: P,
) where
    A: Send,
    I: Fn(usize) -> A + Sync,
    P: Fn(usize, &Neighbour<D>, &mut A) + Sync,
{
    let start = rows.start;
    let Neighbourhood {
        pairs,
        domain,
        kernel,
        exec,
    } = *around;
    run_chunks(exec, rows, out, |c, chunk| {
        // One set of row buffers per work item, grown to its longest row.
        let (mut dx, mut r2, mut w, mut f) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for (k, slot) in chunk.iter_mut().enumerate() {
            let i = start + c * ROW_CHUNK + k;
            let row = pairs.row(i);
            dx.clear();
            r2.clear();
            for &j in row {
                let d = domain.delta(&x[i], &x[j as usize]);
                r2.push(d.norm_squared());
                dx.push(d);
            }
            w.resize(row.len(), 0.0);
            f.resize(row.len(), 0.0);
            kernel.w_f_row(&r2, &mut w, &mut f);
            let mut acc = init(i);
            for (n, &j) in row.iter().enumerate() {
                let neighbour = Neighbour {
                    j: j as usize,
                    dx: dx[n],
                    r2: r2[n],
                    w: w[n],
                    f: f[n],
                };
                pair(i, &neighbour, &mut acc);
            }
            *slot = acc;
        }
    });
}

/// Runs `fold_chunk(c, chunk)` over the chunks of `ROW_CHUNK` rows of `out` (chunk `c` holds
/// rows `rows.start + c * ROW_CHUNK ..`), serially or on the rayon pool.
fn run_chunks<A, C>(exec: Execution, rows: Range<usize>, out: &mut [A], fold_chunk: C)
where
    A: Send,
    C: Fn(usize, &mut [A]) + Sync,
{
    assert_eq!(
        out.len(),
        rows.len(),
        "output length must match the row range"
    );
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

/// Applies `f(k, &mut items[k])` to every item, each one a work item of its own: for work
/// already cut into chunks (the neighbour search's rows, [`crate::neighbours`]).
pub fn for_each_item<T, F>(exec: Execution, items: &mut [T], f: F)
where
    T: Send,
    F: Fn(usize, &mut T) + Sync,
{
    match exec {
        Execution::Serial => items.iter_mut().enumerate().for_each(|(k, t)| f(k, t)),
        Execution::Parallel => items.par_iter_mut().enumerate().for_each(|(k, t)| f(k, t)),
    }
}

/// True when `pred(a_i, b_i)` holds for some `i` of two per-particle columns (zipped to the
/// shorter).
pub fn any_zipped<T, U, P>(exec: Execution, a: &[T], b: &[U], pred: P) -> bool
where
    T: Sync,
    U: Sync,
    P: Fn(&T, &U) -> bool + Sync,
{
    match exec {
        Execution::Serial => a.iter().zip(b).any(|(x, y)| pred(x, y)),
        Execution::Parallel => a.par_iter().zip(b).any(|(x, y)| pred(x, y)),
    }
}
