//! Two schemes compared term by term: for every effect both have, the largest relative
//! difference of its contribution to each rate, on the random sets of [`super::DEFAULT_SETS`]
//! (walls and periodic) with a body force the caller states. The per-effect table a user
//! would otherwise build by hand to see where a variant departs from a library scheme.

use super::{context, prepare, random_set, RandomSet};
use sph_runtime::{Contribution, Scheme, Vector};
use std::fmt;

/// One effect's difference on one rate.
#[derive(Clone, Debug, PartialEq)]
pub struct TermDifference {
    pub effect: String,
    /// `"rho"`, `"p"` or `"u"`.
    pub field: &'static str,
    /// `max_i |a_i - b_i| / max_i |a_i|` over the fluid particles of every set.
    pub difference: f64,
}

/// The table of [`compare_terms`]: the shared effects' differences, and each scheme's
/// effects that the other lacks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TermTable {
    /// The two kernels, when they differ (then every kernel sum differs too).
    pub kernels: Option<(String, String)>,
    pub rows: Vec<TermDifference>,
    pub only_first: Vec<String>,
    pub only_second: Vec<String>,
}

impl TermTable {
    /// The difference of `effect` on `field`, if both schemes have it.
    pub fn difference(&self, effect: &str, field: &str) -> Option<f64> {
        self.rows
            .iter()
            .find(|r| r.effect == effect && r.field == field)
            .map(|r| r.difference)
    }
}

impl fmt::Display for TermTable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some((a, b)) = &self.kernels {
            writeln!(f, "  (the kernels differ: {a} and {b})")?;
        }
        writeln!(
            f,
            "  {:<22} {:<10} largest relative difference",
            "effect", "rate"
        )?;
        for r in &self.rows {
            let rate = format!("d({})/dt", r.field);
            writeln!(f, "  {:<22} {rate:<10} {:.3e}", r.effect, r.difference)?;
        }
        if !self.only_first.is_empty() {
            writeln!(f, "  only in the first: {}", self.only_first.join(", "))?;
        }
        if !self.only_second.is_empty() {
            writeln!(f, "  only in the second: {}", self.only_second.join(", "))?;
        }
        Ok(())
    }
}

/// Every fluid particle's terms (by effect and field) of `scheme` on `set`.
fn terms<const D: usize>(
    scheme: &dyn Scheme<D>,
    set: RandomSet,
    dx: f64,
    rho0: f64,
    body_force: Vector<D>,
) -> Vec<Vec<Contribution>> {
    let (mut p, domain) = random_set::<D>(set.sized_for(D), dx, rho0);
    let pairs = prepare(scheme, &mut p, &domain);
    let ctx = context(&p, &pairs, &domain, body_force, false, dx);
    p.fluid().map(|i| scheme.contributions(&ctx, i)).collect()
}

/// Compares `a` with `b` effect by effect on `sets` ([`RandomSet::sized_for`] `D`) at
/// spacing `dx` in `D` dimensions with
/// body force `body_force` (each at its own equation of state; the density field is shared,
/// at `a`'s `rho0`). A term of one effect that the other scheme splits differently shows as a
/// difference of that effect, and an effect only one has is listed apart.
pub fn compare_terms<const D: usize>(
    a: &dyn Scheme<D>,
    b: &dyn Scheme<D>,
    sets: &[RandomSet],
    dx: f64,
    body_force: Vector<D>,
) -> TermTable {
    let mut table = TermTable::default();
    let (ka, kb) = (a.kernel().choice(), b.kernel().choice());
    if ka != kb {
        table.kernels = Some((ka.label(), kb.label()));
    }
    // (effect, field) -> (largest difference, largest magnitude)
    let mut acc: Vec<(String, &'static str, f64, f64)> = Vec::new();
    let mut names_a: Vec<(String, &'static str)> = Vec::new();
    let mut names_b: Vec<(String, &'static str)> = Vec::new();
    for &set in sets {
        let (ta, tb) = (
            terms(a, set, dx, a.rho0(), body_force),
            terms(b, set, dx, a.rho0(), body_force),
        );
        for (ra, rb) in ta.iter().zip(&tb) {
            for t in ra {
                let key = (t.effect.clone(), t.field);
                if !names_a.contains(&key) {
                    names_a.push(key);
                }
                let Some(u) = rb
                    .iter()
                    .find(|u| u.effect == t.effect && u.field == t.field)
                else {
                    continue;
                };
                let diff = t
                    .value
                    .iter()
                    .zip(&u.value)
                    .map(|(x, y)| (x - y).powi(2))
                    .sum::<f64>()
                    .sqrt();
                match acc.iter_mut().find(|e| e.0 == t.effect && e.1 == t.field) {
                    Some(e) => {
                        e.2 = e.2.max(diff);
                        e.3 = e.3.max(t.magnitude());
                    }
                    None => acc.push((t.effect.clone(), t.field, diff, t.magnitude())),
                }
            }
            for u in rb {
                let key = (u.effect.clone(), u.field);
                if !names_b.contains(&key) {
                    names_b.push(key);
                }
            }
        }
    }
    table.rows = acc
        .into_iter()
        .map(|(effect, field, diff, scale)| TermDifference {
            effect,
            field,
            difference: if scale > 0.0 { diff / scale } else { diff },
        })
        .collect();
    let label = |k: &(String, &'static str)| format!("{} (d({})/dt)", k.0, k.1);
    table.only_first = names_a
        .iter()
        .filter(|k| !names_b.contains(k))
        .map(label)
        .collect();
    table.only_second = names_b
        .iter()
        .filter(|k| !names_a.contains(k))
        .map(label)
        .collect();
    table
}
