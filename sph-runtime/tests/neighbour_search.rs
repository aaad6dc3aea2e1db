//! Neighbour searches against their definition.
//!
//! (a) [`CellListRebuild`] equals [`brute_force`] exactly on seeded random sets: closed, partly
//! and fully periodic boxes, particles outside a closed box, periodic axes with only two cells,
//! 3D, and pairs at exactly `R` (excluded). (b) [`IncrementalBins`] and [`VerletList`] equal a
//! fresh [`CellListRebuild`] at every step of a seeded random walk that crosses periodic edges,
//! while really being incremental (few particles change bin) and really skipping rebuilds.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sph_runtime::neighbours::{
    brute_force, make_search, CellListRebuild, IncrementalBins, NeighbourSearch, PairList,
    SearchKind, VerletList,
};
use sph_runtime::pair_pass::Execution;
use sph_runtime::{Domain, Vector};

fn v2(x: f64, y: f64) -> Vector<2> {
    Vector::<2>::new(x, y)
}

/// Uniform points: inside the box on periodic axes, in the box widened by `margin` on closed
/// axes (so some lie outside it).
fn random_points<const D: usize>(
    rng: &mut ChaCha8Rng,
    n: usize,
    domain: &Domain<D>,
    margin: f64,
) -> Vec<Vector<D>> {
    (0..n)
        .map(|_| {
            let mut p = Vector::<D>::zeros();
            for a in 0..D {
                let m = if domain.periodic[a] { 0.0 } else { margin };
                p[a] = rng.gen_range(domain.min[a] - m..domain.max[a] + m);
            }
            p
        })
        .collect()
}

/// One update of `search` from scratch.
fn once<const D: usize>(
    search: &mut dyn NeighbourSearch<D>,
    x: &[Vector<D>],
    domain: &Domain<D>,
) -> PairList {
    let mut pairs = PairList::default();
    search.update(x, domain, &mut pairs);
    pairs
}

fn rebuild<const D: usize>(x: &[Vector<D>], domain: &Domain<D>, r: f64) -> PairList {
    once(&mut CellListRebuild::new(r), x, domain)
}

/// Checks the invariants of a pair list independently of how it was found: CSR shape, rows
/// strictly increasing, no self pair, symmetric.
fn check_shape(p: &PairList, n: usize) {
    assert_eq!(p.n_rows(), n);
    assert_eq!(*p.offsets.last().unwrap() as usize, p.len());
    for i in 0..n {
        let row = p.row(i);
        assert!(row.windows(2).all(|w| w[0] < w[1]), "row {i} not sorted");
        assert!(!row.contains(&(i as u32)), "self pair {i}");
        for &j in row {
            assert!(p.row(j as usize).binary_search(&(i as u32)).is_ok());
        }
    }
    for (k, (i, _)) in p.iter().enumerate() {
        assert!(p.offsets[i] as usize <= k && k < p.offsets[i + 1] as usize);
    }
}

/// Pairs found only through the periodic wrap (raw separation above half the box on an axis).
fn wrapped_pairs<const D: usize>(p: &PairList, x: &[Vector<D>], domain: &Domain<D>) -> usize {
    let l = domain.lengths();
    p.iter()
        .filter(|&(i, j)| (0..D).any(|a| (x[j][a] - x[i][a]).abs() > 0.5 * l[a]))
        .count()
}

/// Rebuild == brute force on `x`, with sanity checks that the case is not empty.
fn assert_rebuild_exact<const D: usize>(x: &[Vector<D>], domain: &Domain<D>, r: f64, what: &str) {
    domain.check_radius(r).unwrap();
    let expect = brute_force(x, domain, r);
    let got = rebuild(x, domain, r);
    check_shape(&expect, x.len());
    assert!(
        expect.len() > x.len(),
        "{what}: too few pairs to test anything"
    );
    assert_eq!(got, expect, "{what}");
    if domain.periodic.iter().any(|&p| p) {
        assert!(
            wrapped_pairs(&expect, x, domain) > 0,
            "{what}: no pair across a periodic edge"
        );
    }
}

#[test]
fn rebuild_equals_brute_force_2d() {
    let periodic = [[false, false], [true, false], [true, true]];
    for seed in 0..5u64 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        // Radii that do not divide the box, so cells are wider than R on periodic axes and the
        // last cell of a closed axis overhangs the box.
        let r = [0.05, 0.09, 0.13, 0.07, 0.11][seed as usize];
        for per in periodic {
            let domain = Domain::new(v2(-0.2, 0.1), v2(0.8, 0.8)).with_periodic(per);
            let x = random_points(&mut rng, 400, &domain, 0.15);
            if !per[1] {
                assert!(x
                    .iter()
                    .any(|p| p[1] < domain.min[1] || p[1] > domain.max[1]));
            }
            assert_rebuild_exact(&x, &domain, r, &format!("seed {seed}, periodic {per:?}"));
        }
    }
}

