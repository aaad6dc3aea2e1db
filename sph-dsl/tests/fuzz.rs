//! The compiler as a library, fed the library's own `sph_scheme!` blocks with random
//! mutations (characters deleted, lines dropped or repeated, tokens replaced by others of
//! the language, the block cut short) and random sequences of the language's tokens:
//! whatever the input, `sph_dsl::compile` returns a scheme or its diagnostics, and never
//! panics (a panic in the macro is an internal compiler error in the user's editor).

use proptest::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::str::FromStr;

/// The bodies of the library's `sph_scheme!` blocks (`src/schemes/*.rs` of the `sph` crate).
fn library_blocks() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../src/schemes");
    let mut blocks = Vec::new();
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let mut rest = text.as_str();
        while let Some(start) = rest.find("sph_scheme! {") {
            let body = &rest[start + "sph_scheme! {".len()..];
            // The block ends at the first line that is a lone closing brace.
            let end = body.find("\n}").unwrap_or(body.len());
            blocks.push(body[..end].to_owned());
            rest = &body[end..];
        }
    }
    assert!(
        blocks.len() >= 8,
        "found {} blocks in {}",
        blocks.len(),
        dir.display()
    );
    blocks
}

/// Tokens of the language, for replacements and random blocks.
const VOCABULARY: [&str; 40] = [
    "rho_i",
    "rho_j",
    "u_i",
    "u_j",
    "p_i",
    "p_j",
    "m_j",
    "V_j",
    "dx_ij",
    "gradW_ij",
    "W_ij",
    "pi_ij",
    "r2_ij",
    "sum_j",
    "pow",
    "ln",
    "sqrt",
    "h",
    "d",
    "c0",
    "rho0",
    "kernel",
    "effect",
    "param",
    "rate",
    "field",
    "extends",
    "after_step",
    "(",
    ")",
    "{",
    "}",
    ";",
    ",",
    "=",
    "+",
    "*",
    "/",
    "1e308",
    "0",
];

/// Compiles `text`, if it is a token stream at all; `Err` is the panic's message.
fn compiles_or_says_why(text: &str) -> Result<(), String> {
    let Ok(tokens) = proc_macro2::TokenStream::from_str(text) else {
        return Ok(()); // not tokens: rustc would refuse it before the macro runs
    };
    catch_unwind(AssertUnwindSafe(|| {
        let _ = sph_dsl::compile(tokens);
    }))
    .map_err(|e| {
        e.downcast_ref::<String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

#[derive(Clone, Debug)]
enum Mutation {
    DeleteChars { at: usize, len: usize },
    DropLine(usize),
    RepeatLine(usize),
    Replace { token: usize, by: usize },
    Truncate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1usize..40).prop_map(|(at, len)| Mutation::DeleteChars { at, len }),
        any::<usize>().prop_map(Mutation::DropLine),
        any::<usize>().prop_map(Mutation::RepeatLine),
        (any::<usize>(), 0..VOCABULARY.len())
            .prop_map(|(token, by)| Mutation::Replace { token, by }),
        any::<usize>().prop_map(Mutation::Truncate),
    ]
}

fn apply(text: &str, m: &Mutation) -> String {
    let chars: Vec<char> = text.chars().collect();
    let lines: Vec<&str> = text.lines().collect();
    let n = chars.len().max(1);
    match *m {
        Mutation::DeleteChars { at, len } => {
            let at = at % n;
            let end = (at + len).min(chars.len());
            chars[..at].iter().chain(&chars[end..]).collect()
        }
        Mutation::DropLine(k) => {
            let k = k % lines.len().max(1);
            let kept: Vec<&str> = lines
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != k)
                .map(|(_, l)| *l)
                .collect();
            kept.join("\n")
        }
        Mutation::RepeatLine(k) => {
            let k = k % lines.len().max(1);
            let mut out: Vec<&str> = lines.clone();
            if let Some(line) = lines.get(k) {
                out.insert(k, line);
            }
            out.join("\n")
        }
        Mutation::Replace { token, by } => {
            let words: Vec<&str> = text.split_whitespace().collect();
            let k = token % words.len().max(1);
            words
                .iter()
                .enumerate()
                .map(|(i, w)| if i == k { VOCABULARY[by] } else { w })
                .collect::<Vec<_>>()
                .join(" ")
        }
        Mutation::Truncate(at) => chars[..at % n].iter().collect(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn mutated_library_blocks_never_panic_the_compiler(
        block in any::<prop::sample::Index>(),
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let blocks = library_blocks();
        let mut text = blocks[block.index(blocks.len())].clone();
        for m in &mutations {
            text = apply(&text, m);
        }
        if let Err(panic) = compiles_or_says_why(&text) {
            prop_assert!(false, "the compiler panicked ({panic}) on:\n{text}");
        }
    }

    #[test]
    fn random_token_sequences_never_panic_the_compiler(
        tokens in prop::collection::vec(0..VOCABULARY.len(), 0..60),
    ) {
        let body: Vec<&str> = tokens.iter().map(|&k| VOCABULARY[k]).collect();
        let text = format!("fuzzed {{ {} }}", body.join(" "));
        if let Err(panic) = compiles_or_says_why(&text) {
            prop_assert!(false, "the compiler panicked ({panic}) on:\n{text}");
        }
    }
}

/// The unmutated blocks compile (so the mutations start from valid input).
#[test]
fn the_library_blocks_compile_as_they_are() {
    for block in library_blocks() {
        let tokens = proc_macro2::TokenStream::from_str(&block).expect("tokens");
        assert!(
            sph_dsl::compile(tokens).is_ok(),
            "{}",
            &block[..block.len().min(200)]
        );
    }
}
