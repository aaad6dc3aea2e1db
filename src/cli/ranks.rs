//! `sph run` started by `mpirun -np P`: the ranks of the run and what each one writes.
//!
//! Every rank builds the scene as one process would and keeps its part of it
//! ([`sph_runtime::Simulation::distribute`]); from then on the ranks step together and their
//! run equals the one-process run bit for bit. Output:
//!
//! - each frame is one `.vtu` piece per rank (`frame_NNNNN.rankRRRR.vtu`, the particles the
//!   rank owns) listed by `frame_NNNNN.pvtu`, which the `.pvd` lists by time;
//! - `diagnostics.csv`, `probes.csv`, the plots and the reports are written by rank 0 from
//!   the one-process state merged from every rank's particles
//!   ([`sph_runtime::SimulationState::merge`]) at each output time: the same bytes as a run in
//!   one process (an O(N) gather at rank 0 per output time, not per step);
//! - a checkpoint is one file per rank: rank 0's `checkpoint.bin` (the manifest: the scene,
//!   the output's cursors, rank 0's particles and the names of the other pieces) and
//!   `checkpoint.rankRRRR.stepSSSSSSSSS.bin` for the others, written before the manifest,
//!   which names them (the previous pieces are removed once it is in place). `--resume`
//!   reads the manifest and its pieces and merges them, so a run resumes on any number of
//!   ranks, one process included, and goes on bit for bit.
//!
//! A process is a rank of several when `mpirun` says so in its environment
//! (`OMPI_COMM_WORLD_SIZE` for Open MPI, `PMI_SIZE` for MPICH and Intel MPI); MPI itself
//! comes from the `sph-mpi` crate and this crate's `mpi` feature. A program built without it
//! refuses to run as one rank of several, rather than run the whole scene P times.

use crate::Error;
use sph_runtime::transport::Transport;

/// The number of ranks `mpirun` started this process among (1 when it did not).
pub fn ranks_from_environment() -> usize {
    ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE"]
        .iter()
        .find_map(|v| std::env::var(v).ok()?.trim().parse::<usize>().ok())
        .unwrap_or(1)
}

/// This process's place in the run: rank 0 of 1, or a rank of an MPI run.
pub struct World {
    /// The transport to the other ranks (`None` in one process).
    pub transport: Option<Box<dyn Transport>>,
    #[cfg(feature = "mpi")]
    _universe: Option<sph_mpi::Universe>,
}

impl World {
    /// The ranks `mpirun` started (one process when it did not); `Err` for a program built
    /// without the `mpi` feature that was started as one rank of several.
    pub fn start() -> Result<Self, Error> {
        let ranks = ranks_from_environment();
        if ranks <= 1 {
            return Ok(Self::one());
        }
        Self::mpi(ranks)
    }

    /// One process.
    pub fn one() -> Self {
        Self {
            transport: None,
            #[cfg(feature = "mpi")]
            _universe: None,
        }
    }

    #[cfg(feature = "mpi")]
    fn mpi(_ranks: usize) -> Result<Self, Error> {
        let (universe, transport) = sph_mpi::MpiTransport::initialize().ok_or_else(|| {
            Error::argument("mpirun", "MPI could not be initialised in this process")
        })?;
        Ok(Self {
            transport: Some(Box::new(transport)),
            _universe: Some(universe),
        })
    }

    #[cfg(not(feature = "mpi"))]
    fn mpi(ranks: usize) -> Result<Self, Error> {
        Err(Error::argument(
            "mpirun",
            format!(
                "this process is one of {ranks} ranks that mpirun started, but this `sph` was \
                 built without MPI: build it with `cargo build --release --features mpi` (it \
                 needs an MPI library, e.g. Debian's libopenmpi-dev, and libclang-dev), or run \
                 it without mpirun"
            ),
        ))
    }

    /// This process's rank.
    pub fn rank(&self) -> usize {
        self.transport.as_ref().map_or(0, |t| t.rank())
    }

    /// The number of ranks.
    pub fn size(&self) -> usize {
        self.transport.as_ref().map_or(1, |t| t.size())
    }

    /// True on every rank when `ok` holds on every rank (every rank must call it): a step
    /// that can fail on one rank (rank 0 preparing the output folder) before the ranks step
    /// together.
    pub fn all(&mut self, ok: bool) -> bool {
        match self.transport.as_mut() {
            Some(t) => t
                .all_gather(&[f64::from(u8::from(ok))])
                .concat()
                .iter()
                .all(|&v| v > 0.0),
            None => ok,
        }
    }
}
