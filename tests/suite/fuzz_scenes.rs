//! The scene loader fed the built-in scenes with random mutations (a number replaced by 0,
//! a negative, NaN, infinity or an extreme; lines dropped, repeated or swapped; characters
//! deleted): whatever the text, `parse_scene` and `build_parsed` return a scene or an error,
//! and a scene that builds takes two steps, without a panic.

use proptest::prelude::*;
use sph::scenes::builtin::BUILTIN;
use sph::scenes::load::{build_parsed_in, parse_scene};
use sph::scenes::spec::SceneSpec;
use std::panic::{catch_unwind, AssertUnwindSafe};

const NUMBERS: [&str; 10] = [
    "0", "-1", "nan", "inf", "-inf", "1e300", "1e-300", "3", "100000", "0.5",
];

#[derive(Clone, Debug)]
enum Mutation {
    Number { at: usize, by: usize },
    DropLine(usize),
    RepeatLine(usize),
    SwapLines(usize, usize),
    DeleteChars { at: usize, len: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        3 => (any::<usize>(), 0..NUMBERS.len()).prop_map(|(at, by)| Mutation::Number { at, by }),
        1 => any::<usize>().prop_map(Mutation::DropLine),
        1 => any::<usize>().prop_map(Mutation::RepeatLine),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        1 => (any::<usize>(), 1usize..20).prop_map(|(at, len)| Mutation::DeleteChars { at, len }),
    ]
}

/// Byte ranges of the numbers in `text` (digits with their sign, point and exponent).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut k = 0;
    while k < b.len() {
        let starts = b[k].is_ascii_digit()
            && (k == 0 || !(b[k - 1].is_ascii_alphanumeric() || b[k - 1] == b'_'));
        if starts {
            let start = if k > 0 && b[k - 1] == b'-' { k - 1 } else { k };
            let mut end = k;
            while end < b.len() && (b[end].is_ascii_digit() || b".eE-+".contains(&b[end])) {
                end += 1;
            }
            out.push((start, end));
            k = end;
        } else {
            k += 1;
        }
    }
    out
}

fn apply(text: &str, m: &Mutation) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let line = |k: usize| k % lines.len().max(1);
    match *m {
        Mutation::Number { at, by } => {
            let found = numbers(text);
            match found.get(at % found.len().max(1)) {
                Some(&(a, b)) => format!("{}{}{}", &text[..a], NUMBERS[by], &text[b..]),
                None => text.to_owned(),
            }
        }
        Mutation::DropLine(k) => {
            let k = line(k);
            let kept: Vec<&str> = lines
                .iter()
                .enumerate()
                .filter(|(i, _)| *i != k)
                .map(|(_, l)| *l)
                .collect();
            kept.join("\n")
        }
        Mutation::RepeatLine(k) => {
            let mut out = lines.clone();
            if let Some(l) = lines.get(line(k)) {
                out.insert(line(k), l);
            }
            out.join("\n")
        }
        Mutation::SwapLines(a, b) => {
            let mut out = lines.clone();
            if !out.is_empty() {
                out.swap(line(a), line(b));
            }
            out.join("\n")
        }
        Mutation::DeleteChars { at, len } => {
            let chars: Vec<char> = text.chars().collect();
            let at = at % chars.len().max(1);
            let end = (at + len).min(chars.len());
            chars[..at].iter().chain(&chars[end..]).collect()
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn mutated_scenes_are_built_or_refused_without_a_panic(
        scene in any::<prop::sample::Index>(),
        mutations in prop::collection::vec(mutation(), 1..4),
    ) {
        let (name, text) = BUILTIN[scene.index(BUILTIN.len())];
        let mut text = text.to_owned();
        for m in &mutations {
            text = apply(&text, m);
        }
        let origin = format!("{name}.toml");
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            let Ok(mut spec) = parse_scene(&text, &origin) else { return };
            // Bounded, so that a mutated resolution is refused rather than built for minutes,
            // and a mutation that makes every particle a neighbour of every other holds
            // 6000^2 pairs, not 20000^2: at 20 000 one random case of a suite run on a
            // 23 GB machine was killed for memory (24 GB). 6000 builds every 2D built-in
            // scene (the largest has 5024 particles) and `poiseuille_3d`.
            spec.run.max_particles = Some(6_000);
            match spec.dimension {
                3 => build_and_step::<3>(&spec, &text, &origin),
                _ => build_and_step::<2>(&spec, &text, &origin),
            }
        }));
        prop_assert!(outcome.is_ok(), "a panic on the mutated `{name}`:\n{text}");
    }
}

/// Builds the scene in `D` dimensions and, if it builds, takes two steps (either may fail).
fn build_and_step<const D: usize>(spec: &SceneSpec, text: &str, origin: &str) {
    if let Ok(mut scene) = build_parsed_in::<D>(spec, text, origin) {
        for _ in 0..2 {
            if scene.sim.step().is_err() {
                break;
            }
        }
    }
}

/// The mutation of numbers finds the scenes' numbers (so it changes something).
#[test]
fn the_number_mutation_replaces_a_number() {
    let text = "resolution = 40\nx = [-1.5e-3, 2]\nname_2 = 7\n";
    assert_eq!(numbers(text).len(), 4);
    let changed = apply(text, &Mutation::Number { at: 1, by: 2 });
    assert_eq!(changed, "resolution = 40\nx = [nan, 2]\nname_2 = 7\n");
}