#[test]
fn rebuild_equals_brute_force_3d() {
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    for per in [[false; 3], [true, false, true]] {
        let domain =
            Domain::new(Vector::<3>::zeros(), Vector::<3>::new(1.0, 0.8, 0.6)).with_periodic(per);
        let x = random_points(&mut rng, 600, &domain, 0.1);
        assert_rebuild_exact(&x, &domain, 0.15, &format!("3D, periodic {per:?}"));
    }
}

#[test]
fn rebuild_equals_brute_force_with_two_cells_on_periodic_axes() {
    let r = 0.1;
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    // 2.5 R periodic (2 cells, stencil wraps onto itself) by a long closed axis.
    let domain = Domain::new(v2(0.0, 0.0), v2(2.5 * r, 1.0)).with_periodic([true, false]);
    let x = random_points(&mut rng, 150, &domain, 0.05);
    assert_rebuild_exact(&x, &domain, r, "2 periodic cells in x");
    // Both axes periodic with 2 cells, one of them of length exactly 2 R.
    let domain = Domain::new(v2(0.0, 0.0), v2(2.0 * r, 2.9 * r)).with_periodic([true, true]);
    let x = random_points(&mut rng, 80, &domain, 0.0);
    assert_rebuild_exact(&x, &domain, r, "2 x 2 periodic cells");
    // The same sets through the other searches.
    for kind in [SearchKind::Incremental, SearchKind::Verlet { skin: 0.02 }] {
        let mut s = make_search::<2>(kind, r, Execution::Parallel);
        assert_eq!(once(s.as_mut(), &x, &domain), brute_force(&x, &domain, r));
    }
}

#[test]
fn pair_at_exactly_r_is_excluded() {
    let r = 0.125; // exact in binary, as are all coordinates below
    let x = vec![
        v2(0.25, 0.5), // 0 -- 1: exactly R apart
        v2(0.375, 0.5),
        v2(0.6, 0.2), // 2 -- 3: 0.12 < R apart
        v2(0.72, 0.2),
        v2(0.0625, 0.8), // 4 -- 5: exactly R apart through the x wrap
        v2(0.9375, 0.8),
        v2(0.07, 0.95), // 6 -- 7: 0.12 < R apart through the x wrap
        v2(0.95, 0.95),
    ];
    let closed = Domain::new(v2(0.0, 0.0), v2(1.0, 1.0));
    let periodic = closed.clone().with_periodic([true, false]);
    let expect_closed = PairList::from_rows(&[
        vec![],
        vec![],
        vec![3u32],
        vec![2],
        vec![],
        vec![],
        vec![],
        vec![],
    ]);
    let expect_periodic = PairList::from_rows(&[
        vec![],
        vec![],
        vec![3u32],
        vec![2],
        vec![],
        vec![],
        vec![7],
        vec![6],
    ]);
    for (domain, expect) in [(&closed, &expect_closed), (&periodic, &expect_periodic)] {
        assert_eq!(&brute_force(&x, domain, r), expect);
        for kind in [
            SearchKind::Rebuild,
            SearchKind::Incremental,
            SearchKind::Verlet { skin: 0.03 },
        ] {
            let mut s = make_search::<2>(kind, r, Execution::Serial);
            assert_eq!(&once(s.as_mut(), &x, domain), expect, "{}", s.name());
        }
    }
}

/// Random walk: each particle keeps a drift in `[-0.05 R, 0.05 R]^D` and adds noise of the
/// same size every step, so it moves up to about `0.1 R` per axis per step.
struct Walk<const D: usize> {
    rng: ChaCha8Rng,
    x: Vec<Vector<D>>,
    drift: Vec<Vector<D>>,
    step: f64,
    wraps: usize,
}

impl<const D: usize> Walk<D> {
    fn new(seed: u64, n: usize, domain: &Domain<D>, r: f64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let x = random_points(&mut rng, n, domain, 0.0);
        let step = 0.05 * r;
        let drift = (0..n)
            .map(|_| Vector::<D>::from_fn(|_, _| rng.gen_range(-step..step)))
            .collect();
        Self {
            rng,
            x,
            drift,
            step,
            wraps: 0,
        }
    }

