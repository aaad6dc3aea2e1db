//! The consistency a block claims (`reproduces: ORDER(FIELD) in EFFECTS;`), checked on a
//! jittered particle set: each listed effect must be exact for that field.
//!
//! | order | state | exact means | measured |
//! |---|---|---|---|
//! | `constant` | the periodic random set, the field one value everywhere | the term is zero | `max_i |a_i|` |
//! | `linear` | a free patch of fluid, the field `f0 + G (x - c)` | the term is the same at every particle with a full neighbourhood (zero for a second-derivative term) | `max_i |a_i - mean a|` over particles two supports inside the patch |
//!
//! The other fields are uniform: density `1.01 rho0` (pressure from the equation of state, or
//! `p0 = c0^2 rho0 / 100` where the scheme evolves `p`), velocity zero. Each measure is
//! divided by the same effect's `max_i |a_i|` on the same positions with the random set's
//! fields (velocities of order 1 m/s, densities within 2% of `rho0`): the size an inexact term
//! has, so that an exact one reads round-off (about 1e-15) and an inexact one order 1e-2 to 1.
//!
//! What this shows, for the paper's forms: a difference `(f_j - f_i)` makes a term zero for a
//! constant `f` on any arrangement (continuity in `u`, Molteni–Colagrossi diffusion in `rho`),
//! the sum `(p_i + p_j)` does not (`sum_j gradW_ij V_j` vanishes only on a regular lattice),
//! and Antuono's renormalised correction makes the δ-SPH diffusion vanish for a linear `rho`,
//! which is what keeps it from diffusing a hydrostatic column.

use super::properties::{lists, rebuild, Lists, Property, ROUND_OFF};
use super::{context, prepare, random_set, RandomSet};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::{Consistency, Domain, FieldOrder, Particles, Scheme, Vector2};

/// Per effect of `effects`, the values of its contributions at each row of `rows`, flattened
/// (density and velocity components in order), at the state `p` with its pair list, fields
/// and pressures prepared (and `evolved_p` applied after).
fn values(
    scheme: &dyn Scheme<2>,
    mut p: Particles<2>,
    domain: &Domain<2>,
    evolved_p: Option<&dyn Fn(&mut Particles<2>)>,
    rows: &[usize],
    effects: &[&str],
    dx: f64,
) -> Vec<Vec<Vec<f64>>> {
    let pairs = prepare(scheme, &mut p, domain);
    if let Some(set) = evolved_p {
        set(&mut p);
    }
    let ctx = context(&p, &pairs, domain, Vector2::zeros(), false, dx);
    let mut out = vec![vec![Vec::new(); rows.len()]; effects.len()];
    for (r, &i) in rows.iter().enumerate() {
        for t in scheme.contributions(&ctx, i) {
            if let Some(k) = effects.iter().position(|e| *e == t.effect) {
                out[k][r].extend(&t.value);
            }
        }
    }
    out
}

/// The fluid of `l` with `field` (`rho` or `u`) set from `scalar` or `vector` at each
/// position and the other fields uniform (see the module docs). A claimed pressure is set
/// after the equation of state, in [`rows`].
fn state(
    l: &Lists,
    rho0: f64,
    field: &str,
    scalar: impl Fn(Vector2) -> f64,
    vector: impl Fn(Vector2) -> Vector2,
) -> Lists {
    let mut s = Lists {
        fluid: l.fluid.clone(),
        walls: Vec::new(),
    };
    for q in &mut s.fluid {
        q.u = Vector2::zeros();
        q.rho = 1.01 * rho0;
        match field {
            "rho" => q.rho = scalar(q.x),
            "u" => q.u = vector(q.x),
            _ => {}
        }
    }
    s
}

