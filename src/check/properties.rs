//! Properties every correct scheme has, checked on any scheme — a library block or a user's —
//! on seeded random particle sets ([`super::random_set`]), with no reference to compare with.
//!
//! | property | state | what is measured |
//! |---|---|---|
//! | renumbering | random set (walls, periodic) | rates of a permuted set, permuted back: `max |a - b| / max |a|` |
//! | translation | random set with walls | rates after moving every particle and the domain by a vector |
//! | rotation | random set with walls; free fluid | rates after a quarter turn (exact in floating point), and after 0.3 rad, rotated back |
//! | rest | regular periodic lattice at `1.01 rho0`, `u = 0`, no body force | `max |drho| / (rho0 c0 / h)` and `max |du| / (c0^2 / h)` |
//! | reproduces, per claim and effect | the claimed field constant or linear, see [`super::consistency`] | the term's deviation from exact, relative to its size for random fields |
//! | momentum, per effect | random periodic set, no body force | `|sum_i m_i a_i| / sum_i |m_i a_i|` for each effect's `d(u)/dt` |
//!
//! The first four hold for every correct scheme (to round-off: the sums run in another order)
//! and decide [`PropertyReport::holds`]. Momentum holds for the terms written in a pairwise
//! antisymmetric form (`m_i a_ij = -m_j a_ji`: the paper's pressure and viscosity) and not for
//! others (a body force, a renormalised or shifting term), so it is reported per effect, and
//! judged (to [`ROUND_OFF`], every effect) only for a scheme that says it conserves momentum
//! (`conserves: momentum;` in its block, [`Scheme::conserves`]). Consistency is a property
//! of particular forms too, so only what the block claims (`reproduces: ...;`,
//! [`Scheme::reproduces`]) is checked, and judged to [`ROUND_OFF`].

use super::{context, prepare, random_set, RandomSet};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::lattice::block_nd;
use sph_runtime::{Domain, Particle, Particles, Rates, Scheme, Vector};
use std::fmt;

/// Round-off bound of the invariance checks (relative).
pub const ROUND_OFF: f64 = 1e-10;

/// One measured property.
#[derive(Clone, Debug, PartialEq)]
pub struct Property {
    pub name: String,
    pub value: f64,
    /// `None` for a property reported without a verdict (momentum per effect, for a scheme
    /// that does not say it conserves momentum).
    pub bound: Option<f64>,
}

impl Property {
    /// True when it has a bound and meets it.
    pub fn holds(&self) -> bool {
        self.bound.is_none_or(|b| self.value <= b)
    }
}

/// What [`properties`] measured.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PropertyReport {
    pub rows: Vec<Property>,
}

impl PropertyReport {
    /// True when every property with a bound meets it.
    pub fn holds(&self) -> bool {
        self.rows.iter().all(Property::holds)
    }

    /// The momentum residual of effect `effect`'s `d(u)/dt` terms, if it has any.
    pub fn momentum(&self, effect: &str) -> Option<f64> {
        let name = format!("momentum: {effect}");
        self.rows.iter().find(|r| r.name == name).map(|r| r.value)
    }

    /// The effects whose `d(u)/dt` terms conserve momentum to `tolerance`.
    pub fn conserving(&self, tolerance: f64) -> Vec<&str> {
        self.rows
            .iter()
            .filter_map(|r| {
                r.name
                    .strip_prefix("momentum: ")
                    .filter(|_| r.value <= tolerance)
            })
            .collect()
    }
}

impl fmt::Display for PropertyReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for r in &self.rows {
            let verdict = match r.bound {
                Some(b) if r.value <= b => format!("ok (bound {b:.0e})"),
                Some(b) if r.name.starts_with("momentum: ") => format!(
                    "FAILS (bound {b:.0e}): the block says `conserves: momentum`, but this effect's d(u)/dt is not pairwise antisymmetric"
                ),
                Some(b) if r.name.starts_with("reproduces ") => format!(
                    "FAILS (bound {b:.0e}): the block says `reproduces`, but this effect is not exact for such a field"
                ),
                Some(b) => format!("FAILS (bound {b:.0e})"),
                None if r.value <= ROUND_OFF => "conserved".into(),
                None => "not conserved (not a pairwise antisymmetric form)".into(),
            };
            writeln!(f, "  {:<38} {:.3e}  {verdict}", r.name, r.value)?;
        }
        Ok(())
    }
}