    fn advance(&mut self, domain: &Domain<D>) {
        for (x, d) in self.x.iter_mut().zip(&self.drift) {
            for a in 0..D {
                x[a] += d[a] + self.rng.gen_range(-self.step..self.step);
            }
            let before = *x;
            domain.wrap(x);
            // A wrap moves the coordinate by a box length (`wrap` may also round the
            // coordinate of a particle inside the box by an ulp: not counted).
            if (0..D).any(|a| (before[a] - x[a]).abs() > 0.5 * domain.lengths()[a]) {
                self.wraps += 1;
            }
        }
    }
}

/// Runs the walk, checking both searches against a fresh rebuild at every step. Returns the
/// mean fraction of particles changing bin per step (after the first build).
fn follow_walk<const D: usize>(
    domain: &Domain<D>,
    r: f64,
    skin: f64,
    n: usize,
    steps: usize,
    seed: u64,
) -> f64 {
    domain.check_radius(r).unwrap();
    let mut walk = Walk::new(seed, n, domain, r);
    let mut inc = IncrementalBins::<D>::new(r);
    let mut ver = VerletList::<D>::new(r, skin);
    let (mut p_inc, mut p_ver) = (PairList::default(), PairList::default());
    let mut partial_steps = 0;
    let mut changed_total = 0;
    let mut candidates_min = usize::MAX;
    for step in 0..=steps {
        if step > 0 {
            walk.advance(domain);
        }
        let x = &walk.x;
        inc.update(x, domain, &mut p_inc);
        ver.update(x, domain, &mut p_ver);
        let expect = rebuild(x, domain, r);
        assert!(expect.len() > n, "step {step}: too few pairs");
        assert_eq!(p_inc, expect, "incremental, step {step}");
        assert_eq!(p_ver, expect, "verlet, step {step}");
        if step % 50 == 0 {
            assert_eq!(expect, brute_force(x, domain, r), "rebuild, step {step}");
        }
        assert!(inc.n_candidates() >= expect.len());
        assert!(ver.n_candidates() >= expect.len());
        candidates_min = candidates_min.min(inc.n_candidates());
        if step == 0 {
            assert_eq!(inc.last_changed(), n);
        } else {
            changed_total += inc.last_changed();
            if inc.last_changed() > 0 && inc.last_changed() < n {
                partial_steps += 1;
            }
        }
    }
    assert!(walk.wraps > 0, "the walk never crossed a periodic edge");
    // Incremental: one full build only, and most steps move some but not all particles.
    assert_eq!(inc.full_builds(), 1);
    assert_eq!(inc.updates(), steps + 1);
    assert!(
        partial_steps > steps / 2,
        "only {partial_steps} of {steps} steps were partial updates"
    );
    // Verlet: rebuilt because of the motion, but not at every step.
    assert!(ver.rebuilds() > 1, "the displacement test never fired");
    assert!(
        ver.rebuilds() < steps,
        "{} rebuilds in {steps} steps",
        ver.rebuilds()
    );
    let fraction = changed_total as f64 / (steps * n) as f64;
    eprintln!(
        "D={D} periodic={:?} N={n} R={r}: {:.2}% of particles change bin per step; \
         {} wraps; incremental candidates >= {candidates_min}; verlet skin {skin}: {} rebuilds \
         in {steps} steps",
        domain.periodic,
        100.0 * fraction,
        walk.wraps,
        ver.rebuilds()
    );
    assert!(fraction > 0.0 && fraction < 0.5);
    fraction
}

#[test]
fn incremental_and_verlet_follow_random_walk_2d_periodic() {
    let r = 0.08;
    let domain = Domain::new(v2(0.0, 0.0), v2(1.0, 1.0)).with_periodic([true, true]);
    follow_walk(&domain, r, 0.5 * r, 500, 200, 11);
}

#[test]
fn incremental_and_verlet_follow_random_walk_2d_mixed() {
    // x periodic, y closed: particles also drift out of the closed box and are clamped.
    let r = 0.07;
    let domain = Domain::new(v2(-0.5, 0.0), v2(0.5, 0.8)).with_periodic([true, false]);
    follow_walk(&domain, r, 0.3 * r, 400, 200, 12);
}

#[test]
fn incremental_and_verlet_follow_random_walk_3d() {
    let r = 0.15;
    let domain = Domain::new(Vector::<3>::zeros(), Vector::<3>::new(1.0, 0.9, 0.8))
        .with_periodic([true, true, false]);
    follow_walk(&domain, r, 0.4 * r, 400, 100, 13);
}

