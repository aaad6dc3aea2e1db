//! Writing a [`PairList`] row by row in parallel, deterministically, into buffers kept from
//! one update to the next.
//!
//! The rows `0..n` are cut into chunks of [`CHUNK`] rows; each chunk's rows are written, in
//! order, into that chunk's own buffer, over the chunks in parallel, and the buffers are
//! then concatenated in chunk order. [`Execution::Serial`] writes the rows in order straight
//! into the list (no buffers, no copy). The list is therefore the same for any thread count
//! and either execution. The
//! buffers keep their capacity between updates, so a step's search allocates nothing once
//! the pair count has settled (it did allocate and regrow one buffer per chunk every step).

use super::PairList;
use crate::memory_use::HeapBytes;
use crate::pair_pass::{for_each_item, Execution};

/// Rows per parallel work item.
pub const CHUNK: usize = 512;

/// One chunk's rows: the pair count of each and their columns, end to end.
#[derive(Clone, Debug, Default)]
struct Chunk {
    counts: Vec<u32>,
    cols: Vec<u32>,
}

/// The per-chunk buffers of a neighbour search, and how its chunks run.
#[derive(Clone, Debug, Default)]
pub struct RowChunks {
    chunks: Vec<Chunk>,
    pub exec: Execution,
}

impl RowChunks {
    /// Fills `pairs` with rows `0..n`: `row(i, cols)` appends row `i`'s columns (sorted
    /// ascending, without `i`) to `cols`.
    pub fn fill<F>(&mut self, n: usize, pairs: &mut PairList, row: F)
    where
        F: Fn(usize, &mut Vec<u32>) + Sync,
    {
        if self.exec == Execution::Serial {
            // One thread writes the rows in order: straight into the list, without the
            // chunk buffers and their concatenation (a copy of every column).
            let mut cols = std::mem::take(&mut pairs.cols);
            cols.clear();
            pairs.offsets.clear();
            pairs.offsets.reserve(n + 1);
            pairs.offsets.push(0);
            for i in 0..n {
                row(i, &mut cols);
                pairs.offsets.push(cols.len() as u32);
            }
            pairs.cols = cols;
            return;
        }
        let n_chunks = n.div_ceil(CHUNK);
        self.chunks.resize_with(n_chunks, Chunk::default);
        for_each_item(self.exec, &mut self.chunks[..n_chunks], |c, chunk| {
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
        // The chunks' places in the list, then their columns and row ends copied there over
        // the chunks in parallel (a serial copy of every column was most of what the
        // search did not gain from a second thread).
        let total: usize = self.chunks[..n_chunks].iter().map(|c| c.cols.len()).sum();
        pairs.cols.resize(total, 0);
        pairs.offsets.resize(n + 1, 0);
        pairs.offsets[0] = 0;
        let mut places = Vec::with_capacity(n_chunks);
        let (mut cols, mut ends) = (&mut pairs.cols[..], &mut pairs.offsets[1..]);
        let mut start = 0u32;
        for chunk in &self.chunks[..n_chunks] {
            let (c, rest) = std::mem::take(&mut cols).split_at_mut(chunk.cols.len());
            cols = rest;
            let (e, rest) = std::mem::take(&mut ends).split_at_mut(chunk.counts.len());
            ends = rest;
            places.push((chunk, c, e, start));
            start += chunk.cols.len() as u32;
        }
        for_each_item(self.exec, &mut places, |_, (chunk, c, e, start)| {
            c.copy_from_slice(&chunk.cols);
            let mut end = *start;
            for (slot, &k) in e.iter_mut().zip(&chunk.counts) {
                end += k;
                *slot = end;
            }
        });
    }
}

impl HeapBytes for RowChunks {
    fn heap_bytes(&self) -> usize {
        self.chunks
            .iter()
            .map(|c| c.counts.heap_bytes() + c.cols.heap_bytes())
            .sum::<usize>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rows longer and shorter than before, over more and fewer chunks than the last fill:
    /// the list is what the rows say, whatever the buffers held.
    #[test]
    fn a_fill_gives_the_rows_whatever_the_buffers_held() {
        for exec in [Execution::Parallel, Execution::Serial] {
            let mut chunks = RowChunks {
                exec,
                ..RowChunks::default()
            };
            let mut pairs = PairList::default();
            for (n, len) in [(3 * CHUNK + 7, 3), (CHUNK - 1, 5), (2 * CHUNK, 1), (0, 2)] {
                chunks.fill(n, &mut pairs, |i, cols| {
                    cols.extend((0..(i % len) as u32).map(|k| k + i as u32 + 1))
                });
                let rows: Vec<Vec<u32>> = (0..n)
                    .map(|i| (0..(i % len) as u32).map(|k| k + i as u32 + 1).collect())
                    .collect();
                assert_eq!(pairs, PairList::from_rows(&rows), "n = {n}, {exec:?}");
            }
        }
    }

    /// A serial search writes every row on the calling thread, outside the rayon pool (the
    /// `threads = "serial"` of a scene, and serial benchmarks, mean it), and gives the list
    /// a parallel one gives.
    #[test]
    fn a_serial_fill_runs_on_the_calling_thread_and_gives_the_same_list() {
        let n = 4 * CHUNK;
        let row = |i: usize, cols: &mut Vec<u32>| cols.extend([(i as u32 + 1) % n as u32]);
        let mut lists = Vec::new();
        for exec in [Execution::Serial, Execution::Parallel] {
            let mut chunks = RowChunks {
                exec,
                ..RowChunks::default()
            };
            let pool_rows = std::sync::atomic::AtomicUsize::new(0);
            let mut pairs = PairList::default();
            chunks.fill(n, &mut pairs, |i, cols| {
                if rayon::current_thread_index().is_some() {
                    pool_rows.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                }
                row(i, cols)
            });
            let on_pool = pool_rows.into_inner();
            match exec {
                Execution::Serial => assert_eq!(on_pool, 0, "rows written on the pool"),
                Execution::Parallel => assert_eq!(on_pool, n, "rows written off the pool"),
            }
            lists.push(pairs);
        }
        assert_eq!(lists[0], lists[1]);
    }
}
