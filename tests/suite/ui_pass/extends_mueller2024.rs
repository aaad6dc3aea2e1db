//! A user's variant built on the library's block: the paper's scheme with Monaghan's (1992)
//! artificial viscosity in place of its viscous term, everything else inherited
//! (`extends mueller2024`). The effect table against `mueller2024` shows that only the
//! `viscosity` effect changed, and the variant passes the checks of every correct scheme.
use sph::check::catalog::{find, CHECK_DX, CHECK_H};
use sph::check::{compare_terms, properties, DEFAULT_SETS, GRAVITY};
use sph::sph_scheme;

sph_scheme! {
    /// `Pi_ij = -alpha h c0 mu_ij / rho_ij` on approaching pairs, `mu_ij = u_ij.x_ij / (r^2 + 0.01 h^2)`.
    pub scheme ArtificialViscosity extends mueller2024 {
        param alpha: 1;
        remove: diffusion_fluid;
        effect viscosity: d(u)/dt += alpha * h * c0 * sum_j(min(dot(u_ij, x_ij), 0) / (r2_ij + 0.01 * h * h) * 2 / (rho_i + rho_j) * gradW_ij * m_j);
    }
}

fn scheme() -> ArtificialViscosity {
    ArtificialViscosity::new(
        CHECK_H,
        ArtificialViscosityParams {
            c0: 20.0,
            rho0: 1000.0,
            nu: 1e-3,
            delta: 0.1,
            alpha: 0.02,
        },
    )
    .with_effects(&["diffusion", "viscosity", "gravity"])
    .unwrap()
}

#[test]
fn only_the_replaced_effect_differs_from_the_parent() {
    let parent = find("mueller2024").unwrap();
    let table = compare_terms(
        &scheme(),
        parent.make().as_ref(),
        &DEFAULT_SETS,
        CHECK_DX,
        GRAVITY,
    );
    println!("artificial viscosity vs mueller2024:\n{table}");
    for (effect, field) in [
        ("continuity", "rho"),
        ("diffusion", "rho"),
        ("pressure", "u"),
        ("gravity", "u"),
    ] {
        assert_eq!(
            table.difference(effect, field),
            Some(0.0),
            "{effect}\n{table}"
        );
    }
    assert!(table.difference("viscosity", "u").unwrap() > 0.1, "{table}");
    assert!(
        table.only_first.is_empty() && table.only_second.is_empty(),
        "{table}"
    );
}

#[test]
fn the_variant_passes_the_checks_of_every_correct_scheme() {
    let report = properties(&scheme(), CHECK_DX);
    println!("{report}");
    assert!(report.holds(), "{report}");
    assert!(report.momentum("viscosity").unwrap() < 1e-12, "{report}");
}
