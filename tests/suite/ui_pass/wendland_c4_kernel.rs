//! A user's kernel written in the block: Wendland C4 as `w(q)`, its gradient derived by the
//! compiler and its normalisation checked when the block compiles. The scheme is the paper's
//! (`extends mueller2024`) with that kernel; term by term it equals the paper's block run with
//! the library's `wendland_c4`, and it passes the checks of every correct scheme.
use sph::check::catalog::{paper_block, CHECK_DX, CHECK_H};
use sph::check::{compare_terms, properties, DEFAULT_SETS, GRAVITY};
use sph::runtime::kernel::KernelChoice;
use sph::sph_scheme;

sph_scheme! {
    /// The paper's scheme with a Wendland C4 kernel of its own.
    pub scheme PaperC4 extends mueller2024 {
        kernel my_wendland_c4 {
            support: 2;
            sigma_2: 9 / (4 * pi);
            sigma_3: 495 / (256 * pi);
            w(q) = pow(1 - q / 2, 6) * (35 / 12 * q * q + 3 * q + 1);
        }
        kernel: my_wendland_c4;
    }
}

fn scheme() -> PaperC4 {
    let params = PaperC4Params {
        c0: 20.0,
        rho0: 1000.0,
        nu: 1e-3,
        delta: 0.1,
    };
    PaperC4::new(CHECK_H, params)
        .with_effects(&["diffusion", "viscosity", "gravity"])
        .unwrap()
}

#[test]
fn the_block_kernel_is_the_library_wendland_c4() {
    let library_c4 = KernelChoice::of(&sph::kernels::WENDLAND_C4);
    let parent_with_c4 = paper_block(library_c4, &["diffusion", "viscosity", "gravity"]);
    let table = compare_terms(&scheme(), &parent_with_c4, &DEFAULT_SETS, CHECK_DX, GRAVITY);
    println!("PaperC4 vs mueller2024 with the library's wendland_c4:\n{table}");
    for (effect, field) in [
        ("continuity", "rho"),
        ("diffusion", "rho"),
        ("pressure", "u"),
        ("viscosity", "u"),
    ] {
        // the same w(q), so the same coefficients: equal to the last bit
        assert_eq!(
            table.difference(effect, field),
            Some(0.0),
            "{effect}\n{table}"
        );
    }
    // and it is not the paper's default kernel
    let paper = paper_block(
        KernelChoice::of(&sph::kernels::WENDLAND_C2),
        &["diffusion", "viscosity", "gravity"],
    );
    let against_c2 = compare_terms(&scheme(), &paper, &DEFAULT_SETS, CHECK_DX, GRAVITY);
    assert!(against_c2.kernels.is_some(), "{against_c2}");
    assert!(
        against_c2.difference("pressure", "u").unwrap() > 1e-3,
        "{against_c2}"
    );
}

#[test]
fn the_scheme_with_its_kernel_passes_the_checks_of_every_correct_scheme() {
    let report = properties(&scheme(), CHECK_DX);
    println!("{report}");
    assert!(report.holds(), "{report}");
}
