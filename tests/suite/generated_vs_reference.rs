//! The paper's scheme compiled from its `sph_scheme!` block computes the same rates as the
//! hand-written loop and matrix references (1e-12 relative, random sets with walls and
//! periodic axes), in 2D and in 3D, and over 200 steps of the dam break (and 100 of the 3D
//! tank) the positions agree to 1e-9.

use crate::common;

use sph::check::catalog::{catalog, paper, paper_block, paper_block_3d, paper_in, CHECK_H};
use sph::check::{compare, DEFAULT_SETS};
use sph::reference::{Diffusion, LoopReference, MatrixReference, PaperWcsph, Viscosity};
use sph::schemes::{Mueller2024AsPrinted, Mueller2024AsPrintedParams};
use sph_runtime::kernel::{Kernel, KernelChoice};
use sph_runtime::Scheme;

const DX: f64 = 0.1;

/// The paper's block with an effect set, and the hand-written scheme with the same terms.
fn cases() -> Vec<(Box<dyn Scheme<2>>, PaperWcsph)> {
    let visc = Viscosity::Paper { nu: 1e-3 };
    let morris = Viscosity::Morris { nu: 1e-3 };
    let wendland = KernelChoice::of(&sph::kernels::WENDLAND_C2);
    let gaussian = KernelChoice {
        def: &sph::kernels::GAUSSIAN,
        support: 3.0,
    };
    let gaussian2 = KernelChoice {
        def: &sph::kernels::GAUSSIAN,
        support: 2.0,
    };
    let none = |p: PaperWcsph| PaperWcsph {
        diffusion: Diffusion::None,
        ..p
    };
    let case = |kernel, effects: &[&str], reference: PaperWcsph| {
        (
            Box::new(paper_block(kernel, effects)) as Box<dyn Scheme<2>>,
            reference,
        )
    };
    vec![
        case(
            wendland,
            &["diffusion", "viscosity", "gravity"],
            paper(wendland, true, visc),
        ),
        case(
            wendland,
            &["diffusion_fluid", "viscosity", "gravity"],
            paper(wendland, false, visc),
        ),
        case(
            gaussian,
            &["diffusion", "viscosity_morris", "gravity"],
            paper(gaussian, true, morris),
        ),
        // Effects switched off: the code specialised without them.
        case(
            wendland,
            &["viscosity", "gravity"],
            none(paper(wendland, true, visc)),
        ),
        case(
            wendland,
            &["diffusion", "gravity"],
            paper(wendland, true, Viscosity::None),
        ),
        case(
            gaussian,
            &["diffusion_fluid", "viscosity_morris", "gravity"],
            paper(gaussian, false, morris),
        ),
        // The paper's §1 as printed (its own block, ell = 1 in the sets' unit of length).
        (
            Box::new(Mueller2024AsPrinted::with_kernel(
                Kernel::new(gaussian2, CHECK_H, 2),
                Mueller2024AsPrintedParams {
                    c0: 20.0,
                    rho0: 1000.0,
                    nu: 1e-3,
                    ell: 1.0,
                },
            )),
            PaperWcsph {
                diffusion: Diffusion::PaperPrinted,
                ..paper(gaussian2, true, visc)
            },
        ),
        // (The references always add the body force; `gravity` off is tested in the suite's `effects`.)
        case(
            wendland,
            &["gravity"],
            none(paper(wendland, true, Viscosity::None)),
        ),
    ]
}

#[test]
fn generated_rates_equal_both_references() {
    for (generated, params) in cases() {
        for reference in [
            &LoopReference::new(params) as &dyn Scheme<2>,
            &MatrixReference::new(params),
        ] {
            let report = compare(generated.as_ref(), reference, &DEFAULT_SETS, DX);
            println!("{} vs {}:\n{report}", generated.name(), reference.name());
            assert!(
                report.worst() < 1e-12,
                "{} vs {}: {report}",
                generated.name(),
                reference.name()
            );
        }
        assert!((generated.rho0() - 1000.0).abs() < 1e-12);
        assert!((generated.sound_speed() - 20.0).abs() < 1e-12);
        assert!((generated.density(generated.pressure(1003.0)) - 1003.0).abs() < 1e-12);
    }
}

