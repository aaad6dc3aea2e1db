//! The checks `sph check` runs on any scheme (`sph::check::properties`, `compare_terms`):
//! every library scheme has the properties of a correct scheme and conserves momentum in the
//! terms written in antisymmetric form; blocks with a known defect fail the property that
//! defect breaks (so the checks can fail); the effect-by-effect table finds exactly the effect
//! a variant changes.

use sph::check::catalog::{catalog, find, CHECK_DX, CHECK_H};
use sph::check::{compare_terms, properties, DEFAULT_SETS, GRAVITY};
use sph::sph_scheme;

#[test]
fn every_library_scheme_has_the_properties_of_a_correct_scheme() {
    for e in catalog() {
        let scheme = e.make();
        // Every library block says it conserves momentum, so `holds` judges it too.
        assert_eq!(scheme.conserves(), ["momentum"], "{}", e.name);
        let report = properties(scheme.as_ref(), CHECK_DX);
        assert!(report.holds(), "{}:\n{report}", e.name);
        // Every pressure and viscous term of the library is pairwise antisymmetric.
        let conserving = report.conserving(1e-12);
        for r in &report.rows {
            if let Some(effect) = r.name.strip_prefix("momentum: ") {
                assert!(
                    conserving.contains(&effect),
                    "{}: {effect}\n{report}",
                    e.name
                );
            }
        }
        assert!(report.momentum("pressure").is_some(), "{}", e.name);
    }
}

/// The effect sets the 3D check runs for `table`: the default one, and the one with the
/// last alternative of every `exclusive` group (`diffusion_fluid`, `viscosity_morris`), so
/// that every effect of the library is on in one of them.
fn sets_3d(table: &sph_runtime::effects::EffectTable) -> Vec<sph_runtime::effects::EffectSet> {
    let names: Vec<&str> = table
        .effects
        .iter()
        .map(|e| e.name)
        .filter(|n| {
            table
                .exclusive
                .iter()
                .all(|g| !g.contains(n) || g.last() == Some(n))
        })
        .collect();
    let alternatives = table
        .select(&names)
        .expect("one effect of each group is a valid set");
    let mut sets = vec![table.default_set()];
    if alternatives != sets[0] {
        sets.push(alternatives);
    }
    sets
}

#[test]
fn every_library_scheme_has_the_properties_of_a_correct_scheme_in_3d() {
    // The same report as in 2D, on the 3D random sets (`sph::check::properties` is generic in
    // the dimension: 10^3 particles with three wall layers below along z, a periodic 10^3 box,
    // an 11^3 lattice at rest, a free 16^3 patch for the consistency claims).
    for s in sph::schemes::library() {
        assert_eq!(s.dimensions, [2, 3], "{}", s.name);
        for set in sets_3d(s.effects) {
            let scheme = (s.build_3d)(
                sph_runtime::kernel::Kernel::new(s.kernel, CHECK_H, 3),
                &sph::check::catalog::value,
                set,
            )
            .unwrap();
            let effects = set.names(s.effects).join(", ");
            let report = properties(scheme.as_ref(), CHECK_DX);
            assert!(report.holds(), "{} [{effects}] in 3D:\n{report}", s.name);
            let conserving = report.conserving(1e-12);
            for r in &report.rows {
                if let Some(effect) = r.name.strip_prefix("momentum: ") {
                    assert!(
                        conserving.contains(&effect),
                        "{} in 3D: {effect}\n{report}",
                        s.name
                    );
                }
            }
            assert!(report.momentum("pressure").is_some(), "{}", s.name);
            // The consistency claims were checked, not skipped.
            let claims = report
                .rows
                .iter()
                .filter(|r| r.name.starts_with("reproduces"))
                .count();
            assert!(claims > 0 || scheme.reproduces().is_empty(), "{}", s.name);
        }
    }
}

sph_scheme! {
    /// Defects a check must catch: a force that depends on where the particle is (breaks
    /// translation), a density source with no flow (breaks rest), a pressure gradient in
    /// the non-conservative `p_j` form (breaks momentum, which the block claims).
    pub scheme Defective {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, omega: 1/s;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect source: d(rho)/dt += rho0 * omega;
        effect pressure: d(u)/dt += -1 / rho_i * sum_j(p_j * gradW_ij * V_j);
        effect anchored: d(u)/dt += -omega * omega * x;
        d(x)/dt = u;
        conserves: momentum;
    }
}

