//! The paper's scheme compiled from its `sph_scheme!` block computes the same rates as the
//! hand-written loop and matrix references (1e-12 relative, random sets with walls and
//! periodic axes), and over 200 steps of the dam break the positions agree to 1e-9.

mod common;

use sph::check::{compare, DEFAULT_SETS};
use sph::reference::{LoopReference, MatrixReference, PaperWcsph, Viscosity};
use sph::schemes::catalog::paper;
use sph::schemes::*;
use sph_runtime::kernel::KernelKind;
use sph_runtime::Scheme;

const DX: f64 = 0.1;
const H: f64 = 0.13;

fn cases() -> Vec<(Box<dyn Scheme<2>>, PaperWcsph)> {
    let visc = Viscosity::Paper { nu: 1e-3 };
    vec![
        (
            Box::new(Mueller2024::new(
                H,
                Mueller2024Params {
                    c0: 20.0,
                    rho0: 1000.0,
                    nu: 1e-3,
                    delta: 0.1,
                },
            )),
            paper(KernelKind::WendlandC2, true, visc),
        ),
        (
            Box::new(Mueller2024FluidDiffusion::new(
                H,
                Mueller2024FluidDiffusionParams {
                    c0: 20.0,
                    rho0: 1000.0,
                    nu: 1e-3,
                    delta: 0.1,
                },
            )),
            paper(KernelKind::WendlandC2, false, visc),
        ),
        (
            Box::new(Mueller2024Morris::new(
                H,
                Mueller2024MorrisParams {
                    c0: 20.0,
                    rho0: 1000.0,
                    nu: 1e-3,
                    delta: 0.1,
                },
            )),
            paper(
                KernelKind::Gaussian { cutoff: 3.0 },
                true,
                Viscosity::Morris { nu: 1e-3 },
            ),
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

#[test]
fn a_mismatched_reference_is_detected() {
    // Negative control: diffusion with walls against a fluid-only reference must differ.
    let generated = Mueller2024::new(
        H,
        Mueller2024Params {
            c0: 20.0,
            rho0: 1000.0,
            nu: 1e-3,
            delta: 0.1,
        },
    );
    let wrong = LoopReference::new(paper(
        KernelKind::WendlandC2,
        false,
        Viscosity::Paper { nu: 1e-3 },
    ));
    let report = compare(&generated, &wrong, &DEFAULT_SETS, DX);
    assert!(report.drho > 1e-6, "{report}");
}

#[test]
fn dam_break_positions_agree_over_200_steps() {
    use sph::scenes::spec::Implementation;
    let mut runs = Vec::new();
    for implementation in [Implementation::Loop, Implementation::Generated] {
        let mut spec = common::scene("dam_break");
        spec.scheme.implementation = implementation;
        let mut scene = spec.build().unwrap();
        for _ in 0..200 {
            scene.sim.step().unwrap();
        }
        runs.push(scene.sim.particles);
    }
    let (a, b) = (&runs[0], &runs[1]);
    let scale = a.x.iter().map(|x| x.norm()).fold(0.0, f64::max);
    let diff =
        a.x.iter()
            .zip(&b.x)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max);
    let moved =
        a.x.iter()
            .zip(&common::scene("dam_break").build().unwrap().sim.particles.x)
            .map(|(x, y)| (x - y).norm())
            .fold(0.0, f64::max);
    println!("dam break, 200 steps: generated vs loop positions differ by {:.3e} relative (largest displacement {moved:.3e})", diff / scale);
    assert!(moved > 1e-4, "the particles must have moved");
    assert!(diff / scale < 1e-9);
}
