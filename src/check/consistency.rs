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

use super::properties::{lists, rebuild, side, Lists, Property, ROUND_OFF};
use super::{context, prepare, random_set, RandomSet};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::{Consistency, Domain, FieldOrder, Particles, Scheme, Vector};

/// Per effect of `effects`, the values of its contributions at each row of `rows`, flattened
/// (density and velocity components in order), at the state `p` with its pair list, fields
/// and pressures prepared (and `evolved_p` applied after).
fn values<const D: usize>(
    scheme: &dyn Scheme<D>,
    mut p: Particles<D>,
    domain: &Domain<D>,
    evolved_p: Option<&dyn Fn(&mut Particles<D>)>,
    rows: &[usize],
    effects: &[&str],
    dx: f64,
) -> Vec<Vec<Vec<f64>>> {
    let pairs = prepare(scheme, &mut p, domain);
    if let Some(set) = evolved_p {
        set(&mut p);
    }
    let ctx = context(&p, &pairs, domain, Vector::<D>::zeros(), false, dx);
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
fn state<const D: usize>(
    l: &Lists<D>,
    rho0: f64,
    field: &str,
    scalar: impl Fn(Vector<D>) -> f64,
    vector: impl Fn(Vector<D>) -> Vector<D>,
) -> Lists<D> {
    let mut s = Lists {
        fluid: l.fluid.clone(),
        walls: Vec::new(),
    };
    for q in &mut s.fluid {
        q.u = Vector::<D>::zeros();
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
pub fn rows<const D: usize>(scheme: &dyn Scheme<D>, dx: f64) -> Vec<Property> {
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
                    n: side(14, D),
                    periodic: true,
                },
                true,
            ),
            FieldOrder::Linear => (
                RandomSet {
                    seed: 13,
                    n: side(24, D),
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
                Vector::<D>::repeat(-2.0 * size),
                Vector::<D>::repeat(3.0 * size),
            )
        };
        let centre = Vector::<D>::repeat(0.5 * size);
        let rows: Vec<usize> = (0..free.fluid.len())
            .filter(|&i| {
                let x = free.fluid[i].x;
                periodic || (x - centre).abs().max() < 0.5 * size - 2.0 * support
            })
            .collect();
        // The field: constant, or linear along a fixed direction and with a fixed gradient.
        let linear = claim.order == FieldOrder::Linear;
        // A unit direction: (0.6, 0.8) in 2D, (0.48, 0.64, 0.6) in 3D.
        let along = match D {
            3 => Vector::<D>::from_fn(|a, _| [0.48, 0.64, 0.6][a]),
            _ => Vector::<D>::from_fn(|a, _| [0.6, 0.8][a % 2]),
        };
        let scalar = |f0: f64, x: Vector<D>| {
            if linear {
                f0 * (1.0 + 0.02 * along.dot(&(x - centre)) / size)
            } else {
                1.02 * f0
            }
        };
        // A linear velocity field `G y` with a fixed, non-symmetric gradient `G` (in 3D, the
        // 2D one in the first two axes, and `z` sheared in and out of them).
        const G: [[f64; 3]; 3] = [[0.3, -0.7, 0.4], [0.5, 0.2, -0.1], [-0.6, 0.3, 0.1]];
        let vector = |x: Vector<D>| {
            if linear {
                let y = (x - centre) / size;
                Vector::<D>::from_fn(|a, _| (0..D).map(|b| G[a][b] * y[b]).sum())
            } else {
                Vector::<D>::from_fn(|a, _| [0.8, -0.5, 0.3][a])
            }
        };
        let claimed = state(&free, rho0, claim.field, |x| scalar(rho0, x), vector);
        let set_p = |q: &mut Particles<D>| {
            for i in q.fluid() {
                q.p[i] = scalar(p0, q.x[i]);
            }
        };
        let evolved_p: Option<&dyn Fn(&mut Particles<D>)> =
            (claim.field == "p").then_some(&set_p as &dyn Fn(&mut Particles<D>));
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
