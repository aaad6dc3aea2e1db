//! The checkpoint file `checkpoint.bin`: everything `sph run --resume` needs to continue a run
//! bit for bit — the simulation's state ([`sph_runtime::SimulationState`]), the cursors of its
//! output files (frames written, the `.pvd`'s entries, the bytes of `diagnostics.csv` and
//! `probes.csv` at the checkpoint, the rows the plots are drawn from), and the scene it runs
//! (the scene file's text and the command line's changes to it).
//!
//! # Format (version 2)
//!
//! | bytes | content |
//! |---|---|
//! | 0..8 | the magic `SPHCKPT\0` |
//! | 8..12 | the format version, `u32` little-endian |
//! | 12..20 | the payload's length `L` in bytes, `u64` little-endian |
//! | 20..24 | the CRC-32 (IEEE) of the payload, `u32` little-endian |
//! | 24..24+L | the payload: a [`Checkpoint`] in CBOR (RFC 8949, by `ciborium`) |
//!
//! CBOR stores every `f64` exactly (in fewer bytes when a shorter float holds it without
//! loss), so a restored state is the saved one to the bit.
//!
//! # Over several ranks
//!
//! A run over `P` ranks (`mpirun`, see [`super::ranks`]) writes one file per rank: each rank
//! `r > 0` its particles' state as a checkpoint of its own, `checkpoint.rankRRRR.stepS.bin`
//! ([`piece_name`]), then rank 0 `checkpoint.bin`, whose `state` holds rank 0's particles and
//! whose `pieces` names the other files. [`read`] reads the pieces a manifest names (each
//! checked as above, and for being of the same scene and step) and merges the states
//! ([`sph_runtime::SimulationState::merge`]) into the one-process state, which resumes on any
//! number of ranks. A piece's name holds its step, so the pieces of the checkpoint before stay
//! until the new manifest is in place.
//!
//! # Writing
//!
//! The file is written to `checkpoint.bin.part`, flushed to the disk (`fsync`), and renamed
//! over `checkpoint.bin`, and the folder is synced: at every instant the folder holds either
//! the previous complete checkpoint or the new one. A write that fails (a full disk, a
//! read-only folder) removes the `.part` file, leaves the previous checkpoint as it was, and
//! is reported with the path and the reason.

use crate::plot::frame::FrameField;
use serde::{Deserialize, Serialize};
use sph_runtime::{Particles, SimulationState};
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The checkpoint's file name in a run's output folder.
pub const FILE: &str = "checkpoint.bin";
/// The format version this program writes and reads.
///
/// Version 2 no longer holds a pair list: since the list is brought up to date after each
/// shift, between steps it is always the one of the current positions.
pub const FORMAT_VERSION: u32 = 2;
const MAGIC: &[u8; 8] = b"SPHCKPT\0";
const HEADER: usize = 24;

/// A run's checkpoint (see the module docs).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Checkpoint<const D: usize = 2> {
    /// The program that wrote it (`sph 0.1.0`).
    pub program: String,
    pub scene: SceneIdentity,
    pub state: SimulationState<D>,
    pub output: OutputCursor<D>,
    /// `probes.csv`'s cursor, for a scene with probes.
    pub probes: Option<ProbeCursor>,
    /// In a run over several ranks, the other ranks' files, in rank order (see the module
    /// docs); empty in one process.
    #[serde(default)]
    pub pieces: Vec<String>,
}

/// The file of rank `rank`'s part of the checkpoint at `step`.
pub fn piece_name(rank: usize, step: u64) -> String {
    format!("checkpoint.rank{rank:04}.step{step:09}.bin")
}

/// The scene a run runs: the file's text and the command line's changes to it (and its
/// checkpoint flags).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SceneIdentity {
    /// The scene file as given (`builtin:NAME` for a built-in scene).
    pub origin: String,
    /// The scene file's text when the run started.
    pub text: String,
    pub end_time: Option<f64>,
    pub scheme: Option<String>,
    pub max_particles: Option<u64>,
    pub png_at: Option<f64>,
    /// `frame.png`'s field, by its command-line name.
    pub png_field: String,
    /// `--checkpoint-steps` and `--checkpoint-seconds`, kept by a resumed run.
    pub checkpoint_steps: Option<u64>,
    pub checkpoint_seconds: Option<f64>,
}