fn defective(effects: &[&str]) -> Defective {
    Defective::new(
        CHECK_H,
        DefectiveParams {
            c0: 20.0,
            rho0: 1000.0,
            omega: 2.0,
        },
    )
    .with_effects(effects)
    .unwrap()
}

fn row(report: &sph::check::PropertyReport, name: &str) -> f64 {
    report
        .rows
        .iter()
        .find(|r| r.name == name)
        .unwrap_or_else(|| panic!("no row {name}"))
        .value
}

#[test]
fn each_defect_fails_the_property_it_breaks_and_only_that() {
    let clean = properties(&defective(&["continuity"]), CHECK_DX);
    assert!(clean.holds(), "{clean}");
    let anchored = properties(&defective(&["anchored"]), CHECK_DX);
    assert!(row(&anchored, "translation") > 1e-3, "{anchored}");
    assert!(row(&anchored, "renumbering") < 1e-10, "{anchored}");
    let source = properties(&defective(&["source"]), CHECK_DX);
    assert!(row(&source, "rest") > 1e-3, "{source}");
    assert!(row(&source, "translation") < 1e-10, "{source}");
    // The block claims momentum: the p_j form fails that row, and only that one.
    let pressure = properties(&defective(&["pressure"]), CHECK_DX);
    assert!(!pressure.holds(), "{pressure}");
    let failing: Vec<&str> = pressure
        .rows
        .iter()
        .filter(|r| !r.holds())
        .map(|r| r.name.as_str())
        .collect();
    assert_eq!(failing, ["momentum: pressure"], "{pressure}");
    let residual = pressure.momentum("pressure").unwrap();
    assert!(
        residual > 1e-3,
        "the p_j form conserves momentum? {residual}"
    );
    assert!(pressure.to_string().contains("says `conserves: momentum`"));
}

#[test]
fn in_3d_each_defect_fails_the_property_it_breaks() {
    let in_3d = |effects: &[&str]| {
        let params = DefectiveParams::<3> {
            c0: 20.0,
            rho0: 1000.0,
            omega: 2.0,
        };
        let scheme = Defective::<3>::new(CHECK_H, params)
            .with_effects(effects)
            .unwrap();
        properties(&scheme, CHECK_DX)
    };
    let clean = in_3d(&["continuity"]);
    assert!(clean.holds(), "{clean}");
    let anchored = in_3d(&["anchored"]);
    assert!(row(&anchored, "translation") > 1e-3, "{anchored}");
    assert!(row(&anchored, "renumbering") < 1e-10, "{anchored}");
    let source = in_3d(&["source"]);
    assert!(row(&source, "rest") > 1e-3, "{source}");
    let pressure = in_3d(&["pressure"]);
    assert!(pressure.momentum("pressure").unwrap() > 1e-3, "{pressure}");
    assert!(!pressure.holds(), "{pressure}");
}

#[test]
fn the_effect_table_finds_the_one_effect_a_variant_changes() {
    // fourtakas2019 is the paper's scheme with another diffusion term.
    let (a, b) = (find("fourtakas2019").unwrap(), find("mueller2024").unwrap());
    let table = compare_terms(
        a.make().as_ref(),
        b.make().as_ref(),
        &DEFAULT_SETS,
        CHECK_DX,
        GRAVITY,
    );
    println!("fourtakas2019 vs mueller2024:\n{table}");
    assert!(table.kernels.is_none());
    for (effect, field) in [
        ("continuity", "rho"),
        ("pressure", "u"),
        ("viscosity", "u"),
        ("gravity", "u"),
    ] {
        assert_eq!(
            table.difference(effect, field),
            Some(0.0),
            "{effect}\n{table}"
        );
    }
    // The hydrostatic correction rho0 g.dx / c0^2 against random 2% density noise.
    let d = table.difference("diffusion", "rho").unwrap();
    assert!((1e-3..0.5).contains(&d), "{d}\n{table}");
    assert!(table.only_first.is_empty() && table.only_second.is_empty());
    // Without gravity the correction vanishes: the same table is zero throughout.
    let still = compare_terms(
        a.make().as_ref(),
        b.make().as_ref(),
        &DEFAULT_SETS,
        CHECK_DX,
        sph_runtime::Vector2::zeros(),
    );
    assert!(still.rows.iter().all(|r| r.difference == 0.0), "{still}");
}

