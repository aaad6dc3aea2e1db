//! The library blocks a scheme may build on with `extends`, read from the paper-named files
//! of the `sph` crate (`src/schemes/`) when this compiler is built, so that each block is
//! written once: there, as the `sph_scheme!` invocation that defines the library's type.
//!
//! Only the blocks others extend are listed (today the paper's, `mueller2024`): a change to
//! one of these files rebuilds the compiler as well as the library.

use crate::syntax::SchemeDef;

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
    let file = syn::parse_file(text).map_err(|e| e.to_string())?;
    let mac = file
        .items
        .iter()
        .find_map(|item| match item {
            syn::Item::Macro(m)
                if m.mac
                    .path
                    .segments
                    .last()
                    .is_some_and(|s| s.ident == "sph_scheme") =>
            {
                Some(&m.mac)
            }
            _ => None,
        })
        .ok_or("no `sph_scheme!` block in the file")?;
    let def: SchemeDef = syn::parse2(mac.tokens.clone()).map_err(|e| e.to_string())?;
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
}
