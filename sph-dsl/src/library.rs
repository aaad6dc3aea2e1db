//! The library blocks a scheme may build on with `extends`, read from the paper-named files
//! of the `sph` crate (`src/schemes/`) when this compiler is built, so that each block is
//! written once: there, as the `sph_scheme!` invocation that defines the library's type.
//!
//! Only the blocks others extend are listed (today the paper's, `mueller2024`): a change to
//! one of these files rebuilds the compiler as well as the library.
//!
//! The library's kernels are read the same way, from `src/kernels/`, so that a block can
//! name one (`kernel: wendland_c4;`) and the compiler knows its support and form: every file
//! there but `mod.rs`, listed by this crate's build script (a new kernel is one new file).

use crate::kernel::KernelItem;
use crate::syntax::SchemeDef;

include!(concat!(env!("OUT_DIR"), "/kernel_sources.rs"));

/// The names of the library's kernels.
pub fn kernel_names() -> impl Iterator<Item = &'static str> {
    KERNEL_SOURCES.iter().map(|s| s.0)
}

/// The library kernel `name`, parsed (`None` for a name not in the library).
pub fn kernel(name: &str) -> Option<Result<KernelItem, String>> {
    let (_, text) = KERNEL_SOURCES.iter().find(|s| s.0 == name)?;
    Some(
        find_macro(text, "sph_kernel")
            .and_then(|tokens| syn::parse2::<KernelItem>(tokens).map_err(|e| e.to_string())),
    )
}

/// The tokens of the first `NAME! { ... }` item in a file's text.
fn find_macro(text: &str, name: &str) -> Result<proc_macro2::TokenStream, String> {
    let file = syn::parse_file(text).map_err(|e| e.to_string())?;
    file.items
        .iter()
        .find_map(|item| match item {
            syn::Item::Macro(m) if m.mac.path.segments.last().is_some_and(|s| s.ident == name) => {
                Some(m.mac.tokens.clone())
            }
            _ => None,
        })
        .ok_or_else(|| format!("no `{name}!` item in the file"))
}

/// `(name, the text of the file that holds its block)`.
const SOURCES: [(&str, &str); 1] = [(
    "mueller2024",
    include_str!("../../src/schemes/mueller2024_paper_wcsph.rs"),
)];

/// The names a block may extend.
pub fn names() -> impl Iterator<Item = &'static str> {
    SOURCES.iter().map(|s| s.0)
}

/// The parsed block `name` (`None` for a name not in the library; an error only if the
/// library's own file does not hold one well-formed `sph_scheme!` block).
pub fn block(name: &str) -> Option<Result<SchemeDef, String>> {
    let (_, text) = SOURCES.iter().find(|s| s.0 == name)?;
    Some(parse(text))
}

fn parse(text: &str) -> Result<SchemeDef, String> {
    let tokens = find_macro(text, "sph_scheme")?;
    let def: SchemeDef = syn::parse2(tokens).map_err(|e| e.to_string())?;
    if let Some(b) = def.broken.first() {
        return Err(b.error.to_string());
    }
    Ok(def)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_block_parses() {
        for name in names() {
            let def = block(name)
                .unwrap()
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(def.parent.is_none(), "{name} extends another block");
            assert!(!def.items.is_empty());
        }
        assert!(block("no_such_scheme").is_none());
    }

    /// Every library kernel parses, is named as its file says, and passes its own checks.
    #[test]
    fn every_library_kernel_lowers() {
        for name in kernel_names() {
            let item = kernel(name)
                .unwrap()
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(item.name, name);
            let mut diag = crate::diagnostics::Diagnostics::default();
            let k = crate::kernel::lower::lower(&item, &mut diag);
            assert!(k.is_some(), "{name}: {:?}", diag.messages());
        }
        assert!(kernel("no_such_kernel").is_none());
    }
}
