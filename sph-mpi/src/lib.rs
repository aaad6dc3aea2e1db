//! The halo exchange's [`Transport`] over MPI: each rank of a run is a process that `mpirun`
//! starts (`MpiTransport`), built with the `mpi` feature.
//!
//! [`Transport::exchange`] posts one non-blocking send per message (`MPI_Isend`), then
//! receives one message from each rank asked for, in order, each of the size its probe
//! reports (`MPI_Probe`, `MPI_Recv`), and waits for the sends. MPI delivers the messages
//! between two ranks in the order they were sent, so successive exchanges never mix.
//! [`Transport::all_gather`] is `MPI_Allgather` of the counts followed by `MPI_Allgatherv`.
//!
//! ```no_run
//! # #[cfg(feature = "mpi")] {
//! use sph_runtime::transport::Transport;
//! let (_universe, mut world) = sph_mpi::MpiTransport::initialize().expect("MPI starts");
//! let everyone = world.all_gather(&[world.rank() as f64]);
//! assert_eq!(everyone.len(), world.size());
//! # }
//! ```

#[cfg(feature = "mpi")]
mod mpi_transport;

#[cfg(feature = "mpi")]
pub use mpi::environment::Universe;
#[cfg(feature = "mpi")]
pub use mpi_transport::MpiTransport;

pub use sph_runtime::transport::Transport;