impl SceneIdentity {
    /// `frame.png`'s field.
    pub fn png_field(&self) -> Option<FrameField> {
        clap::ValueEnum::from_str(&self.png_field, false).ok()
    }
}

/// Where the frames and `diagnostics.csv` stood at the checkpoint.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct OutputCursor<const D: usize = 2> {
    /// Frames written (`frame_00000.vtu` to `frame_{frames-1}`).
    pub frames: usize,
    /// The `.pvd`'s `(time, file)` entries.
    pub pvd: Vec<(f64, String)>,
    /// The length of `diagnostics.csv` in bytes.
    pub diagnostics_bytes: u64,
    /// `diagnostics.csv`'s rows as numbers, for `diagnostics.png`.
    pub rows: Vec<Vec<f64>>,
    pub last_frame_time: f64,
    /// The frame `frame.png` will show, when `--png-at` chose one: distance, time, state.
    pub png_frame: Option<(f64, f64, Particles<D>)>,
    pub progress: Progress,
}

/// The run loop's own counters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Progress {
    /// The index of the next output time.
    pub next_frame: u64,
    /// Pair evaluations so far (for the summary's rate).
    pub pair_sum: u64,
    /// The last step's `dt` (a frame row's `dt`).
    pub dt: f64,
    /// Monitor reports already printed.
    pub warned: usize,
}

/// Where `probes.csv` stood at the checkpoint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProbeCursor {
    /// The length of `probes.csv` in bytes.
    pub bytes: u64,
    pub rows: Vec<Vec<f64>>,
    /// The index of the next probe time.
    pub next: u64,
}

/// A checkpoint that cannot be written or read, with its path.
#[derive(Debug, thiserror::Error)]
#[error("{}: {problem}", path.display())]
pub struct CheckpointError {
    pub path: PathBuf,
    pub problem: String,
}

fn error(path: &Path, problem: impl Into<String>) -> CheckpointError {
    CheckpointError {
        path: path.to_owned(),
        problem: problem.into(),
    }
}

/// The header and the payload of `checkpoint` (see the module docs).
fn parts<const D: usize>(checkpoint: &Checkpoint<D>) -> ([u8; HEADER], Vec<u8>) {
    let mut payload = Vec::new();
    ciborium::into_writer(checkpoint, &mut payload)
        .expect("a checkpoint always encodes: its types have no map with non-string keys");
    let mut header = [0u8; HEADER];
    header[..8].copy_from_slice(MAGIC);
    header[8..12].copy_from_slice(&FORMAT_VERSION.to_le_bytes());
    header[12..20].copy_from_slice(&(payload.len() as u64).to_le_bytes());
    header[20..24].copy_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    (header, payload)
}

/// The bytes of `checkpoint` as the file holds them (see the module docs).
pub fn encode<const D: usize>(checkpoint: &Checkpoint<D>) -> Vec<u8> {
    let (header, payload) = parts(checkpoint);
    [&header[..], &payload].concat()
}

/// The checkpoint in `bytes`, read from `path`; `Err` names what is wrong (not a checkpoint,
/// another format version, truncated, a checksum that does not match, an undecodable payload).
pub fn decode<const D: usize>(bytes: &[u8], path: &Path) -> Result<Checkpoint<D>, CheckpointError> {
    ciborium::from_reader(checked_payload(bytes, path)?)
        .map_err(|e| error(path, format!("cannot decode the checkpoint: {e}")))
}

