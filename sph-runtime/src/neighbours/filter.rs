//! Appending the candidates that pass a test, without a branch per candidate.
//!
//! Every search ends in the same loop: for each candidate `j` of a row, keep it when
//! `|x_j - x_i| < R`. Written as `if inside { push }`, the branch is perfectly predicted on
//! the initial lattice, where the candidates of every row lie at the same distances, and a
//! coin toss once the particles are disordered (a dam break after its collapse): the Verlet
//! list's filter of 64 000 candidates took 0.17 ms a step on the lattice and 0.40-0.45 ms
//! late in the run, with the same candidates and pairs. A compaction that advances the end
//! by the test's result has no branch, but then each store waits for the previous test (0.51
//! ms throughout). So [`push_within`] tests a block of candidates first, each test
//! independent of the others, and then compacts the block, whose only chain is the sum of
//! the results.

/// Candidates tested per block.
const BLOCK: usize = 64;

/// Appends to `cols`, in order, the candidates `j` for which `inside(j)` holds.
///
/// ```text
/// cols += [j for j in candidates if inside(j)]
/// ```
#[inline]
pub(crate) fn push_within(cols: &mut Vec<u32>, candidates: &[u32], inside: impl Fn(u32) -> bool) {
    for block in candidates.chunks(BLOCK) {
        let mut keep = [false; BLOCK];
        for (k, &j) in keep.iter_mut().zip(block) {
            *k = inside(j);
        }
        let start = cols.len();
        cols.extend_from_slice(block);
        let mut end = start;
        for (&k, &j) in keep.iter().zip(block) {
            cols[end] = j;
            end += usize::from(k);
        }
        cols.truncate(end);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows shorter and longer than a block, appended after what `cols` holds: the kept
    /// candidates in their order, nothing else.
    #[test]
    fn keeps_exactly_the_candidates_that_pass_in_order() {
        for n in [0usize, 1, 63, 64, 65, 200] {
            let candidates: Vec<u32> = (0..n as u32).map(|k| (k * 7919) % 1009).collect();
            let inside = |j: u32| j % 3 == 1 || j % 3 == 2;
            let mut cols = vec![5u32, 6];
            push_within(&mut cols, &candidates, inside);
            let mut expect = vec![5u32, 6];
            expect.extend(candidates.iter().copied().filter(|&j| inside(j)));
            assert_eq!(cols, expect, "n = {n}");
        }
    }
}