/// Every catalog entry with a hand-written reference (the paper's block with each effect set
/// a reference covers, and the printed variant) against both references on the 3D sets:
/// the `2(d + 2)` of the viscous term, the kernels' 3D normalisation and the third
/// component of every vector, checked as in 2D.
#[test]
fn generated_rates_equal_both_references_in_3d() {
    let mut checked = 0;
    for e in catalog() {
        let Some(params) = e.reference else { continue };
        let generated = e.make_in::<3>();
        for reference in [
            &LoopReference::new(params(3)) as &dyn Scheme<3>,
            &MatrixReference::new(params(3)),
        ] {
            let report = compare(generated.as_ref(), reference, &DEFAULT_SETS, DX);
            println!("{} vs {} in 3D:\n{report}", e.name, reference.name());
            assert_eq!(report.dimension, 3);
            assert!(
                report.worst() < 1e-12,
                "{} vs {}: {report}",
                e.name,
                reference.name()
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 4, "the catalog's entries with a reference");
}

/// Negative controls in 3D: the reference with the kernel normalised for 2D, and the 3D
/// block against the fluid-only diffusion reference, both differ.
#[test]
fn in_3d_a_mismatched_reference_is_detected() {
    let wendland = KernelChoice::of(&sph::kernels::WENDLAND_C2);
    let generated = paper_block_3d(wendland, &["diffusion", "viscosity", "gravity"]);
    let visc = Viscosity::Paper { nu: 1e-3 };
    let mut flat = paper_in(3, wendland, true, visc);
    flat.kernel = Kernel::new(wendland, CHECK_H, 2);
    let report = compare(&generated, &LoopReference::new(flat), &DEFAULT_SETS, DX);
    assert!(report.du > 1e-3, "a 2D-normalised kernel in 3D: {report}");
    let fluid_only = LoopReference::new(paper_in(3, wendland, false, visc));
    let report = compare(&generated, &fluid_only, &DEFAULT_SETS, DX);
    assert!(report.drho > 1e-6, "{report}");
}

#[test]
fn a_mismatched_reference_is_detected() {
    // Negative control: diffusion with walls against a fluid-only reference must differ.
    let generated = paper_block(
        KernelChoice::of(&sph::kernels::WENDLAND_C2),
        &["diffusion", "viscosity"],
    );
    let wrong = LoopReference::new(paper(
        KernelChoice::of(&sph::kernels::WENDLAND_C2),
        false,
        Viscosity::Paper { nu: 1e-3 },
    ));
    let report = compare(&generated, &wrong, &DEFAULT_SETS, DX);
    assert!(report.drho > 1e-6, "{report}");
}

/// `spec` run `steps` steps by the hand-written loop reference and by the generated scheme,
/// in `D` dimensions: the largest position difference relative to the largest position,
/// and the largest displacement of the loop run from the start.
fn loop_against_generated<const D: usize>(
    spec: &sph::scenes::spec::SceneSpec,
    steps: usize,
) -> (f64, f64) {
    use sph::scenes::spec::Implementation;
    let start = spec.build_in::<D>().unwrap().sim.particles.x;
    let mut runs = Vec::new();
    for implementation in [Implementation::Loop, Implementation::Generated] {
        let mut spec = spec.clone();
        spec.scheme.implementation = implementation;
        let mut scene = spec.build_in::<D>().unwrap_or_else(|e| panic!("{e}"));
        for _ in 0..steps {
            scene.sim.step().unwrap();
        }
        runs.push(scene.sim.particles.x);
    }
    let largest = |a: &[sph_runtime::Vector<D>], b: &[sph_runtime::Vector<D>]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max)
    };
    let scale = runs[0].iter().map(|x| x.norm()).fold(0.0, f64::max);
    (
        largest(&runs[0], &runs[1]) / scale,
        largest(&runs[0], &start),
    )
}

#[test]
fn dam_break_positions_agree_over_200_steps() {
    let (diff, moved) = loop_against_generated::<2>(&common::scene("dam_break"), 200);
    println!("dam break, 200 steps: generated vs loop positions differ by {diff:.3e} relative (largest displacement {moved:.3e})");
    assert!(moved > 1e-4, "the particles must have moved");
    assert!(diff < 1e-9);
}

/// The 3D tank (`scenes/hydrostatic_tank_3d.toml`, H/dx = 8) run by the hand-written loop
/// reference (`implementation = "loop"`) and by the generated scheme: after 100 steps the
/// positions agree to 1e-9 relative.
#[test]
fn the_3d_tank_positions_agree_over_100_steps() {
    let mut spec = common::scene("hydrostatic_tank_3d");
    spec.discretisation.resolution = 8;
    let (diff, moved) = loop_against_generated::<3>(&spec, 100);
    println!("3D tank, 100 steps: generated vs loop positions differ by {diff:.3e} relative (largest displacement {moved:.3e} m)");
    assert!(moved > 1e-6, "the particles must have moved");
    assert!(diff < 1e-9);
}