/// A set's particles as lists (fluid, walls) with the walls' ghost velocities, to rebuild it
/// transformed.
pub(super) struct Lists<const D: usize> {
    pub(super) fluid: Vec<Particle<D>>,
    pub(super) walls: Vec<(Particle<D>, Vector<D>)>,
}

pub(super) fn lists<const D: usize>(p: &Particles<D>) -> Lists<D> {
    let at = |i: usize| Particle {
        x: p.x[i],
        u: p.u[i],
        rho: p.rho[i],
        p: p.p[i],
        m: p.m[i],
    };
    Lists {
        fluid: p.fluid().map(at).collect(),
        walls: p.walls().map(|i| (at(i), p.ug[i])).collect(),
    }
}

pub(super) fn rebuild<const D: usize>(l: &Lists<D>) -> Particles<D> {
    let walls: Vec<Particle<D>> = l.walls.iter().map(|w| w.0).collect();
    let mut p = Particles::new(&l.fluid, &walls);
    for (k, w) in p.walls().zip(&l.walls) {
        p.ug[k] = w.1;
    }
    p
}

/// Every rate of `scheme` at `p`, walls evolving their density when there are walls.
fn all_rates<const D: usize>(
    scheme: &dyn Scheme<D>,
    mut p: Particles<D>,
    domain: &Domain<D>,
    g: Vector<D>,
    dx: f64,
) -> Rates<D> {
    let pairs = prepare(scheme, &mut p, domain);
    let mut out = Rates::zeros(p.len());
    let walls_evolve = p.n_fluid() < p.len();
    scheme.rates(&context(&p, &pairs, domain, g, walls_evolve, dx), &mut out);
    out
}

/// `max_i |a_i - b_i| / max_i |a_i|` over the rates of rows `rows` (both fields, every
/// component), with `b` indexed through `map` and its vectors turned back by `back`.
fn difference<const D: usize>(
    a: &Rates<D>,
    b: &Rates<D>,
    rows: std::ops::Range<usize>,
    map: impl Fn(usize) -> usize,
    back: impl Fn(Vector<D>) -> Vector<D>,
) -> f64 {
    let (mut drho, mut drho_scale, mut du, mut du_scale) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in rows {
        let k = map(i);
        drho = drho.max((a.drho[i] - b.drho[k]).abs());
        drho_scale = drho_scale.max(a.drho[i].abs());
        du = du.max((a.du[i] - back(b.du[k])).norm());
        du_scale = du_scale.max(a.du[i].norm());
    }
    let rel = |d: f64, s: f64| if s > 0.0 { d / s } else { d };
    rel(drho, drho_scale).max(rel(du, du_scale))
}

/// A seeded permutation of `0..n`.
fn permutation(n: usize, seed: u64) -> Vec<usize> {
    use rand::seq::SliceRandom;
    use rand::SeedableRng;
    let mut v: Vec<usize> = (0..n).collect();
    v.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(seed));
    v
}

/// `l` with every position, velocity and ghost velocity mapped by `f` (a rigid motion's
/// linear part is applied to velocities by `turn`).
fn moved<const D: usize>(
    l: &Lists<D>,
    at: impl Fn(Vector<D>) -> Vector<D>,
    turn: impl Fn(Vector<D>) -> Vector<D>,
) -> Lists<D> {
    let m = |q: &Particle<D>| Particle {
        x: at(q.x),
        u: turn(q.u),
        ..*q
    };
    Lists {
        fluid: l.fluid.iter().map(m).collect(),
        walls: l.walls.iter().map(|(q, ug)| (m(q), turn(*ug))).collect(),
    }
}