#[test]
fn verlet_rebuilds_after_half_skin() {
    // Two particles approach head-on by 0.009 each per step, starting R + s apart. After two
    // steps each has moved 0.018 <= s/2 and they are 0.104 > R apart; after the third each has
    // moved 0.027 > s/2 and they are 0.086 < R apart: only a rebuild finds them.
    let (r, s) = (0.1, 0.04);
    let domain = Domain::new(v2(0.0, 0.0), v2(1.0, 1.0));
    let mut ver = VerletList::<2>::new(r, s);
    let mut pairs = PairList::default();
    for step in 0..=3 {
        let d = 0.009 * step as f64;
        let x = [v2(0.43 + d, 0.5), v2(0.57 - d, 0.5)];
        ver.update(&x, &domain, &mut pairs);
        assert_eq!(pairs, brute_force(&x, &domain, r), "step {step}");
        assert_eq!(pairs.len(), if step == 3 { 2 } else { 0 }, "step {step}");
        assert_eq!(ver.rebuilds(), if step == 3 { 2 } else { 1 }, "step {step}");
    }
}

#[test]
fn verlet_counts_a_periodic_wrap_as_a_small_move() {
    let (r, s) = (0.1, 0.05);
    let domain = Domain::new(v2(0.0, 0.0), v2(1.0, 1.0)).with_periodic([true, false]);
    let mut ver = VerletList::<2>::new(r, s);
    let mut pairs = PairList::default();
    let mut x = vec![v2(0.995, 0.5), v2(0.3, 0.5), v2(0.06, 0.5)];
    ver.update(&x, &domain, &mut pairs);
    x[0][0] += 0.01; // 1.005: crosses the edge by 0.01 < s/2
    domain.wrap(&mut x[0]);
    assert!(x[0][0] < 0.01);
    ver.update(&x, &domain, &mut pairs);
    assert_eq!(pairs, brute_force(&x, &domain, r));
    assert_eq!(pairs.row(0), &[2]);
    assert_eq!(
        ver.rebuilds(),
        1,
        "a wrap of 0.01 must not trigger a rebuild"
    );
}

#[test]
fn searches_rebuild_on_particle_count_and_domain_change() {
    // R divides the box, so the closed and the periodic grid have the same cells: only the
    // periodic flags tell the two domains apart.
    let r = 0.125;
    let closed = Domain::new(v2(0.0, 0.0), v2(1.0, 1.0));
    let periodic = closed.clone().with_periodic([true, true]);
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let x = random_points(&mut rng, 300, &periodic, 0.0);
    let fewer = x[..250].to_vec();
    let mut inc = IncrementalBins::<2>::new(r);
    let mut ver = VerletList::<2>::new(r, 0.02);
    for (i, (x, domain)) in [
        (&x, &closed),
        (&x, &periodic),
        (&fewer, &periodic),
        (&x, &periodic),
        (&x, &periodic),
    ]
    .into_iter()
    .enumerate()
    {
        let expect = brute_force(x, domain, r);
        assert_eq!(once(&mut inc, x, domain), expect, "incremental, case {i}");
        assert_eq!(once(&mut ver, x, domain), expect, "verlet, case {i}");
    }
    assert!(wrapped_pairs(&brute_force(&x, &periodic, r), &x, &periodic) > 0);
    assert_eq!(inc.full_builds(), 4);
    assert_eq!(inc.last_changed(), 0);
    assert_eq!(ver.rebuilds(), 4);
}

#[test]
fn cell_list_rebuild_notices_a_periodicity_change() {
    let r = 0.125;
    let closed = Domain::new(v2(0.0, 0.0), v2(1.0, 1.0));
    let periodic = closed.clone().with_periodic([true, true]);
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let x = random_points(&mut rng, 300, &periodic, 0.0);
    let mut s = CellListRebuild::<2>::new(r);
    assert_eq!(once(&mut s, &x, &closed), brute_force(&x, &closed, r));
    assert_eq!(once(&mut s, &x, &periodic), brute_force(&x, &periodic, r));
}

#[test]
fn make_search_builds_each_kind() {
    let r = 0.1;
    let domain = Domain::new(v2(0.0, 0.0), v2(1.0, 1.0)).with_periodic([false, true]);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let x = random_points(&mut rng, 300, &domain, 0.1);
    let expect = brute_force(&x, &domain, r);
    let mut names = Vec::new();
    for kind in [
        SearchKind::Rebuild,
        SearchKind::Incremental,
        SearchKind::Verlet { skin: 0.03 },
    ] {
        for exec in [Execution::Serial, Execution::Parallel] {
            let mut s = make_search::<2>(kind, r, exec);
            assert_eq!(s.radius(), r);
            assert_eq!(
                once(s.as_mut(), &x, &domain),
                expect,
                "{} {exec:?}",
                s.name()
            );
            names.push(s.name());
        }
    }
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), 3);
}
