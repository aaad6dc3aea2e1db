//! [`MpiTransport`]: the ranks of `MPI_COMM_WORLD`.

use mpi::datatype::PartitionMut;
use mpi::environment::Universe;
use mpi::topology::SimpleCommunicator;
use mpi::traits::*;
use mpi::Count;
use sph_runtime::transport::Transport;

/// One rank of `MPI_COMM_WORLD`.
pub struct MpiTransport {
    world: SimpleCommunicator,
}

// The halo calls MPI from the thread that owns the simulation only (rayon's workers never do):
// MPI is initialised at `MPI_THREAD_FUNNELED`, which allows that thread to be any one.
unsafe impl Send for MpiTransport {}

impl MpiTransport {
    /// Initialises MPI and gives this process's rank. Keep the [`Universe`] alive for the
    /// whole run: dropping it finalises MPI. `None` when MPI was initialised already.
    pub fn initialize() -> Option<(Universe, MpiTransport)> {
        let (universe, _level) = mpi::initialize_with_threading(mpi::Threading::Funneled)?;
        let world = universe.world();
        Some((universe, MpiTransport { world }))
    }

    /// The same ranks over a communicator of their own (`MPI_Comm_dup`), whose messages
    /// never mix with this one's: one per simulation when a process runs several.
    pub fn duplicate(&self) -> MpiTransport {
        MpiTransport {
            world: self.world.duplicate(),
        }
    }

    /// Waits until every rank has called it.
    pub fn barrier(&self) {
        self.world.barrier();
    }
}

impl Transport for MpiTransport {
    fn rank(&self) -> usize {
        self.world.rank() as usize
    }

    fn size(&self) -> usize {
        self.world.size() as usize
    }

    fn exchange(&mut self, messages: Vec<(usize, Vec<f64>)>, from: &[usize]) -> Vec<Vec<f64>> {
        let world = &self.world;
        mpi::request::scope(|scope| {
            let sends: Vec<_> = messages
                .iter()
                .map(|(to, m)| {
                    world
                        .process_at_rank(*to as i32)
                        .immediate_send(scope, &m[..])
                })
                .collect();
            let got: Vec<Vec<f64>> = from
                .iter()
                .map(|&r| world.process_at_rank(r as i32).receive_vec::<f64>().0)
                .collect();
            for s in sends {
                s.wait();
            }
            got
        })
    }

    fn all_gather(&mut self, value: &[f64]) -> Vec<Vec<f64>> {
        let size = self.size();
        let mut counts: Vec<Count> = vec![0; size];
        self.world
            .all_gather_into(&(value.len() as Count), &mut counts[..]);
        let displs = offsets(&counts);
        let total: usize = counts.iter().map(|&n| n as usize).sum();
        let mut all = vec![0.0; total];
        {
            let mut partition = PartitionMut::new(&mut all[..], &counts[..], &displs[..]);
            self.world.all_gather_varcount_into(value, &mut partition);
        }
        split(&all, &counts, &displs)
    }

    fn gather_bytes(&mut self, bytes: &[u8]) -> Option<Vec<Vec<u8>>> {
        // Open MPI refuses a gather whose part is empty (MPI_ERR_ARG): each part travels
        // after one byte, taken off at rank 0.
        let bytes = [&[0u8][..], bytes].concat();
        let bytes = &bytes[..];
        let root = self.world.process_at_rank(0);
        let n = bytes.len() as Count;
        if self.rank() != 0 {
            root.gather_into(&n);
            root.gather_varcount_into(bytes);
            return None;
        }
        let mut counts: Vec<Count> = vec![0; self.size()];
        root.gather_into_root(&n, &mut counts[..]);
        let displs = offsets(&counts);
        let total: usize = counts.iter().map(|&n| n as usize).sum();
        let mut all = vec![0u8; total];
        {
            let mut partition = PartitionMut::new(&mut all[..], &counts[..], &displs[..]);
            root.gather_varcount_into_root(bytes, &mut partition);
        }
        let parts = split(&all, &counts, &displs);
        Some(parts.into_iter().map(|p| p[1..].to_vec()).collect())
    }
}

/// Where each rank's part starts in a buffer of parts of `counts` elements.
fn offsets(counts: &[Count]) -> Vec<Count> {
    counts
        .iter()
        .scan(0, |at, &n| {
            let d = *at;
            *at += n;
            Some(d)
        })
        .collect()
}

/// The parts of `all` that start at `displs` and hold `counts` elements.
fn split<T: Clone>(all: &[T], counts: &[Count], displs: &[Count]) -> Vec<Vec<T>> {
    counts
        .iter()
        .zip(displs)
        .map(|(&n, &d)| all[d as usize..(d + n) as usize].to_vec())
        .collect()
}