/// `v` turned by `angle` in the plane of the first two axes (the others unchanged).
fn turned<const D: usize>(v: Vector<D>, (c, s): (f64, f64)) -> Vector<D> {
    let mut w = v;
    w[0] = c * v[0] - s * v[1];
    w[1] = s * v[0] + c * v[1];
    w
}

/// The particles per side of the random sets in `D` dimensions: `n2` in 2D, and in 3D a
/// side with about as many neighbours inside the support and a few thousand particles.
pub(super) fn side(n2: usize, dim: usize) -> usize {
    match dim {
        3 => (n2 * 2).div_ceil(3),
        _ => n2,
    }
}

/// Renumbering, translation, rotation and rest, then momentum per effect (see the module docs),
/// for `scheme` at particle spacing `dx` (its kernel's `h` is its own), in the dimension `D`
/// the scheme is built for. Rotations turn the first two axes; gravity is along the last
/// ([`super::gravity`]).
pub fn properties<const D: usize>(scheme: &dyn Scheme<D>, dx: f64) -> PropertyReport {
    let rho0 = scheme.rho0();
    let g = super::gravity::<D>();
    let walls = RandomSet {
        seed: 11,
        n: side(14, D),
        periodic: false,
    };
    let periodic = RandomSet {
        seed: 12,
        n: side(14, D),
        periodic: true,
    };
    let mut rows = Vec::new();
    let bounded = |name: &str, value: f64| Property {
        name: name.into(),
        value,
        bound: Some(ROUND_OFF),
    };

    // Renumbering: the fluid rows and the wall rows each in a seeded random order.
    let mut worst = 0.0f64;
    for set in [walls, periodic] {
        let (p, domain) = random_set(set, dx, rho0);
        let l = lists(&p);
        let (nf, nw) = (l.fluid.len(), l.walls.len());
        let (pf, pw) = (permutation(nf, set.seed), permutation(nw, set.seed + 1));
        let shuffled = Lists {
            fluid: pf.iter().map(|&k| l.fluid[k]).collect(),
            walls: pw.iter().map(|&k| l.walls[k]).collect(),
        };
        // Where row i of the original went.
        let mut to = vec![0; nf + nw];
        for (new, &old) in pf.iter().enumerate() {
            to[old] = new;
        }
        for (new, &old) in pw.iter().enumerate() {
            to[nf + old] = nf + new;
        }
        let a = all_rates(scheme, rebuild(&l), &domain, g, dx);
        let b = all_rates(scheme, rebuild(&shuffled), &domain, g, dx);
        worst = worst.max(difference(&a, &b, 0..nf + nw, |i| to[i], |v| v));
    }
    rows.push(bounded("renumbering", worst));

    // Translation of the set with walls (and its domain).
    let (p, domain) = random_set(walls, dx, rho0);
    let l = lists(&p);
    let a = all_rates(scheme, rebuild(&l), &domain, g, dx);
    let shift = Vector::<D>::from_fn(|a, _| [3.37, -1.61, 0.73][a % 3]) * dx;
    let shifted_domain =
        Domain::new(domain.min + shift, domain.max + shift).with_periodic(domain.periodic);
    let b = all_rates(
        scheme,
        rebuild(&moved(&l, |x| x + shift, |v| v)),
        &shifted_domain,
        g,
        dx,
    );
    rows.push(bounded(
        "translation",
        difference(&a, &b, 0..p.len(), |i| i, |v| v),
    ));

    // A quarter turn (exact in floating point) of the set with walls, gravity and domain
    // turned with it.
    let quarter = |v: Vector<D>| turned(v, (0.0, 1.0));
    let back = |v: Vector<D>| turned(v, (0.0, -1.0));
    let (mut lo, mut hi, mut periodic_axes) = (domain.min, domain.max, domain.periodic);
    (lo[0], lo[1], hi[0], hi[1]) = (-domain.max[1], domain.min[0], -domain.min[1], domain.max[0]);
    periodic_axes.swap(0, 1);
    let turned_domain = Domain::new(lo, hi).with_periodic(periodic_axes);
    let b = all_rates(
        scheme,
        rebuild(&moved(&l, quarter, quarter)),
        &turned_domain,
        quarter(g),
        dx,
    );
    let mut worst = difference(&a, &b, 0..p.len(), |i| i, back);
    // Any angle, for a free patch of fluid (no walls, whose lattice would not turn with it).
    let free = Lists {
        fluid: l.fluid.clone(),
        walls: Vec::new(),
    };
    let size = domain.lengths().norm();
    let far = Domain::new(
        Vector::<D>::repeat(-2.0 * size),
        Vector::<D>::repeat(2.0 * size),
    );
    let (c, s) = (0.3f64.cos(), 0.3f64.sin());
    let turn = |v: Vector<D>| turned(v, (c, s));
    let unturn = |v: Vector<D>| turned(v, (c, -s));
    let a = all_rates(scheme, rebuild(&free), &far, g, dx);
    let b = all_rates(
        scheme,
        rebuild(&moved(&free, turn, turn)),
        &far,
        turn(g),
        dx,
    );
    worst = worst.max(difference(&a, &b, 0..free.fluid.len(), |i| i, unturn));
    rows.push(bounded("rotation", worst));

    // Rest: a regular periodic lattice, uniformly compressed by 1% (so that the pressure is
    // not zero and its sum must cancel), no flow, no body force.
    let n = side(16, D);
    let lattice: Vec<Particle<D>> = block_nd(Vector::<D>::zeros(), [n; D], dx)
        .into_iter()
        .map(|x| Particle {
            x,
            u: Vector::<D>::zeros(),
            rho: 1.01 * rho0,
            p: 0.0,
            m: rho0 * dx.powi(D as i32),
        })
        .collect();
    let l_box = n as f64 * dx;
    let box_domain =
        Domain::new(Vector::<D>::zeros(), Vector::<D>::repeat(l_box)).with_periodic([true; D]);
    let r = all_rates(
        scheme,
        Particles::new(&lattice, &[]),
        &box_domain,
        Vector::<D>::zeros(),
        dx,
    );
    let (c0, h) = (scheme.sound_speed(), scheme.kernel().h());
    let drho = r.drho.iter().fold(0.0f64, |m, v| m.max(v.abs())) / (rho0 * c0 / h);
    let du = r.du.iter().fold(0.0f64, |m, v| m.max(v.norm())) / (c0 * c0 / h);
    rows.push(bounded("rest", drho.max(du)));

    // The consistency the block claims.
    rows.extend(super::consistency::rows(scheme, dx));

    // Momentum per effect, on the periodic set without body force.
    let (mut p, domain) = random_set(periodic, dx, rho0);
    let pairs = prepare(scheme, &mut p, &domain);
    let ctx = context(&p, &pairs, &domain, Vector::<D>::zeros(), false, dx);
    let mut sums: Vec<(String, Vector<D>, f64)> = Vec::new();
    for i in p.fluid() {
        for t in scheme.contributions(&ctx, i) {
            if t.field != "u" {
                continue;
            }
            let v = Vector::<D>::from_fn(|a, _| t.value[a]) * p.m[i];
            match sums.iter_mut().find(|s| s.0 == t.effect) {
                Some(s) => {
                    s.1 += v;
                    s.2 += v.norm();
                }
                None => sums.push((t.effect.clone(), v, v.norm())),
            }
        }
    }
    // (An effect with no force at this state, such as gravity here, is left out.) A scheme
    // that says it conserves momentum is held to it for every effect, since any set of them
    // may be switched on.
    let claimed = scheme.conserves().contains(&"momentum");
    for (effect, total, magnitude) in sums.into_iter().filter(|s| s.2 > 0.0) {
        rows.push(Property {
            name: format!("momentum: {effect}"),
            value: total.norm() / magnitude,
            bound: claimed.then_some(ROUND_OFF),
        });
    }
    PropertyReport { rows }
}