/// The rows of `claims` for `scheme` at spacing `dx`: one per claimed effect that is active
/// (an effect switched off has no terms to check; `sph check` runs every catalogued set).
pub fn rows(scheme: &dyn Scheme<2>, dx: f64) -> Vec<Property> {
    let claims: &[Consistency] = scheme.reproduces();
    if claims.is_empty() {
        return Vec::new();
    }
    let rho0 = scheme.rho0();
    let c0 = scheme.sound_speed();
    let p0 = 0.01 * c0 * c0 * rho0;
    let support = scheme.kernel().support();
    let mut out = Vec::new();
    for claim in claims {
        let (set, periodic) = match claim.order {
            FieldOrder::Constant => (
                RandomSet {
                    seed: 12,
                    n: 14,
                    periodic: true,
                },
                true,
            ),
            FieldOrder::Linear => (
                RandomSet {
                    seed: 13,
                    n: 24,
                    periodic: false,
                },
                false,
            ),
        };
        let (p, domain) = random_set(set, dx, rho0);
        let l = lists(&p);
        let free = Lists {
            fluid: l.fluid.clone(),
            walls: Vec::new(),
        };
        let size = set.n as f64 * dx;
        let domain = if periodic {
            domain
        } else {
            Domain::new(
                Vector2::new(-2.0, -2.0) * size,
                Vector2::new(3.0, 3.0) * size,
            )
        };
        let centre = Vector2::new(0.5, 0.5) * size;
        let rows: Vec<usize> = (0..free.fluid.len())
            .filter(|&i| {
                let x = free.fluid[i].x;
                periodic || (x - centre).abs().max() < 0.5 * size - 2.0 * support
            })
            .collect();
        // The field: constant, or linear along a fixed direction and with a fixed gradient.
        let linear = claim.order == FieldOrder::Linear;
        let along = Vector2::new(0.6, 0.8);
        let scalar = |f0: f64, x: Vector2| {
            if linear {
                f0 * (1.0 + 0.02 * along.dot(&(x - centre)) / size)
            } else {
                1.02 * f0
            }
        };
        let vector = |x: Vector2| {
            if linear {
                let y = (x - centre) / size;
                Vector2::new(0.3 * y.x - 0.7 * y.y, 0.5 * y.x + 0.2 * y.y)
            } else {
                Vector2::new(0.8, -0.5)
            }
        };
        let claimed = state(&free, rho0, claim.field, |x| scalar(rho0, x), vector);
        let set_p = |q: &mut Particles<2>| {
            for i in q.fluid() {
                q.p[i] = scalar(p0, q.x[i]);
            }
        };
        let evolved_p: Option<&dyn Fn(&mut Particles<2>)> =
            (claim.field == "p").then_some(&set_p as &dyn Fn(&mut Particles<2>));
        let a = values(
            scheme,
            rebuild(&claimed),
            &domain,
            evolved_p,
            &rows,
            claim.effects,
            dx,
        );
        let noisy = values(
            scheme,
            rebuild(&free),
            &domain,
            None,
            &rows,
            claim.effects,
            dx,
        );
        for (k, effect) in claim.effects.iter().enumerate() {
            let scale = noisy[k]
                .iter()
                .flatten()
                .fold(0.0f64, |m, v| m.max(v.abs()));
            let width = a[k].iter().map(Vec::len).max().unwrap_or(0);
            if width == 0 {
                continue;
            }
            let mean: Vec<f64> = (0..width)
                .map(|c| {
                    let n = a[k].len() as f64;
                    a[k].iter()
                        .map(|v| v.get(c).copied().unwrap_or(0.0))
                        .sum::<f64>()
                        / n
                })
                .collect();
            let deviation = a[k]
                .iter()
                .flat_map(|v| {
                    v.iter().enumerate().map(
                        |(c, x)| {
                            if linear {
                                (x - mean[c]).abs()
                            } else {
                                x.abs()
                            }
                        },
                    )
                })
                .fold(0.0f64, f64::max);
            out.push(Property {
                name: format!(
                    "reproduces {}({}): {effect}",
                    claim.order.name(),
                    claim.field
                ),
                value: if scale > 0.0 {
                    deviation / scale
                } else {
                    deviation
                },
                bound: Some(ROUND_OFF),
            });
        }
    }
    out
}
