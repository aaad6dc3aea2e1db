//! The viscous terms are Laplacians in every dimension: on a regular periodic lattice with
//! the shear wave `u_x = U sin(k y)` (`y` the last axis: `z` in 3D; divergence-free, so both
//! forms reduce to `lap u`), the paper's operator
//! `nu rho0/rho_i sum_j 2 (d + 2) (u_j - u_i).dx / (r^2 + eta^2) gradW V_j` and Morris's
//! must both give `nu lap u = -nu U k^2 sin(k y)` in 2D and 3D. The factor `2 (d + 2)` is
//! what makes the paper's form a Laplacian in the continuum (its fourth moment of the
//! kernel is `1 / (d + 2)` of the second); written as the 2D `8` in 3D it would give 80% of
//! it, which the bound here (7% on the amplitude) catches.
//!
//! The measure is the amplitude ratio `sum_i a_i.e_i / sum_i e_i.e_i` of the term `a` to the
//! exact `e`, on a 40-per-side lattice (a wavelength of 40 spacings, so `k h` is 0.31 at
//! `h = 2 dx`).
//!
//! On the lattice the paper's form is also a lattice sum of a fourth moment, which is far
//! from isotropic at the library's usual `h = 1.3 dx`: there it gives 0.80 of `nu lap u` in
//! 2D and 0.86 in 3D for this wave (Morris's form 0.96 and 0.97), asserted below as measured.
//! At `h = 2 dx` both are within 6%.

use sph::check::catalog::{CHECK_DX, CHECK_H, PAPER_PARAMS};
use sph::schemes::{Mueller2024, Mueller2024Params};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::lattice::block_nd;
use sph_runtime::neighbours::{CellListRebuild, NeighbourSearch, PairList};
use sph_runtime::pair_pass::Execution;
use sph_runtime::{Domain, Particle, Particles, RateContext, RateSet, Scheme, Vector};

/// Particles per side: one wavelength.
const N: usize = 40;
const U: f64 = 0.3;

/// The amplitude ratio of `effect` of `scheme` to `nu lap u` on the wave (see the module
/// docs).
fn amplitude<const D: usize>(scheme: &dyn Scheme<D>, effect: &str, nu: f64) -> f64 {
    let (dx, rho0) = (CHECK_DX, PAPER_PARAMS.rho0);
    let l = N as f64 * dx;
    let k = 2.0 * std::f64::consts::PI / l;
    let fluid: Vec<Particle<D>> = block_nd(Vector::<D>::zeros(), [N; D], dx)
        .into_iter()
        .map(|x| {
            let mut u = Vector::<D>::zeros();
            u[0] = U * (k * x[D - 1]).sin();
            Particle {
                x,
                u,
                rho: rho0,
                p: 0.0,
                m: rho0 * dx.powi(D as i32),
            }
        })
        .collect();
    let mut p = Particles::new(&fluid, &[]);
    p.ug = p.u.clone();
    let domain = Domain::new(Vector::<D>::zeros(), Vector::<D>::repeat(l)).with_periodic([true; D]);
    let mut pairs = PairList::default();
    CellListRebuild::new(scheme.kernel().support()).update(&p.x, &domain, &mut pairs);
    let ctx = RateContext {
        particles: &p,
        pairs: &pairs,
        domain: &domain,
        body_force: Vector::<D>::zeros(),
        wall_density_rates: false,
        set: RateSet::All,
        exec: Execution::Serial,
        spacing: dx,
    };
    let (mut ae, mut ee) = (0.0f64, 0.0f64);
    for i in p.fluid() {
        let a = scheme
            .contributions(&ctx, i)
            .into_iter()
            .find(|t| t.effect == effect)
            .expect("the effect is on");
        let mut exact = Vector::<D>::zeros();
        exact[0] = -nu * U * k * k * (k * p.x[i][D - 1]).sin();
        let got = Vector::<D>::from_fn(|c, _| a.value[c]);
        ae += got.dot(&exact);
        ee += exact.dot(&exact);
    }
    ae / ee
}

/// The paper's block in `$d` dimensions at smoothing length `$h`, with only `$effect` on
/// beside the always-on ones.
macro_rules! paper {
    ($d:literal, $effect:expr, $h:expr) => {
        Mueller2024::<$d>::new(
            $h,
            Mueller2024Params {
                c0: PAPER_PARAMS.c0,
                rho0: PAPER_PARAMS.rho0,
                nu: PAPER_PARAMS.nu,
                delta: PAPER_PARAMS.delta,
            },
        )
        .with_effects(&[$effect])
        .unwrap()
    };
}

#[test]
fn both_viscous_operators_give_nu_lap_u_in_2d_and_3d() {
    let nu = PAPER_PARAMS.nu;
    let h = 2.0 * CHECK_DX;
    for effect in ["viscosity", "viscosity_morris"] {
        let a2 = amplitude(&paper!(2, effect, h), effect, nu);
        let a3 = amplitude(&paper!(3, effect, h), effect, nu);
        println!("{effect} at h = 2 dx: amplitude 2D {a2:.4}, 3D {a3:.4}");
        assert!((a2 - 1.0).abs() < 0.07, "{effect} in 2D: {a2}");
        assert!((a3 - 1.0).abs() < 0.07, "{effect} in 3D: {a3}");
    }
}

#[test]
fn at_h_1_3_dx_the_papers_form_gives_four_fifths_of_the_laplacian_on_a_lattice() {
    let nu = PAPER_PARAMS.nu;
    let measured = [
        ("viscosity", 0.8002, 0.8605),
        ("viscosity_morris", 0.9599, 0.9668),
    ];
    for (effect, in_2d, in_3d) in measured {
        let a2 = amplitude(&paper!(2, effect, CHECK_H), effect, nu);
        let a3 = amplitude(&paper!(3, effect, CHECK_H), effect, nu);
        println!("{effect} at h = 1.3 dx: amplitude 2D {a2:.4}, 3D {a3:.4}");
        assert!((a2 - in_2d).abs() < 5e-4, "{effect} in 2D: {a2}");
        assert!((a3 - in_3d).abs() < 5e-4, "{effect} in 3D: {a3}");
    }
}