/// The payload of `bytes` once its header is checked (see [`decode`]).
fn checked_payload<'a>(bytes: &'a [u8], path: &Path) -> Result<&'a [u8], CheckpointError> {
    if bytes.len() < HEADER || &bytes[..8] != MAGIC {
        return Err(error(
            path,
            "not a checkpoint of this program (no `SPHCKPT` header)",
        ));
    }
    // The header's fields (its length is checked above).
    let field = |at: usize| -> [u8; 8] {
        let mut w = [0u8; 8];
        let end = if at == 12 { 20 } else { at + 4 };
        w[..end - at].copy_from_slice(&bytes[at..end]);
        w
    };
    let version = u64::from_le_bytes(field(8));
    if version != u64::from(FORMAT_VERSION) {
        return Err(error(
            path,
            format!(
                "checkpoint format version {version}; this program reads version {FORMAT_VERSION}"
            ),
        ));
    }
    let length = u64::from_le_bytes(field(12));
    let stored = u64::from_le_bytes(field(20));
    let payload = &bytes[HEADER..];
    if payload.len() as u64 != length {
        return Err(error(
            path,
            format!(
                "truncated or padded: the header gives {length} bytes of payload, the file holds {}",
                payload.len()
            ),
        ));
    }
    let computed = u64::from(crc32fast::hash(payload));
    if computed != stored {
        return Err(error(
            path,
            format!(
                "checksum mismatch (stored {stored:08x}, computed {computed:08x}): the file is damaged"
            ),
        ));
    }
    Ok(payload)
}

/// Reads the checkpoint of a `D`-dimensional run at `path`, with the pieces of the other
/// ranks it names merged into its state (see the module docs).
pub fn read<const D: usize>(path: &Path) -> Result<Checkpoint<D>, CheckpointError> {
    let bytes = std::fs::read(path).map_err(|e| error(path, format!("cannot read: {e}")))?;
    let mut checkpoint: Checkpoint<D> = decode(&bytes, path)?;
    if checkpoint.pieces.is_empty() {
        return Ok(checkpoint);
    }
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut states = Vec::with_capacity(checkpoint.pieces.len() + 1);
    for name in &checkpoint.pieces {
        let piece_path = dir.join(name);
        let bytes = std::fs::read(&piece_path).map_err(|e| {
            error(
                &piece_path,
                format!("cannot read this rank's part of {}: {e}", path.display()),
            )
        })?;
        let piece: Checkpoint<D> = decode(&bytes, &piece_path)?;
        if piece.scene != checkpoint.scene || piece.state.step != checkpoint.state.step {
            return Err(error(
                &piece_path,
                format!(
                    "is of step {} of the scene {}, and {} of step {} of {}: not this checkpoint's part",
                    piece.state.step,
                    piece.scene.origin,
                    path.display(),
                    checkpoint.state.step,
                    checkpoint.scene.origin
                ),
            ));
        }
        states.push(piece.state);
    }
    states.insert(0, checkpoint.state.clone());
    checkpoint.state = SimulationState::merge(states)
        .map_err(|e| error(path, format!("its ranks' parts do not fit together: {e}")))?;
    checkpoint.pieces.clear();
    Ok(checkpoint)
}

/// What a checkpoint says of its run before its state is read: the program and the scene
/// (whose `dimension` says how to read the state).
#[derive(Deserialize)]
struct Head {
    scene: SceneIdentity,
}

/// The scene of the checkpoint at `path`, read with the same checks as [`read`].
pub fn read_scene(path: &Path) -> Result<SceneIdentity, CheckpointError> {
    let bytes = std::fs::read(path).map_err(|e| error(path, format!("cannot read: {e}")))?;
    let head: Head = ciborium::from_reader(checked_payload(&bytes, path)?)
        .map_err(|e| error(path, format!("cannot decode the checkpoint: {e}")))?;
    Ok(head.scene)
}

/// Writes `checkpoint` to `path` atomically (see the module docs).
pub fn write<const D: usize>(
    path: &Path,
    checkpoint: &Checkpoint<D>,
) -> Result<(), CheckpointError> {
    let (header, payload) = parts(checkpoint);
    let mut part = path.as_os_str().to_owned();
    part.push(".part");
    let part = PathBuf::from(part);
    let result = (|| -> std::io::Result<()> {
        let mut file = std::fs::File::create(&part)?;
        file.write_all(&header)?;
        file.write_all(&payload)?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&part, path)?;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::File::open(dir)?.sync_all()?;
        }
        Ok(())
    })();
    result.map_err(|e| {
        let _ = std::fs::remove_file(&part);
        error(&part, format!("cannot write the checkpoint: {e}"))
    })
}
