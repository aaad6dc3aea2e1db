//! The library the compiler knows, read from the `sph` crate's files when this compiler is
//! built, so that each block and kernel is written once: there.
//!
//! - **Schemes** (`src/schemes/`): every file but `mod.rs` holds one `sph_scheme!` block and
//!   one `library_scheme! { name: "...", summary: "..." }` item giving the name scenes and
//!   `extends` use. Any of them can be extended (`scheme Mine extends crespo2015 { ... }`),
//!   also one that itself extends another. A change to one of these files rebuilds the compiler
//!   as well as the library.
//! - **Kernels** (`src/kernels/`): every file but `mod.rs` holds one `sph_kernel!` item named
//!   as its file, so that a block can name one (`kernel: wendland_c4;`) and the compiler knows
//!   its support and form.
//!
//! Both folders are listed by this crate's build script: a new scheme or kernel is one new
//! file, and the `sph` crate's build script reads the same listing ([`schemes`],
//! [`kernel_names`]) to declare the modules.

use crate::kernel::KernelItem;
use crate::syntax::SchemeDef;
use std::sync::OnceLock;

include!(concat!(env!("OUT_DIR"), "/library_sources.rs"));

/// A library file that does not hold what it should: one well-formed `sph_scheme!` block and
/// `library_scheme!` entry (a scheme), or one `sph_kernel!` item (a kernel).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{file}: {message}")]
pub struct LibraryError {
    /// The file, from the `sph` crate's root: `src/schemes/crespo2015.rs`.
    pub file: String,
    /// What is wrong with it.
    pub message: String,
}

impl LibraryError {
    fn in_folder(folder: &str, name: &str, message: String) -> Self {
        Self {
            file: format!("src/{folder}/{name}.rs"),
            message,
        }
    }
}

/// The names of the library's kernels.
pub fn kernel_names() -> impl Iterator<Item = &'static str> {
    KERNEL_SOURCES.iter().map(|s| s.0)
}

/// The library kernel `name`, parsed (`None` for a name not in the library).
pub fn kernel(name: &str) -> Option<Result<KernelItem, LibraryError>> {
    let (_, text) = KERNEL_SOURCES.iter().find(|s| s.0 == name)?;
    Some(
        find_macro(text, "sph_kernel")
            .and_then(|tokens| syn::parse2::<KernelItem>(tokens).map_err(|e| e.to_string()))
            .map_err(|e| LibraryError::in_folder("kernels", name, e)),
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

/// One library scheme: its file and what the file's `library_scheme!` item and block say.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SchemeEntry {
    /// The file's name without `.rs` (the module's name).
    pub file: &'static str,
    /// The name scenes give in `[scheme] name` and blocks in `extends`.
    pub name: String,
    /// The block's type name (`Crespo2015`; its parameters are `Crespo2015Params`).
    pub scheme: String,
    /// The paper it implements, in a few words.
    pub summary: String,
    /// The library scheme its block extends, if any.
    pub extends: Option<String>,
}

/// Every library scheme, in the order of their files' names; an error names the file whose
/// block or entry is malformed.
pub fn schemes() -> Result<&'static [SchemeEntry], LibraryError> {
    static ENTRIES: OnceLock<Result<Vec<SchemeEntry>, LibraryError>> = OnceLock::new();
    ENTRIES
        .get_or_init(|| {
            SCHEME_SOURCES
                .iter()
                .map(|(file, text)| {
                    entry(file, text).map_err(|e| LibraryError::in_folder("schemes", file, e))
                })
                .collect()
        })
        .as_deref()
        .map_err(Clone::clone)
}

fn entry(file: &'static str, text: &str) -> Result<SchemeEntry, String> {
    let def = parse(text)?;
    let tokens = find_macro(text, "library_scheme")?;
    let (mut name, mut summary) = (None, None);
    let pairs = syn::parse::Parser::parse2(
        |input: syn::parse::ParseStream| {
            let mut pairs = Vec::new();
            while !input.is_empty() {
                let key: syn::Ident = input.parse()?;
                input.parse::<syn::Token![:]>()?;
                let value: syn::LitStr = input.parse()?;
                pairs.push((key.to_string(), value.value()));
                if !input.is_empty() {
                    input.parse::<syn::Token![,]>()?;
                }
            }
            Ok(pairs)
        },
        tokens,
    )
    .map_err(|e| format!("`library_scheme!`: {e} (it reads `name: \"...\", summary: \"...\"`)"))?;
    for (key, value) in pairs {
        match key.as_str() {
            "name" => name = Some(value),
            "summary" => summary = Some(value),
            _ => {
                return Err(format!(
                    "`library_scheme!` takes `name` and `summary`, not `{key}`"
                ))
            }
        }
    }
    Ok(SchemeEntry {
        file,
        name: name.ok_or("`library_scheme!` has no `name`")?,
        scheme: def.name.to_string(),
        summary: summary.ok_or("`library_scheme!` has no `summary`")?,
        extends: def.parent.as_ref().map(|p| p.to_string()),
    })
}

/// The names a block may extend (every library scheme's; none if the library is malformed).
pub fn names() -> impl Iterator<Item = &'static str> {
    schemes()
        .unwrap_or_default()
        .iter()
        .map(|e| e.name.as_str())
}

/// The parsed block `name` (`None` for a name not in the library; an error only if the
/// library's own file does not hold one well-formed `sph_scheme!` block and entry).
pub fn block(name: &str) -> Option<Result<SchemeDef, LibraryError>> {
    let entries = match schemes() {
        Ok(e) => e,
        Err(e) => return Some(Err(e)),
    };
    let entry = entries.iter().find(|e| e.name == name)?;
    let (file, text) = SCHEME_SOURCES.iter().find(|s| s.0 == entry.file)?;
    Some(parse(text).map_err(|e| LibraryError::in_folder("schemes", file, e)))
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
        let entries = schemes().unwrap();
        assert_eq!(entries.len(), SCHEME_SOURCES.len());
        for e in entries {
            let def = block(&e.name)
                .unwrap()
                .unwrap_or_else(|err| panic!("{}: {err}", e.name));
            assert_eq!(def.name, e.scheme.as_str());
            assert!(!def.items.is_empty());
            // A parent is itself a library scheme.
            if let Some(parent) = &e.extends {
                assert!(names().any(|n| n == parent), "{} extends {parent}", e.name);
            }
        }
        assert!(names().any(|n| n == "mueller2024"));
        assert!(block("no_such_scheme").is_none());
    }

    #[test]
    fn an_entry_needs_a_name_and_a_summary() {
        let block = "sph_scheme! { pub scheme A { kernel: wendland_c2; } }\n";
        let ok = format!("{block}library_scheme! {{ name: \"a\", summary: \"the A scheme\" }}");
        let e = entry("a_file", &ok).unwrap();
        assert_eq!((e.name.as_str(), e.scheme.as_str()), ("a", "A"));
        assert_eq!(e.summary, "the A scheme");
        let no_summary = format!("{block}library_scheme! {{ name: \"a\" }}");
        assert!(entry("a_file", &no_summary)
            .unwrap_err()
            .contains("summary"));
        let not_a_string = format!("{block}library_scheme! {{ name: a, summary: \"s\" }}");
        assert!(entry("a_file", &not_a_string)
            .unwrap_err()
            .contains("string literal"));
        assert!(entry("a_file", block)
            .unwrap_err()
            .contains("library_scheme"));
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
