//! `scheme B extends A { ... }`: a block built on a library block ([`crate::library`]),
//! resolved into one ordinary block before anything is checked, so that an extended scheme
//! compiles exactly as the block written out in full would.
//!
//! The child's items apply to the parent's, in this order:
//!
//! 1. `remove: a, b;` drops the parent's effects (every term tagged with the name),
//!    parameters, fields (with their equations) and pair values of those names, and the names
//!    from `always`, `exclusive`, `specialise` and `reproduces` (an `exclusive` left with one
//!    effect, an `always` or `reproduces` left empty, a `reproduces` of a removed field, go).
//!    A name the parent does not have is an error on it.
//!    A removed parameter that the parent's `limit` reads is an error unless the child gives
//!    that limit anew.
//! 2. An item that redefines one of the parent's — the kernel, a parameter or field
//!    declaration, a pair value, an equation, the drift, the terms of an effect, a `limit`
//!    of the same kind, `conserves`, a `reproduces` of the same order and field — takes its
//!    place: the child's first term of an effect replaces all of the parent's terms of that
//!    effect (on any rate), and its further terms of the effect follow it.
//! 3. Everything else is added after the parent's items, in the child's order; `always`,
//!    `exclusive` and `specialise` items are added to the parent's.
//!
//! The resolved block has the child's name, visibility and documentation.

use crate::diagnostics::{did_you_mean, Diagnostics};
use crate::library;
use crate::syntax::{Decl, Item, SchemeDef};
use syn::Ident;

/// `def` with its parent's items merged in (unchanged when it extends nothing); `None` after
/// an error (reported in `diag`).
pub fn resolve(def: SchemeDef, diag: &mut Diagnostics) -> Option<SchemeDef> {
    resolve_below(def, diag, &mut Vec::new())
}

/// [`resolve`] for a block whose descendants being resolved are `chain` (library names, the
/// nearest last): a parent that extends another is resolved first, and a library block that
/// extends itself through others is an error naming the cycle.
fn resolve_below(
    def: SchemeDef,
    diag: &mut Diagnostics,
    chain: &mut Vec<String>,
) -> Option<SchemeDef> {
    let Some(parent_name) = def.parent.clone() else {
        let mut def = def;
        let mut ok = true;
        for item in &def.items {
            if let Item::Remove(names) = item {
                diag.error(
                    names[0].span(),
                    "`remove:` leaves out a parent's items: it needs `scheme Name extends LIBRARY_SCHEME { ... }`",
                );
                ok = false;
            }
        }
        def.items.retain(|i| !matches!(i, Item::Remove(_)));
        return ok.then_some(def);
    };
    let s = parent_name.to_string();
    let parent = match library::block(&s) {
        None => {
            let hint = did_you_mean(&s, library::names());
            let list = library::names().collect::<Vec<_>>().join(", ");
            diag.error(
                parent_name.span(),
                format!("no library scheme `{s}` to extend{hint} (a block may extend: {list})"),
            );
            return None;
        }
        Some(Err(e)) => {
            diag.error(
                parent_name.span(),
                format!("the library block `{s}` does not parse: {e}"),
            );
            return None;
        }
        Some(Ok(p)) => p,
    };
    if chain.contains(&s) {
        chain.push(s);
        diag.error(
            parent_name.span(),
            format!(
                "the library's blocks extend each other in a cycle: {}",
                chain.join(" extends ")
            ),
        );
        return None;
    }
    let parent = if parent.parent.is_some() {
        chain.push(s.clone());
        let resolved = resolve_below(parent, diag, chain);
        chain.pop();
        resolved?
    } else {
        parent
    };
    let declared: Vec<String> = def
        .items
        .iter()
        .filter_map(|i| match i {
            Item::Params(ds) => Some(ds.iter().map(|d| d.name.to_string())),
            _ => None,
        })
        .flatten()
        .collect();
    let items = merge(parent.items, def.items, &s, diag)?;
    let inherited: Vec<String> = items
        .iter()
        .filter_map(|i| match i {
            Item::Params(ds) => Some(ds.iter().map(|d| d.name.to_string())),
            _ => None,
        })
        .flatten()
        .filter(|n| !declared.contains(n))
        .collect();
    Some(SchemeDef {
        attrs: def.attrs,
        vis: def.vis,
        name: def.name,
        parent: None,
        inherited: Some((parent_name, inherited)),
        items,
        broken: def.broken,
    })
}

/// The effect a term belongs to.
fn effect_of(item: &Item) -> Option<&Ident> {
    match item {
        Item::Rate { effect, .. } | Item::AfterStep { effect, .. } => effect.as_ref(),
        _ => None,
    }
}

/// Whether `a` and `b` define the same thing (the child's `b` then replaces the parent's `a`).
fn same_definition(a: &Item, b: &Item) -> bool {
    match (a, b) {
        (Item::Kernel { .. }, Item::Kernel { .. }) | (Item::Drift { .. }, Item::Drift { .. }) => {
            true
        }
        (Item::Pair { name: x, .. }, Item::Pair { name: y, .. }) => x == y,
        (Item::KernelItem(x), Item::KernelItem(y)) => x.name == y.name,
        (Item::Equation { target: x, .. }, Item::Equation { target: y, .. }) => x == y,
        (Item::Conserves(_), Item::Conserves(_))
        | (Item::Dimensions { .. }, Item::Dimensions { .. }) => true,
        (Item::Limit { kind: x, .. }, Item::Limit { kind: y, .. }) => x == y,
        (
            Item::Reproduces {
                order: o1,
                field: f1,
                ..
            },
            Item::Reproduces {
                order: o2,
                field: f2,
                ..
            },
        ) => o1 == o2 && f1 == f2,
        _ => false,
    }
}

