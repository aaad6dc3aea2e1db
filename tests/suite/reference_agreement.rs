//! The hand-written loop and the literal matrix formulation of the paper's scheme compute the
//! same rates to 1e-12 relative on seeded random particle sets, with walls and with periodic
//! axes, for every combination of diffusion and viscosity options, in 2D and in 3D.

use sph::check::{random_set, rates, RandomSet};
use sph::reference::{Diffusion, LoopReference, MatrixReference, PaperWcsph, Viscosity};
use sph_runtime::kernel::{Kernel, KernelChoice};
use sph_runtime::neighbours::{CellListRebuild, NeighbourSearch, PairList};
use sph_runtime::pair_pass::Execution;
use sph_runtime::{RateContext, RateSet, Rates, Scheme, Vector2};

/// `max |a - b| / max |a|`.
fn rel(a: impl Iterator<Item = f64> + Clone, b: impl Iterator<Item = f64>) -> f64 {
    let scale = a.clone().fold(0.0f64, |m, v| m.max(v.abs()));
    a.zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
}

/// The largest relative difference between the two references over every option, in `D`
/// dimensions; panics at the first one above 1e-12.
fn references_agree<const D: usize>() -> f64 {
    let mut worst: f64 = 0.0;
    for set in sph::check::DEFAULT_SETS {
        let seed = set.seed;
        let (mut p, domain) = random_set::<D>(set.sized_for(D), 0.1, 1000.0);
        for kernel_kind in [
            KernelChoice {
                def: &sph::kernels::GAUSSIAN,
                support: 3.0,
            },
            KernelChoice::of(&sph::kernels::WENDLAND_C2),
        ] {
            let kernel = Kernel::new(kernel_kind, 0.13, D);
            let mut pairs = PairList::default();
            CellListRebuild::new(sph_runtime::kernel::SmoothingKernel::support(&kernel))
                .update(&p.x, &domain, &mut pairs);
            for viscosity in [
                Viscosity::None,
                Viscosity::Paper { nu: 1e-3 },
                Viscosity::Morris { nu: 1e-3 },
            ] {
                for diffusion in [
                    Diffusion::None,
                    Diffusion::PaperPrinted,
                    Diffusion::MolteniColagrossi { delta: 0.1 },
                ] {
                    for (with_walls, walls_evolve) in [(false, false), (true, true)] {
                        let params = PaperWcsph {
                            kernel,
                            rho0: 1000.0,
                            c0: 20.0,
                            diffusion,
                            diffusion_with_walls: with_walls,
                            viscosity,
                        };
                        for i in 0..p.len() {
                            p.p[i] = params.pressure(p.rho[i]);
                        }
                        let a = rates(
                            &LoopReference::new(params),
                            &p,
                            &pairs,
                            &domain,
                            walls_evolve,
                            0.1,
                        );
                        let b = rates(
                            &MatrixReference::new(params),
                            &p,
                            &pairs,
                            &domain,
                            walls_evolve,
                            0.1,
                        );
                        let rows = if walls_evolve { p.owned() } else { p.fluid() };
                        let e_rho = rel(
                            rows.clone().map(|i| a.drho[i]),
                            rows.clone().map(|i| b.drho[i]),
                        );
                        let e_u = (0..D)
                            .map(|c| {
                                rel(p.fluid().map(|i| a.du[i][c]), p.fluid().map(|i| b.du[i][c]))
                            })
                            .fold(0.0, f64::max);
                        assert!(e_rho < 1e-12 && e_u < 1e-12, "{D}D seed {seed} {kernel_kind:?} {viscosity:?} {diffusion:?}: drho {e_rho:e}, du {e_u:e}");
                        assert!(
                            a.drho[rows].iter().any(|&v| v != 0.0),
                            "density rates must not be trivially zero"
                        );
                        worst = worst.max(e_rho).max(e_u);
                    }
                }
            }
        }
    }
    worst
}

#[test]
fn loop_and_matrix_references_agree() {
    let worst = references_agree::<2>();
    println!("loop vs matrix reference in 2D: largest relative difference {worst:e}");
}

#[test]
fn loop_and_matrix_references_agree_in_3d() {
    let worst = references_agree::<3>();
    println!("loop vs matrix reference in 3D: largest relative difference {worst:e}");
}

