//! Sets `SPH_CODE_VERSION`: the package version and a hash of the sources that decide what a
//! simulation computes (the crates' sources, the built-in scenes and the reference data).
//! `sph study` records it with every row and re-measures a configuration when it changes;
//! edits to the README, tests, benchmarks or `Cargo.lock` leave it as it is (a dependency
//! update that changes results needs the study's file removed by hand).
//!
//! Also writes `kernel_library.rs` for `src/kernels/mod.rs`: a module per file of
//! `src/kernels/` (but `mod.rs`), each holding one `sph_kernel!` item named as its file, and
//! [`LIBRARY`](crate::kernels::LIBRARY) listing them in the order of the file names: the
//! compiler's listing of that folder (`sph_dsl::library::kernel_names`, made by
//! `sph-dsl/build.rs`), so that a new kernel is one new file and both see the same list.
//!
//! And `scheme_library.rs` for `src/schemes/mod.rs`, the same way: a module per scheme file,
//! the re-export of its block's type and parameters, and `library()` listing them
//! (`sph_dsl::library::schemes`).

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

/// The module declarations and the `LIBRARY` array of the kernels in `src/kernels/`, named by
/// the compiler's listing of that folder.
fn kernel_library() -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/kernels");
    let names: Vec<&str> = sph_dsl::library::kernel_names().collect();
    let mut out = String::new();
    for n in &names {
        let path = dir.join(format!("{n}.rs")).display().to_string();
        out.push_str(&format!(
            "#[path = {path:?}]\npub mod {n};\npub use {n}::{};\n",
            n.to_uppercase()
        ));
    }
    out.push_str(&format!(
        "\n/// Every library kernel, in the order of their files' names.\npub static LIBRARY: [&KernelDef; {}] = [{}];\n",
        names.len(),
        names
            .iter()
            .map(|n| format!("&{}", n.to_uppercase()))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    out
}

/// The module declarations, re-exports and `library()` of the schemes in `src/schemes/`, from
/// the compiler's listing of that folder.
fn scheme_library() -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/schemes");
    let entries = sph_dsl::library::schemes().unwrap_or_else(|e| panic!("{e}"));
    let mut out = String::new();
    for e in entries {
        let path = dir.join(format!("{}.rs", e.file)).display().to_string();
        out.push_str(&format!(
            "#[path = {path:?}]\npub mod {file};\npub use {file}::{{{ty}, {ty}Params}};\n",
            file = e.file,
            ty = e.scheme
        ));
    }
    out.push_str(
        "\n/// Every scheme of the library, in the order of their files' names.\npub fn library() -> Vec<LibraryScheme> {\n    vec![\n",
    );
    for e in entries {
        out.push_str(&format!(
            "        library_entry!({}, {ty}, {ty}Params, {:?}),\n",
            e.file,
            e.extends.as_deref(),
            ty = e.scheme
        ));
    }
    out.push_str("    ]\n}\n");
    out
}

fn main() {
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR");
    std::fs::write(
        Path::new(&out_dir).join("kernel_library.rs"),
        kernel_library(),
    )
    .expect("writing the kernel listing");
    std::fs::write(
        Path::new(&out_dir).join("scheme_library.rs"),
        scheme_library(),
    )
    .expect("writing the scheme listing");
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
