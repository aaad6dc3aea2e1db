//! Lists the library's kernels for the compiler: every file of the `sph` crate's
//! `src/kernels/` but `mod.rs` holds one `sph_kernel!` item named as its file, so that adding a
//! kernel is adding its file (`library::KERNEL_SOURCES` is generated from the listing, and the
//! `sph` crate's build script reads it to declare the modules and its `kernels::LIBRARY`).

use std::path::Path;

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../src/kernels");
    println!("cargo:rerun-if-changed={}", dir.display());
    let mut names: Vec<String> = std::fs::read_dir(&dir)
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
    let mut out = format!(
        "/// `(name, the text of the file that holds its `sph_kernel!` item)`, in the order of\n\
         /// the file names.\npub const KERNEL_SOURCES: [(&str, &str); {}] = [\n",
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
    let target = Path::new(&std::env::var("OUT_DIR").expect("OUT_DIR")).join("kernel_sources.rs");
    std::fs::write(target, out).expect("writing the kernel listing");
}