#[test]
fn the_viscous_limit_is_the_one_the_block_declares() {
    use sph::runtime::Scheme;
    use sph::schemes::{Crespo2015, Crespo2015Params, Mueller2024};
    // `limit viscous: nu;`, in force while an effect reading `nu` is on.
    let paper = Mueller2024::<2>::new(CHECK_H, sph::check::catalog::PAPER_PARAMS);
    assert_eq!(
        paper.kinematic_viscosity(),
        sph::check::catalog::PAPER_PARAMS.nu
    );
    let inviscid = paper.with_effects(&["gravity"]).unwrap();
    assert_eq!(inviscid.kinematic_viscosity(), 0.0);
    // `limit viscous: alpha * h * c0 / (2 * (d + 2));` (Monaghan 2005), in 2D and 3D.
    let (alpha, c0, h) = (0.02, 20.0, 0.013);
    let value = |n: &str| match n {
        "alpha" => Some(alpha),
        "c0" => Some(c0),
        "rho0" => Some(1000.0),
        "delta" => Some(0.1),
        _ => None,
    };
    let in_2d = Crespo2015::<2>::new(h, Crespo2015Params::from_fn(value).unwrap());
    let in_3d = Crespo2015::<3>::new(h, Crespo2015Params::from_fn(value).unwrap());
    let monaghan = |d: f64| alpha * h * c0 / (2.0 * (d + 2.0));
    assert!((in_2d.kinematic_viscosity() - monaghan(2.0)).abs() < 1e-18);
    assert!((in_3d.kinematic_viscosity() - monaghan(3.0)).abs() < 1e-18);
    assert_ne!(in_2d.kinematic_viscosity(), in_3d.kinematic_viscosity());
}

sph_scheme! {
    /// Claims a check must refuse: the Molteni–Colagrossi diffusion `(rho_j - rho_i)` is exact
    /// for a constant density but not for a linear one; the `(p_i + p_j)` pressure is not exact
    /// even for a constant one (`sum_j gradW_ij V_j` vanishes only on a regular lattice).
    pub scheme Overclaimed extends mueller2024 {
        reproduces: linear(rho) in diffusion;
        reproduces: constant(rho) in diffusion, pressure;
    }
}

#[test]
fn consistency_claims_hold_where_the_form_is_exact_and_fail_where_it_is_not() {
    // δ-SPH's renormalised correction: no diffusion of a linear density, to round-off.
    let delta = find("antuono2010").expect("in the catalog");
    let report = properties(delta.make().as_ref(), CHECK_DX);
    let exact = row(&report, "reproduces linear(rho): diffusion");
    assert!(exact < 1e-12, "{report}");
    // The paper's claims hold (the catalog test checks `holds` for every scheme).
    let paper = properties(find("mueller2024").unwrap().make().as_ref(), CHECK_DX);
    for name in [
        "reproduces constant(u): continuity",
        "reproduces constant(u): viscosity",
        "reproduces constant(rho): diffusion",
    ] {
        assert!(row(&paper, name) < 1e-12, "{name}\n{paper}");
    }
    // The overclaimed block fails exactly its two false rows, far above round-off.
    let scheme = Overclaimed::<2>::new(
        CHECK_H,
        OverclaimedParams {
            c0: 20.0,
            rho0: 1000.0,
            nu: 1e-6,
            delta: 0.1,
        },
    );
    assert_eq!(
        Overclaimed::<2>::REPRODUCES.len(),
        3,
        "the parent's constant(u) claim is kept, its constant(rho) one replaced"
    );
    let report = properties(&scheme, CHECK_DX);
    let failing: Vec<&str> = report
        .rows
        .iter()
        .filter(|r| !r.holds())
        .map(|r| r.name.as_str())
        .collect();
    assert_eq!(
        failing,
        [
            "reproduces constant(rho): pressure",
            "reproduces linear(rho): diffusion"
        ],
        "{report}"
    );
    assert!(
        row(&report, "reproduces linear(rho): diffusion") > 1e-3,
        "{report}"
    );
    assert!(
        row(&report, "reproduces constant(rho): pressure") > 1e-3,
        "{report}"
    );
    assert!(
        row(&report, "reproduces constant(rho): diffusion") < 1e-12,
        "{report}"
    );
    assert!(report.to_string().contains("says `reproduces`"), "{report}");
}