/// A seeded random set with walls (`n` per side), the paper's scheme with Molteni–Colagrossi
/// diffusion (walls included) and `viscosity`, its pressures from its densities, and its
/// pairs.
fn wall_set(
    seed: u64,
    n: usize,
    viscosity: Viscosity,
) -> (
    sph_runtime::Particles<2>,
    sph_runtime::Domain<2>,
    PaperWcsph,
    PairList,
) {
    let (mut p, domain) = random_set::<2>(
        RandomSet {
            seed,
            n,
            periodic: false,
        },
        0.1,
        1000.0,
    );
    let kernel = Kernel::new(KernelChoice::of(&sph::kernels::WENDLAND_C2), 0.13, 2);
    let params = PaperWcsph {
        kernel,
        rho0: 1000.0,
        c0: 20.0,
        diffusion: Diffusion::MolteniColagrossi { delta: 0.1 },
        diffusion_with_walls: true,
        viscosity,
    };
    for i in 0..p.len() {
        p.p[i] = params.pressure(p.rho[i]);
    }
    let mut pairs = PairList::default();
    CellListRebuild::new(0.26).update(&p.x, &domain, &mut pairs);
    (p, domain, params, pairs)
}

/// `scheme`'s rates `set` of a [`wall_set`] (walls evolve, gravity down) on `exec`, into `out`.
fn evaluate(
    scheme: &dyn Scheme<2>,
    (p, pairs, domain): (
        &sph_runtime::Particles<2>,
        &PairList,
        &sph_runtime::Domain<2>,
    ),
    set: RateSet,
    exec: Execution,
    out: &mut Rates<2>,
) {
    let ctx = RateContext {
        particles: p,
        pairs,
        domain,
        body_force: Vector2::new(0.0, -9.81),
        wall_density_rates: true,
        set,
        exec,
        spacing: 0.1,
    };
    scheme.rates(&ctx, out);
}

#[test]
fn split_passes_equal_the_fused_pass() {
    let (p, domain, params, pairs) = wall_set(7, 15, Viscosity::Paper { nu: 1e-3 });
    let s = LoopReference::new(params);
    let all = rates(&s, &p, &pairs, &domain, true, 0.1);
    let mut split = Rates::zeros(p.len());
    for set in [RateSet::Density, RateSet::Momentum] {
        evaluate(
            &s,
            (&p, &pairs, &domain),
            set,
            Execution::Serial,
            &mut split,
        );
    }
    assert_eq!(
        all, split,
        "serial split passes must reproduce the parallel fused pass bit for bit"
    );
}

/// The literal matrix formulation on the rayon pool gives the serial run's bits (every entry
/// and row sum in the same order; the second evaluation also reuses the first's vectors,
/// stale values and all), and its product is nalgebra-sparse's own CSR matrix-vector
/// product.
#[test]
fn the_matrix_formulation_is_the_same_on_any_execution_and_its_product_the_crates() {
    use sph::reference::matrix_reference::Interaction;
    let (p, domain, params, pairs) = wall_set(11, 40, Viscosity::Morris { nu: 1e-3 });
    let scheme = MatrixReference::new(params);
    let run = |exec| {
        let mut out = Rates::zeros(p.len());
        evaluate(&scheme, (&p, &pairs, &domain), RateSet::All, exec, &mut out);
        out
    };
    let serial = run(Execution::Serial);
    assert!(serial.drho.iter().any(|&v| v != 0.0));
    assert_eq!(
        serial,
        run(Execution::Parallel),
        "serial and parallel differ"
    );

    let mut inter = Interaction::new(&pairs, Execution::Parallel, Default::default());
    let vals: Vec<f64> = (0..inter.nnz()).map(|k| (k as f64 * 0.37).sin()).collect();
    let v: Vec<f64> = (0..p.len()).map(|i| p.volume(i)).collect();
    let ours = inter.product(|k, _, _| vals[k], &v);
    let crates = &inter.matrix * &nalgebra::DVector::from_vec(v.clone());
    let scale = crates.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let worst = ours
        .iter()
        .zip(crates.iter())
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(
        worst <= 1e-14 * scale,
        "product differs from nalgebra-sparse's by {worst:e} (scale {scale:e})"
    );
}
