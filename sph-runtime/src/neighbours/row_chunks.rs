//! Writing a [`PairList`] row by row in parallel, deterministically, into buffers kept from
//! one update to the next.
//!
//! The rows `0..n` are cut into chunks of [`CHUNK`] rows; each chunk's rows are written, in
//! order, into that chunk's own buffer (in parallel over chunks), and the buffers are then
//! concatenated in chunk order. The list is therefore the same for any thread count. The
//! buffers keep their capacity between updates, so a step's search allocates nothing once
//! the pair count has settled (it did allocate and regrow one buffer per chunk every step).

use super::PairList;
use rayon::prelude::*;

/// Rows per parallel work item.
pub const CHUNK: usize = 512;

/// One chunk's rows: the pair count of each and their columns, end to end.
#[derive(Clone, Debug, Default)]
struct Chunk {
    counts: Vec<u32>,
    cols: Vec<u32>,
}

/// The per-chunk buffers of a neighbour search.
#[derive(Clone, Debug, Default)]
pub struct RowChunks {
    chunks: Vec<Chunk>,
}

impl RowChunks {
    /// Fills `pairs` with rows `0..n`: `row(i, cols)` appends row `i`'s columns (sorted
    /// ascending, without `i`) to `cols`.
    pub fn fill<F>(&mut self, n: usize, pairs: &mut PairList, row: F)
    where
        F: Fn(usize, &mut Vec<u32>) + Sync,
    {
        let n_chunks = n.div_ceil(CHUNK);
        self.chunks.resize_with(n_chunks, Chunk::default);
        self.chunks[..n_chunks]
            .par_iter_mut()
            .enumerate()
            .for_each(|(c, chunk)| {
                // Owned while written: pushes to a local vector compile to tighter code than
                // pushes through `&mut chunk.cols` (measured: 40% more instructions).
                let (mut counts, mut cols) = (
                    std::mem::take(&mut chunk.counts),
                    std::mem::take(&mut chunk.cols),
                );
                counts.clear();
                cols.clear();
                for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
                    let start = cols.len();
                    row(i, &mut cols);
                    counts.push((cols.len() - start) as u32);
                }
                *chunk = Chunk { counts, cols };
            });
        pairs.cols.clear();
        pairs.offsets.clear();
        pairs.offsets.reserve(n + 1);
        pairs.offsets.push(0);
        let mut total = 0u32;
        for chunk in &self.chunks[..n_chunks] {
            pairs.cols.extend_from_slice(&chunk.cols);
            for &k in &chunk.counts {
                total += k;
                pairs.offsets.push(total);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows longer and shorter than before, over more and fewer chunks than the last fill:
    /// the list is what the rows say, whatever the buffers held.
    #[test]
    fn a_fill_gives_the_rows_whatever_the_buffers_held() {
        let mut chunks = RowChunks::default();
        let mut pairs = PairList::default();
        for (n, len) in [(3 * CHUNK + 7, 3), (CHUNK - 1, 5), (2 * CHUNK, 1), (0, 2)] {
            chunks.fill(n, &mut pairs, |i, cols| {
                cols.extend((0..(i % len) as u32).map(|k| k + i as u32 + 1))
            });
            let rows: Vec<Vec<u32>> = (0..n)
                .map(|i| (0..(i % len) as u32).map(|k| k + i as u32 + 1).collect())
                .collect();
            assert_eq!(pairs, PairList::from_rows(&rows), "n = {n}");
        }
    }
}
