//! ParaView output: one `.vtu` file per frame and a `.pvd` collection listing them by time.
//!
//! - [`vtu`]: a particle frame as a VTK XML UnstructuredGrid (points, one vertex cell per
//!   particle, point data `velocity`, `density`, `pressure`, `mass`, `kind`, `id`), written
//!   with the `vtkio` crate;
//! - [`pvd`]: the `.pvd` collection, rewritten after every frame so that an interrupted run
//!   still leaves a valid series;
//! - [`pvtu`]: a frame of a run over several ranks, one `.vtu` piece per rank listed by a
//!   `.pvtu`.
//!
//! Both write to a temporary file next to the target and rename it into place, so a reader
//! (or a crash) never sees half a file.

pub mod pvd;
pub mod pvtu;
pub mod vtu;

pub use pvd::PvdCollection;
pub use pvtu::write_pvtu;
pub use vtu::{frame_to_vtk, read_vtu, write_vtu, write_vtu_flagged, write_vtu_with};

use std::io;
use std::path::Path;

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename.
pub(crate) fn write_atomically(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".part");
    let tmp = std::path::PathBuf::from(tmp);
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path)
}
