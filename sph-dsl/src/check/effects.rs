//! Effects: the names a block tags its terms with (`effect NAME: d(u)/dt += ...`), which a
//! run switches on and off. An effect adds at most one term to each rate, and a scheme has at
//! most 64 (an effect set is a bit mask). `always:` names effects that cannot be switched
//! off; `exclusive:` a group of alternatives of which at most one is on (an always-on effect
//! cannot be one); `specialise:` the effect sets compiled into specialised code (see
//! [`crate::plan`]), none of which may switch on two alternatives of one group.

use super::checked::{EffectDecl, Effects, RateTerm};
use super::expr::Checker;
use super::typed::{TKind, Typed};
use crate::builtins::{Func, Storage};
use crate::diagnostics::{did_you_mean, Diagnostics};
use crate::plan::MAX_VARIANTS;
use crate::syntax::{Item, SchemeDef};
use syn::Ident;

/// Records that effect `effect` adds a term to `rate`; a second term of the same effect on the
/// same rate is an error on the effect's name (false: the term is dropped).
pub(super) fn once_per_rate(
    c: &mut Checker<'_>,
    seen: &mut Vec<(String, String)>,
    effect: &Ident,
    rate: &str,
) -> bool {
    let key = (effect.to_string(), rate.to_owned());
    if seen.contains(&key) {
        c.diag.error(
            effect.span(),
            format!(
                "effect `{effect}` already adds a term to {rate}: a second would be summed with it (write the effect's terms as one, or give this one its own name)"
            ),
        );
        return false;
    }
    seen.push(key);
    true
}

/// Collects the effects the block names on its terms (rate terms first, then `after_step`
/// updates) and checks `always`, `exclusive` and `specialise`. An effect whose term has an
/// error still exists, so naming it elsewhere adds no error of its own.
pub(super) fn check_effects(c: &mut Checker<'_>, def: &SchemeDef) -> Effects {
    let mut effects = Effects::default();
    let rate_effects = def.items.iter().filter_map(|item| match item {
        Item::Rate { effect, .. } => effect.as_ref(),
        _ => None,
    });
    let update_effects = def.items.iter().filter_map(|item| match item {
        Item::AfterStep { effect, .. } => effect.as_ref(),
        _ => None,
    });
    for e in rate_effects.chain(update_effects) {
        let e = e.to_string();
        if effects.index(&e).is_none() {
            effects.decls.push(EffectDecl {
                name: e,
                always: false,
            });
        }
    }
    if effects.decls.len() > 64 {
        c.diag
            .error(def.name.span(), "more than 64 effects in one scheme");
        return effects;
    }
    let names: Vec<String> = effects.decls.iter().map(|d| d.name.clone()).collect();
    let lookup = |c: &mut Checker<'_>, id: &Ident| -> Option<usize> {
        let s = id.to_string();
        let k = names.iter().position(|n| *n == s);
        if k.is_none() && !def.broken_mentions(&s, &["effect"]) {
            let hint = did_you_mean(&s, names.iter().map(|n| n.as_str()));
            let list = if names.is_empty() {
                "this scheme has no effects: tag a term with `effect NAME: d(...)/dt += ...`"
                    .to_string()
            } else {
                format!("this scheme's effects: {}", names.join(", "))
            };
            c.diag.error(
                id.span(),
                format!("no effect `{s}` in this scheme{hint} ({list})"),
            );
        }
        k
    };
    let mut always = Vec::new();
    for item in &def.items {
        if let Item::Always(ids) = item {
            for id in ids {
                if let Some(k) = lookup(c, id) {
                    effects.decls[k].always = true;
                    always.push(k);
                }
            }
        }
    }
    for item in &def.items {
        if let Item::Exclusive(ids) = item {
            let mut group = Vec::new();
            for id in ids {
                let Some(k) = lookup(c, id) else { continue };
                if always.contains(&k) {
                    c.diag.error(
                        id.span(),
                        format!("`{id}` is always on, so it cannot be one of several alternatives"),
                    );
                } else if !group.contains(&k) {
                    group.push(k);
                }
            }
            if group.len() > 1 {
                effects.exclusive.push(group);
            }
        }
    }
    for item in &def.items {
        if let Item::Specialise(sets) = item {
            let mut all = effects.specialise.take().unwrap_or_default();
            for (ids, span) in sets {
                let set: Vec<usize> = ids.iter().filter_map(|id| lookup(c, id)).collect();
                let mask = set.iter().fold(0u64, |m, &k| m | (1 << k));
                if effects.contradicts(mask) {
                    c.diag.error(
                        *span,
                        "this set switches on two alternatives of one `exclusive` group",
                    );
                }
                all.push(set);
            }
            effects.specialise = Some(all);
        }
    }
    effects
}

/// Without `specialise:`, every valid combination of the switchable pair-level effects is
/// compiled into its own code ([`crate::plan`]): an error on the scheme's name when there are
/// more than [`MAX_VARIANTS`]. An effect is pair-level when one of its terms has a `sum_j`;
/// always-on effects, per-row effects (a body force) and effects of `after_step` updates only
/// are in every combination and do not multiply them.
pub(super) fn check_variant_count(
    diag: &mut Diagnostics,
    def: &SchemeDef,
    effects: &Effects,
    terms: &[&RateTerm],
    pairs: &[(Ident, Typed)],
) {
    if effects.specialise.is_some() {
        return;
    }
    let mut free = Vec::new();
    for (k, d) in effects.decls.iter().enumerate() {
        let own: Vec<&&RateTerm> = terms
            .iter()
            .filter(|t| t.effect.as_deref() == Some(&d.name))
            .collect();
        let pair_level = own.iter().any(|t| {
            t.expr
                .any(pairs, &|n| matches!(n, TKind::Call(Func::SumJ, _)))
        });
        let only_after_step = !own.is_empty() && own.iter().all(|t| t.field == Storage::X);
        if !d.always && pair_level && !only_after_step {
            free.push(k);
        }
    }
    let valid = effects.combinations(0, &free).map(|sets| sets.len());
    if valid.is_some_and(|n| n <= MAX_VARIANTS) {
        return;
    }
    let names: Vec<&str> = free
        .iter()
        .map(|&k| effects.decls[k].name.as_str())
        .collect();
    diag.error(
        def.name.span(),
        format!(
            "the switchable pair effects ({}) combine in more than {MAX_VARIANTS} ways: name the sets to compile with `specialise: [{}], [];` (other sets run a generic variant)",
            names.join(", "),
            names.first().copied().unwrap_or("")
        ),
    );
}
