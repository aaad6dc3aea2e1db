//! Lists the library for the compiler: every file of the `sph` crate's `src/kernels/` but
//! `mod.rs` holds one `sph_kernel!` item named as its file, and every file of `src/schemes/`
//! but `mod.rs` one `sph_scheme!` block with its `library_scheme!` entry. Adding a kernel or a
//! scheme is adding its file: `library::KERNEL_SOURCES` and `library::SCHEME_SOURCES` are
//! generated from the listing, and the `sph` crate's build script reads them to declare the
//! modules, `kernels::LIBRARY` and the scheme registry.

use std::path::Path;

/// The stems of the `.rs` files of `dir` but `mod.rs`, sorted.
fn stems(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.filter_map(|e| e.ok())
                .filter_map(|e| {
                    let name = e.file_name().to_string_lossy().into_owned();
                    let stem = name.strip_suffix(".rs")?;
                    (stem != "mod").then(|| stem.to_string())
                })
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

/// `pub const CONST: [(&str, &str); N]`: each file's stem with its text.
fn listing(folder: &str, constant: &str, what: &str) -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../src")
        .join(folder);
    println!("cargo:rerun-if-changed={}", dir.display());
    let names = stems(&dir);
    let mut out = format!(
        "/// `(file name without `.rs`, the text of the file that holds {what})`, in the order\n\
         /// of the file names.\npub const {constant}: [(&str, &str); {}] = [\n",
        names.len()
    );
    for n in &names {
        let path = dir.join(format!("{n}.rs"));
        out.push_str(&format!(
            "    ({n:?}, include_str!({:?})),\n",
            path.display().to_string()
        ));
    }
    out.push_str("];\n");
    out
}

fn main() {
    let out = listing("kernels", "KERNEL_SOURCES", "its `sph_kernel!` item")
        + &listing("schemes", "SCHEME_SOURCES", "its `sph_scheme!` block");
    let target = Path::new(&std::env::var("OUT_DIR").expect("OUT_DIR")).join("library_sources.rs");
    std::fs::write(target, out).expect("writing the library listing");
}
