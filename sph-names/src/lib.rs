//! The "did you mean" suggester, shared by the `sph_scheme!` compiler (unknown names in a
//! block) and the runtime and program (unknown effects, kernels, scene keys): one rule, so a
//! typo is caught the same way everywhere.
//!
//! A candidate is suggested when its Damerau–Levenshtein distance to the name (insertions,
//! deletions, substitutions and swaps of neighbours, each 1) is at most `max(2, len / 4)`
//! and smaller than both lengths (so a short name is not "corrected" into an unrelated one);
//! the closest such candidate wins, the first of equals.
//!
//! ```
//! use sph_names::{did_you_mean, suggest};
//! assert_eq!(suggest("viscosty", ["viscosity", "diffusion"]), Some("viscosity"));
//! assert_eq!(suggest("xyz", ["viscosity"]), None);
//! assert_eq!(did_you_mean("rho_j", ["rho_i", "u_j"]), "; did you mean `rho_i`?");
//! ```

/// The closest of `candidates` to `name`, when close enough to be a likely typo.
pub fn suggest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (strsim::damerau_levenshtein(name, c), c))
        .filter(|&(d, c)| d <= 2.max(name.len() / 4) && d < c.len().max(name.len()))
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
}

/// `"; did you mean `x`?"`, or nothing when [`suggest`] has no candidate.
pub fn did_you_mean<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    suggest(name, candidates)
        .map(|s| format!("; did you mean `{s}`?"))
        .unwrap_or_default()
}
