//! How ranks send each other messages: the two collective operations a halo exchange needs
//! ([`crate::halo_exchange`]), over MPI (the `sph` crate's `mpi` feature) or over threads of
//! one process ([`InProcess`], which the tests use to run `P` ranks without MPI).
//!
//! Messages are `f64` buffers (ids and counts travel as their bit patterns, which `f64`
//! carries exactly). Every rank makes the same sequence of calls; a call returns when this
//! rank has what it asked for. Output (frames' diagnostics, probes, checkpoints) gathers
//! bytes at rank 0 ([`Transport::gather_bytes`]).

use std::sync::mpsc::{channel, Receiver, Sender};

/// Collective communication between the ranks of one run.
pub trait Transport: Send {
    /// This rank's number, `0..size`.
    fn rank(&self) -> usize;
    /// The number of ranks.
    fn size(&self) -> usize;
    /// Sends `messages[k].1` to rank `messages[k].0` and returns one message from each rank
    /// in `from`, in that order. Every rank that receives from this one must be sent one
    /// message (empty or not), and the other way round.
    fn exchange(&mut self, messages: Vec<(usize, Vec<f64>)>, from: &[usize]) -> Vec<Vec<f64>>;
    /// Every rank's `value`, in rank order.
    fn all_gather(&mut self, value: &[f64]) -> Vec<Vec<f64>>;
    /// Every rank's `bytes` at rank 0, in rank order (`None` on the other ranks). The default
    /// carries them through [`Self::all_gather`], eight bytes to an `f64` bit pattern after
    /// their length.
    fn gather_bytes(&mut self, bytes: &[u8]) -> Option<Vec<Vec<u8>>> {
        let all = self.all_gather(&bytes_to_words(bytes));
        (self.rank() == 0).then(|| all.iter().map(|w| words_to_bytes(w)).collect())
    }
}

/// `bytes` as `f64` bit patterns: the length, then eight bytes to a word (the last padded).
pub fn bytes_to_words(bytes: &[u8]) -> Vec<f64> {
    let mut out = Vec::with_capacity(1 + bytes.len().div_ceil(8));
    out.push(f64::from_bits(bytes.len() as u64));
    out.extend(bytes.chunks(8).map(|c| {
        let mut word = [0u8; 8];
        word[..c.len()].copy_from_slice(c);
        f64::from_bits(u64::from_le_bytes(word))
    }));
    out
}

/// The bytes [`bytes_to_words`] packed.
pub fn words_to_bytes(words: &[f64]) -> Vec<u8> {
    let Some((len, words)) = words.split_first() else {
        return Vec::new();
    };
    let mut out: Vec<u8> = words
        .iter()
        .flat_map(|w| w.to_bits().to_le_bytes())
        .collect();
    out.truncate(len.to_bits() as usize);
    out
}

/// Ranks that are threads of one process, joined by a channel for every ordered pair of
/// ranks (messages between two ranks arrive in the order they were sent).
pub struct InProcess {
    rank: usize,
    to: Vec<Sender<Vec<f64>>>,
    from: Vec<Receiver<Vec<f64>>>,
}

impl InProcess {
    /// The `size` ranks of one run, rank `r` at index `r`: move each into its own thread.
    pub fn ranks(size: usize) -> Vec<InProcess> {
        let mut senders: Vec<Vec<Sender<Vec<f64>>>> = (0..size).map(|_| Vec::new()).collect();
        let mut receivers: Vec<Vec<Receiver<Vec<f64>>>> = (0..size).map(|_| Vec::new()).collect();
        for to in receivers.iter_mut() {
            for from in senders.iter_mut() {
                let (s, r) = channel();
                from.push(s);
                to.push(r);
            }
        }
        senders
            .into_iter()
            .zip(receivers)
            .enumerate()
            .map(|(rank, (to, from))| InProcess { rank, to, from })
            .collect()
    }
}

impl Transport for InProcess {
    fn rank(&self) -> usize {
        self.rank
    }

    fn size(&self) -> usize {
        self.to.len()
    }

    fn exchange(&mut self, messages: Vec<(usize, Vec<f64>)>, from: &[usize]) -> Vec<Vec<f64>> {
        for (to, message) in messages {
            self.to[to]
                .send(message)
                .expect("a rank of the run has ended");
        }
        from.iter()
            .map(|&r| self.from[r].recv().expect("a rank of the run has ended"))
            .collect()
    }

    fn all_gather(&mut self, value: &[f64]) -> Vec<Vec<f64>> {
        for to in &self.to {
            to.send(value.to_vec())
                .expect("a rank of the run has ended");
        }
        self.from
            .iter()
            .map(|r| r.recv().expect("a rank of the run has ended"))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_survive_packing_into_words_whatever_their_length() {
        for n in [0usize, 1, 7, 8, 9, 23] {
            // Bytes that make NaN and subnormal bit patterns too.
            let bytes: Vec<u8> = (0..n).map(|k| (255 - 37 * k) as u8).collect();
            assert_eq!(words_to_bytes(&bytes_to_words(&bytes)), bytes, "{n} bytes");
        }
    }

    #[test]
    fn rank_zero_gathers_every_ranks_bytes_in_rank_order() {
        let got: Vec<Option<Vec<Vec<u8>>>> = std::thread::scope(|s| {
            let handles: Vec<_> = InProcess::ranks(3)
                .into_iter()
                .map(|mut t| s.spawn(move || t.gather_bytes(&vec![t.rank() as u8; t.rank() + 1])))
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(got[0], Some(vec![vec![0], vec![1, 1], vec![2, 2, 2]]));
        assert_eq!((got[1].clone(), got[2].clone()), (None, None));
    }

    /// What each rank received, and what the all-gather gave it.
    type RankResult = (Vec<Vec<f64>>, Vec<Vec<f64>>);

    #[test]
    fn ranks_exchange_messages_and_gather_values_in_rank_order() {
        let ranks = InProcess::ranks(3);
        let results: Vec<RankResult> = std::thread::scope(|s| {
            let handles: Vec<_> = ranks
                .into_iter()
                .map(|mut t| {
                    s.spawn(move || {
                        let r = t.rank();
                        // a ring: send to the next rank, receive from the previous one
                        let next = (r + 1) % 3;
                        let prev = (r + 2) % 3;
                        let got = t.exchange(vec![(next, vec![r as f64; r + 1])], &[prev]);
                        let all = t.all_gather(&[10.0 * r as f64]);
                        (got, all)
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for (r, (got, all)) in results.iter().enumerate() {
            let prev = (r + 2) % 3;
            assert_eq!(got, &vec![vec![prev as f64; prev + 1]]);
            assert_eq!(all, &vec![vec![0.0], vec![10.0], vec![20.0]]);
        }
    }
}