fn merge(
    mut items: Vec<Item>,
    child: Vec<Item>,
    parent: &str,
    diag: &mut Diagnostics,
) -> Option<Vec<Item>> {
    let mut ok = true;
    // 1. Removals.
    for name in child
        .iter()
        .filter_map(|i| match i {
            Item::Remove(names) => Some(names),
            _ => None,
        })
        .flatten()
    {
        let s = name.to_string();
        let mut found = false;
        items.retain_mut(|item| match item {
            Item::Rate {
                effect: Some(e), ..
            }
            | Item::AfterStep {
                effect: Some(e), ..
            } if *e == s => {
                found = true;
                false
            }
            Item::Pair { name, .. } if *name == s => {
                found = true;
                false
            }
            Item::Equation { target, .. } if *target == s => false,
            Item::Params(ds) | Item::Fields(ds) => {
                let before = ds.len();
                ds.retain(|d| d.name != s);
                found |= ds.len() < before;
                !ds.is_empty()
            }
            Item::Always(names) | Item::Exclusive(names) => {
                names.retain(|n| *n != s);
                true
            }
            Item::Specialise(sets) => {
                for set in sets.iter_mut() {
                    set.0.retain(|n| *n != s);
                }
                true
            }
            // A claim about a removed field goes; a removed effect leaves its list.
            Item::Reproduces { field, .. } if *field == s => false,
            Item::Reproduces { effects, .. } => {
                effects.retain(|n| *n != s);
                true
            }
            _ => true,
        });
        if !found {
            let mut known: Vec<String> = Vec::new();
            for item in &items {
                match item {
                    Item::Params(ds) | Item::Fields(ds) => {
                        known.extend(ds.iter().map(|d| d.name.to_string()))
                    }
                    Item::Pair { name, .. } => known.push(name.to_string()),
                    other => known.extend(effect_of(other).map(|e| e.to_string())),
                }
            }
            let hint = did_you_mean(&s, known.iter().map(|k| k.as_str()));
            diag.error(
                name.span(),
                format!("`remove: {s}`: `{parent}` has no effect, parameter, field or pair value `{s}`{hint}"),
            );
            ok = false;
        }
    }
    // An inherited time-step limit must not read what was removed, unless the child gives
    // its own.
    for name in child
        .iter()
        .filter_map(|i| match i {
            Item::Remove(names) => Some(names),
            _ => None,
        })
        .flatten()
    {
        for item in &items {
            let Item::Limit { kind, expr } = item else {
                continue;
            };
            let mut reads = false;
            expr.for_each_name(&mut |n| reads |= n == name);
            let replaced = child
                .iter()
                .any(|c| matches!(c, Item::Limit { kind: k, .. } if k == kind));
            if reads && !replaced {
                diag.error(
                    name.span(),
                    format!("`{parent}`'s time-step limit `limit {kind}: {expr};` reads `{name}`: give this block its own `limit {kind}: ...;`"),
                );
                ok = false;
            }
        }
    }
    items.retain(|item| match item {
        Item::Always(names) => !names.is_empty(),
        Item::Exclusive(names) => names.len() >= 2,
        Item::Reproduces { effects, .. } => !effects.is_empty(),
        _ => true,
    });
    // 2 and 3. Replacements in place, additions at the end.
    let mut replaced: Vec<String> = Vec::new();
    let mut given: Vec<Item> = Vec::new();
    for item in child {
        match &item {
            Item::Remove(_) => {}
            Item::Params(ds) | Item::Fields(ds) => {
                let fields = matches!(item, Item::Fields(_));
                let mut added: Vec<Decl> = Vec::new();
                for d in ds {
                    let slot = items.iter_mut().find_map(|i| match i {
                        Item::Params(ps) if !fields => ps.iter_mut().find(|p| p.name == d.name),
                        Item::Fields(ps) if fields => ps.iter_mut().find(|p| p.name == d.name),
                        _ => None,
                    });
                    match slot {
                        Some(p) => *p = d.clone(),
                        None => added.push(d.clone()),
                    }
                }
                if !added.is_empty() {
                    items.push(if fields {
                        Item::Fields(added)
                    } else {
                        Item::Params(added)
                    });
                }
            }
            _ => {
                if let Some(e) = effect_of(&item).map(|e| e.to_string()) {
                    let positions: Vec<usize> = (0..items.len())
                        .filter(|&k| effect_of(&items[k]).is_some_and(|x| *x == e))
                        .collect();
                    if let Some(&last) = positions.last() {
                        if replaced.contains(&e) {
                            // A further term of an effect this block redefines: after its others.
                            items.insert(last + 1, item);
                        } else {
                            // The first: in place of all the parent's terms of the effect.
                            let first = positions[0];
                            for &k in positions.iter().rev() {
                                items.remove(k);
                            }
                            items.insert(first, item);
                            replaced.push(e);
                        }
                        continue;
                    }
                    replaced.push(e);
                    items.push(item);
                    continue;
                }
                // A definition the child gives twice replaces the parent's once; the second
                // is added, for the check to report as given twice.
                let again = given.iter().any(|g| same_definition(g, &item));
                given.push(item.clone());
                match items.iter().position(|p| same_definition(p, &item)) {
                    Some(k) if !again => items[k] = item,
                    _ => items.push(item),
                }
            }
        }
    }
    ok.then_some(items)
}
