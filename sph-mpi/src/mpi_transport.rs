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
        let displs: Vec<Count> = counts
            .iter()
            .scan(0, |at, &n| {
                let d = *at;
                *at += n;
                Some(d)
            })
            .collect();
        let total: usize = counts.iter().map(|&n| n as usize).sum();
        let mut all = vec![0.0; total];
        {
            let mut partition = PartitionMut::new(&mut all[..], &counts[..], &displs[..]);
            self.world.all_gather_varcount_into(value, &mut partition);
        }
        counts
            .iter()
            .zip(&displs)
            .map(|(&n, &d)| all[d as usize..(d + n) as usize].to_vec())
            .collect()
    }
}
