//! Antuono et al.'s δ-SPH diffusion (`antuono2010`): the renormalised gradient of a linear
//! density field is exact for every particle (fluid and wall, random positions), so the
//! diffusion it corrects vanishes there — where Molteni–Colagrossi's term (`mueller2024`) does
//! not. Isolated and coincident particles give finite gradients.

use sph::check::catalog;
use sph::check::{random_set, RandomSet};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::neighbours::{CellListRebuild, NeighbourSearch, PairList};
use sph_runtime::pair_pass::Execution;
use sph_runtime::{FieldContext, Particles, RateContext, RateSet, Scheme, Vector2};

const RHO0: f64 = 1000.0;

/// `rho = rho0 (1 + a.x)` on every particle; returns `a`.
fn linear_density(p: &mut Particles<2>) -> Vector2 {
    let a = Vector2::new(0.3, -0.7);
    for i in 0..p.len() {
        p.rho[i] = RHO0 * (1.0 + a.dot(&p.x[i]));
    }
    a * RHO0
}

/// The field pass, then each fluid particle's `diffusion` contribution.
fn diffusion(scheme: &dyn Scheme<2>, p: &mut Particles<2>, set: RandomSet) -> Vec<f64> {
    let domain = random_set(set, catalog::CHECK_DX, RHO0).1;
    let mut pairs = PairList::default();
    CellListRebuild::new(scheme.kernel().support()).update(&p.x, &domain, &mut pairs);
    scheme.update_fields(&mut FieldContext {
        particles: p,
        pairs: &pairs,
        domain: &domain,
        exec: Execution::Parallel,
    });
    let ctx = RateContext {
        particles: p,
        pairs: &pairs,
        domain: &domain,
        body_force: Vector2::zeros(),
        wall_density_rates: false,
        set: RateSet::Density,
        exec: Execution::Serial,
        spacing: catalog::CHECK_DX,
    };
    p.fluid()
        .map(|i| {
            let terms = scheme.contributions(&ctx, i);
            let d = terms.iter().find(|t| t.effect == "diffusion");
            d.map(|t| t.value[0]).unwrap_or(f64::NAN)
        })
        .collect()
}

#[test]
fn the_renormalised_gradient_of_a_linear_field_is_exact_and_its_diffusion_vanishes() {
    let set = RandomSet {
        seed: 9,
        n: 16,
        periodic: false,
    };
    let delta_sph = catalog::find("antuono2010").unwrap().make();
    let mc = catalog::find("mueller2024").unwrap().make();
    let (mut p, _) = random_set(set, catalog::CHECK_DX, RHO0);
    let a = linear_density(&mut p);
    let corrected = diffusion(delta_sph.as_ref(), &mut p, set);
    // The gradient, for fluid and wall particles alike.
    let mut worst = 0.0f64;
    for i in p.owned() {
        let g = Vector2::new(p.aux[0][i], p.aux[1][i]);
        worst = worst.max((g - a).norm() / a.norm());
    }
    let (mut q, _) = random_set(set, catalog::CHECK_DX, RHO0);
    linear_density(&mut q);
    let plain = diffusion(mc.as_ref(), &mut q, set);
    let scale = plain.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let left = corrected.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    println!(
        "linear density: gradient error {worst:.1e} (relative, {} particles); diffusion δ-SPH {left:.2e}, Molteni–Colagrossi {scale:.2e} (largest |drho/dt|)",
        p.owned().len()
    );
    assert!(worst < 1e-10, "renormalised gradient off by {worst:e}");
    assert!(
        scale > 1.0,
        "MC diffusion of a linear field should not vanish"
    );
    assert!(left < 1e-9 * scale, "δ-SPH diffusion {left:e} vs {scale:e}");
}

#[test]
fn isolated_and_coincident_particles_get_finite_gradients() {
    let scheme = catalog::find("antuono2010").unwrap().make();
    let particle = |x: Vector2, rho: f64| sph_runtime::Particle {
        x,
        u: Vector2::zeros(),
        rho,
        p: 0.0,
        m: RHO0 * catalog::CHECK_DX.powi(2),
    };
    // One isolated particle, two coincident ones, and a pair on a line.
    let fluid = [
        particle(Vector2::new(0.2, 0.2), RHO0),
        particle(Vector2::new(1.0, 1.0), RHO0),
        particle(Vector2::new(1.0, 1.0), 1.01 * RHO0),
        particle(Vector2::new(1.5, 0.5), RHO0),
        particle(Vector2::new(1.55, 0.5), 1.02 * RHO0),
    ];
    let mut p = Particles::new(&fluid, &[]);
    let domain = sph_runtime::Domain::new(Vector2::zeros(), Vector2::new(2.0, 2.0));
    let mut pairs = PairList::default();
    CellListRebuild::new(scheme.kernel().support()).update(&p.x, &domain, &mut pairs);
    scheme.update_fields(&mut FieldContext {
        particles: &mut p,
        pairs: &pairs,
        domain: &domain,
        exec: Execution::Serial,
    });
    for i in p.owned() {
        for c in 0..2 {
            assert!(p.aux[c][i].is_finite(), "particle {i}: {}", p.aux[c][i]);
        }
    }
    // The isolated particle has no gradient; the line pair's singular matrix falls back to
    // the uncorrected gradient, which is along the line.
    assert_eq!((p.aux[0][0], p.aux[1][0]), (0.0, 0.0));
    assert!(p.aux[0][3] > 0.0 && p.aux[1][3] == 0.0);
}

#[test]
fn without_its_diffusion_the_gradient_pass_is_skipped() {
    // A disabled effect costs nothing: the renormalised gradient only δ-SPH's diffusion reads
    // is not computed when that effect is off (the columns keep their zeros).
    let set = RandomSet {
        seed: 9,
        n: 12,
        periodic: false,
    };
    let on = catalog::find("antuono2010").unwrap().make();
    let scheme = sph::schemes::Antuono2010::new(
        catalog::CHECK_H,
        sph::schemes::Antuono2010Params::from_fn(catalog::value).unwrap(),
    )
    .with_effects(&["viscosity"])
    .unwrap();
    for (s, computed) in [(on.as_ref(), true), (&scheme as &dyn Scheme<2>, false)] {
        let (mut p, _) = random_set(set, catalog::CHECK_DX, RHO0);
        linear_density(&mut p);
        diffusion(s, &mut p, set);
        let nonzero = p.owned().any(|i| p.aux[0][i] != 0.0);
        assert_eq!(nonzero, computed);
    }
}
