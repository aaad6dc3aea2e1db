//! Sets `SPH_CODE_VERSION`: the package version and a hash of the sources that decide what a
//! simulation computes (the crates' sources, the built-in scenes and the reference data).
//! `sph study` records it with every row and re-measures a configuration when it changes;
//! edits to the README, tests, benchmarks or `Cargo.lock` leave it as it is (a dependency
//! update that changes results needs the study's file removed by hand).

use std::path::{Path, PathBuf};

const INPUTS: &[&str] = &[
    "src",
    "sph-runtime/src",
    "sph-dsl/src",
    "sph-macros/src",
    "scenes",
    "data",
];

fn files(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_dir() {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(path)
            .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
            .unwrap_or_default();
        entries.sort();
        for e in entries {
            files(&e, out);
        }
    } else if path.is_file() {
        out.push(path.to_owned());
    }
}

/// 64-bit FNV-1a.
fn fnv1a(hash: &mut u64, bytes: &[u8]) {
    for &b in bytes {
        *hash ^= u64::from(b);
        *hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
}

fn main() {
    let mut all = Vec::new();
    for input in INPUTS {
        println!("cargo:rerun-if-changed={input}");
        files(Path::new(input), &mut all);
    }
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    for f in &all {
        // Paths with `/` whatever the platform, so the version does not depend on it.
        let name = f.to_string_lossy().replace('\\', "/");
        fnv1a(&mut hash, name.as_bytes());
        fnv1a(&mut hash, &std::fs::read(f).unwrap_or_default());
    }
    println!(
        "cargo:rustc-env=SPH_CODE_VERSION={}-{:016x}",
        std::env::var("CARGO_PKG_VERSION").unwrap_or_default(),
        hash
    );
}
