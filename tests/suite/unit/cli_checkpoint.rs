//! `sph::cli::checkpoint`: the file reads back to the bit, every kind of damage is refused
//! by name, and a write that fails leaves the previous checkpoint as it was.

use sph::cli::checkpoint::{
    decode, encode, piece_name, read, write, Checkpoint, OutputCursor, Progress, SceneIdentity,
};
use sph::scenes::builtin::builtin;
use sph::scenes::load::{build_parsed, parse_scene};
use std::path::{Path, PathBuf};

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sph-checkpoint-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A checkpoint of the Taylor–Green scene after a few steps.
fn checkpoint() -> Checkpoint {
    let text = builtin("taylor_green").unwrap();
    let spec = parse_scene(text, "builtin:taylor_green").unwrap();
    let mut scene = build_parsed(&spec, text, "builtin:taylor_green").unwrap();
    for _ in 0..3 {
        scene.sim.step().unwrap();
    }
    Checkpoint {
        program: "sph test".into(),
        scene: SceneIdentity {
            origin: "builtin:taylor_green".into(),
            text: text.into(),
            end_time: Some(0.5),
            scheme: None,
            max_particles: None,
            png_at: None,
            png_field: "speed".into(),
            checkpoint_steps: None,
            checkpoint_seconds: Some(60.0),
        },
        state: scene.sim.state(),
        output: OutputCursor {
            frames: 1,
            pvd: vec![(0.0, "frame_00000.vtu".into())],
            diagnostics_bytes: 120,
            rows: vec![vec![0.0, 1.0 / 3.0, f64::NAN]],
            last_frame_time: 0.0,
            png_frame: None,
            progress: Progress {
                next_frame: 1,
                pair_sum: 12345,
                dt: 1e-4,
                warned: 0,
            },
        },
        probes: None,
        pieces: Vec::new(),
    }
}

#[test]
fn a_checkpoint_reads_back_to_the_bit() {
    let c = checkpoint();
    let bytes = encode(&c);
    let back = decode(&bytes, Path::new("x")).expect("decodes");
    assert_eq!(back.state.particles, c.state.particles);
    assert_eq!(back.state.rates, c.state.rates);
    assert_eq!(back.state.time.to_bits(), c.state.time.to_bits());
    assert_eq!(back.scene, c.scene);
    // Every field, NaN included: the re-encoded bytes are the same.
    assert_eq!(encode(&back), bytes);
    assert_eq!(&bytes[..8], b"SPHCKPT\0");
}

#[test]
fn damaged_checkpoints_are_refused_by_name() {
    let bytes = encode(&checkpoint());
    let path = Path::new("run/checkpoint.bin");
    let problem = |b: &[u8]| decode::<2>(b, path).expect_err("refused").to_string();

    let mut flipped = bytes.clone();
    let k = bytes.len() / 2;
    flipped[k] ^= 0x10;
    let e = problem(&flipped);
    assert!(
        e.starts_with("run/checkpoint.bin: ") && e.contains("checksum mismatch"),
        "{e}"
    );

    let mut version = bytes.clone();
    version[8] = 7;
    assert!(problem(&version).contains("format version 7"), "version");

    let e = problem(&bytes[..bytes.len() - 10]);
    assert!(e.contains("truncated"), "{e}");

    let e = problem(b"frame_00000.vtu is not a checkpoint at all");
    assert!(e.contains("not a checkpoint"), "{e}");
    assert!(problem(&[]).contains("not a checkpoint"));
}

/// A full disk (the `.part` file is `/dev/full`): the write is reported with the path and
/// the reason, the `.part` is removed, and the previous checkpoint reads as it was.
#[cfg(unix)]
#[test]
fn a_failed_write_keeps_the_previous_checkpoint() {
    let dir = temp_dir("full");
    let path = dir.join("checkpoint.bin");
    let first = checkpoint();
    write(&path, &first).expect("first checkpoint");
    let before = std::fs::read(&path).unwrap();

    let part = dir.join("checkpoint.bin.part");
    std::os::unix::fs::symlink("/dev/full", &part).unwrap();
    let mut second = first.clone();
    second.output.frames = 2;
    let e = write(&path, &second).expect_err("a full disk fails");
    let message = e.to_string();
    assert!(message.contains("checkpoint.bin.part"), "{message}");
    assert!(message.contains("No space left"), "{message}");
    assert!(
        std::fs::symlink_metadata(&part).is_err(),
        "the .part is removed"
    );
    assert_eq!(std::fs::read(&path).unwrap(), before);
    assert_eq!(read::<2>(&path).expect("still readable").output.frames, 1);
    std::fs::remove_dir_all(&dir).ok();
}

/// A checkpoint over two ranks: `checkpoint.bin` with rank 0's particles (here the even
/// ids) naming rank 1's part (the odd ones); `read` merges them into the whole state, and a
/// missing part or one of another step is refused by name.
#[test]
fn a_checkpoint_in_parts_reads_back_as_the_whole_state() {
    let dir = temp_dir("parts");
    let whole = checkpoint();
    let even: Vec<bool> = whole
        .state
        .particles
        .id
        .iter()
        .map(|id| id % 2 == 0)
        .collect();
    let odd: Vec<bool> = even.iter().map(|e| !e).collect();
    let step = whole.state.step;
    let part = Checkpoint {
        state: whole.state.clone().owned_rows(&odd),
        output: OutputCursor::default(),
        ..whole.clone()
    };
    write(&dir.join(piece_name(1, step)), &part).unwrap();
    let manifest = Checkpoint {
        state: whole.state.clone().owned_rows(&even),
        pieces: vec![piece_name(1, step)],
        ..whole.clone()
    };
    let path = dir.join("checkpoint.bin");
    write(&path, &manifest).unwrap();
    let back = read::<2>(&path).unwrap();
    assert_eq!(back.state.particles, whole.state.particles);
    assert_eq!(back.state.rates, whole.state.rates);
    assert_eq!(back.state.last_good, whole.state.last_good);
    assert!(back.pieces.is_empty());

    let mut later = part.clone();
    later.state.step += 1;
    write(&dir.join(piece_name(1, step)), &later).unwrap();
    let problem = read::<2>(&path).unwrap_err().to_string();
    assert!(problem.contains("not this checkpoint's part"), "{problem}");
    std::fs::remove_file(dir.join(piece_name(1, step))).unwrap();
    let problem = read::<2>(&path).unwrap_err().to_string();
    assert!(
        problem.contains(&piece_name(1, step)) && problem.contains("cannot read"),
        "{problem}"
    );
}
