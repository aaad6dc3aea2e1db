//! The per-term breakdown of an offender's rates, from [`Scheme::contributions`]: which
//! physics pushed the particle out of bounds. Terms are grouped by the field whose rate they
//! add to, the rates that move the offender's field first ([`rate_fields`]: `d(rho)/dt` for a
//! density, `d(u)/dt` for anything that moves), and sorted by magnitude within each group (a
//! NaN term counts as the largest: it is the one that blew up).

use super::report::{rate_fields, Term, Terms};
use crate::scheme::{RateContext, Scheme};

/// The terms acting on particle `i` at the state `ctx` shows.
pub(crate) fn breakdown<const D: usize>(
    scheme: &dyn Scheme<D>,
    ctx: &RateContext<'_, D>,
    i: usize,
    field: &str,
) -> Terms {
    let list = scheme.contributions(ctx, i);
    if list.is_empty() {
        return if scheme.plan().is_some() {
            Terms::NoneActive
        } else {
            Terms::HandWritten
        };
    }
    Terms::Listed(sorted(list, rate_fields(field)))
}

/// How fast the pair `(i, j)` approaches along the line between them,
/// `-(u_j - u_i) . e_ij` (negative: moving apart); `None` for a coincident or non-finite pair.
pub(crate) fn closing_speed<const D: usize>(
    p: &crate::particles::Particles<D>,
    domain: &crate::domain::Domain<D>,
    i: usize,
    j: usize,
) -> Option<f64> {
    let d = domain.delta(&p.x[i], &p.x[j]);
    let r = d.norm();
    (r > 0.0 && r.is_finite()).then(|| -(p.u[j] - p.u[i]).dot(&d) / r)
}

/// The `d(u)/dt` terms on the relative motion of the pair `(i, j)` ([`Terms::Closing`]):
/// which physics pulls the two together. Falls back to [`breakdown`] of `i` when the pair
/// has no direction (coincident) or neither particle lists a term.
pub(crate) fn pair_breakdown<const D: usize>(
    scheme: &dyn Scheme<D>,
    ctx: &RateContext<'_, D>,
    i: usize,
    j: usize,
    field: &str,
) -> Terms {
    let p = ctx.particles;
    let d = ctx.domain.delta(&p.x[i], &p.x[j]);
    let r = d.norm();
    let (at_i, at_j) = (scheme.contributions(ctx, i), scheme.contributions(ctx, j));
    if r <= 0.0 || !r.is_finite() || (at_i.is_empty() && at_j.is_empty()) {
        return breakdown(scheme, ctx, i, field);
    }
    let e = d / r;
    // Each effect once, in the order the offender lists them, then the partner's others.
    let mut effects: Vec<&str> = Vec::new();
    for c in at_i.iter().chain(&at_j).filter(|c| c.field == "u") {
        if !effects.contains(&c.effect.as_str()) {
            effects.push(&c.effect);
        }
    }
    let rate = |list: &[crate::scheme::Contribution], effect: &str| -> Vec<f64> {
        list.iter()
            .find(|c| c.field == "u" && c.effect == effect)
            .map(|c| c.value.clone())
            .unwrap_or_else(|| vec![0.0; D])
    };
    let mut terms: Vec<Term> = effects
        .iter()
        .map(|&effect| {
            let (a_i, a_j) = (rate(&at_i, effect), rate(&at_j, effect));
            let value: Vec<f64> = a_j.iter().zip(&a_i).map(|(aj, ai)| aj - ai).collect();
            let closing = -value.iter().zip(e.iter()).map(|(v, e)| v * e).sum::<f64>();
            Term {
                effect: effect.to_owned(),
                field: "u".into(),
                value,
                magnitude: closing,
            }
        })
        .collect();
    // A NaN pull counts as the strongest (it is the one that blew up); stable otherwise.
    terms.sort_by(|a, b| nan_largest(b).total_cmp(&nan_largest(a)));
    Terms::Closing(terms)
}

/// A term's magnitude for ranking, a NaN as the largest (the term that blew up).
fn nan_largest(t: &Term) -> f64 {
    if t.magnitude.is_nan() {
        f64::INFINITY
    } else {
        t.magnitude
    }
}

/// Contributions as terms, grouped by field in the order of `first` (other fields after,
/// by name), each group by magnitude.
pub(crate) fn sorted(list: Vec<crate::scheme::Contribution>, first: &[&str]) -> Vec<Term> {
    let mut terms: Vec<Term> = list
        .into_iter()
        .map(|c| Term {
            magnitude: c.magnitude(),
            effect: c.effect,
            field: c.field.into(),
            value: c.value,
        })
        .collect();
    // Stable: terms of equal magnitude keep the scheme's declaration order.
    let rank = |t: &Term| {
        first
            .iter()
            .position(|f| *f == t.field)
            .unwrap_or(first.len())
    };
    terms.sort_by(|a, b| {
        rank(a)
            .cmp(&rank(b))
            .then(a.field.cmp(&b.field))
            .then(nan_largest(b).total_cmp(&nan_largest(a)))
    });
    terms
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scheme::Contribution;

    fn c(effect: &str, field: &'static str, value: Vec<f64>) -> Contribution {
        Contribution {
            effect: effect.into(),
            field,
            value,
        }
    }

    #[test]
    fn the_offenders_field_comes_first_and_each_group_by_magnitude() {
        let list = vec![
            c("continuity", "rho", vec![1.0]),
            c("pressure", "u", vec![3.0, 4.0]),
            c("diffusion", "rho", vec![-7.0]),
            c("gravity", "u", vec![0.0, f64::NAN]),
            c("viscosity", "u", vec![0.0, 6.0]),
        ];
        let names = |terms: &[Term]| terms.iter().map(|t| t.effect.clone()).collect::<Vec<_>>();
        let by_u = sorted(list.clone(), &["u"]);
        assert_eq!(
            names(&by_u),
            [
                "gravity",
                "viscosity",
                "pressure",
                "diffusion",
                "continuity"
            ]
        );
        assert_eq!(by_u[2].magnitude, 5.0);
        let by_rho = sorted(list.clone(), &["rho", "p"]);
        assert_eq!(by_rho[0].effect, "diffusion");
        assert_eq!(by_rho[0].magnitude, 7.0);
        // An evolved pressure's terms come right after the density's.
        let mut with_p = list;
        with_p.push(c("edac", "p", vec![1e6]));
        let names_rho = names(&sorted(with_p, &["rho", "p"]));
        assert_eq!(names_rho[..3], ["diffusion", "continuity", "edac"]);
    }
}
