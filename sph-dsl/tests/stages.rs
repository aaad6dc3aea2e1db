//! Each stage of the compiler on the paper's scheme: snapshots of the checked scheme, the
//! plan and the formatted expansion; determinism; and the unit checker on the paper's §1
//! diffusion term as printed.

use proc_macro2::TokenStream;
use sph_dsl::compile;
use std::str::FromStr;

fn paper() -> TokenStream {
    TokenStream::from_str(include_str!("fixtures/mueller2024.rs.txt")).unwrap()
}

/// The paper's block with its diffusion term replaced.
fn with_diffusion(term: &str) -> TokenStream {
    let text = include_str!("fixtures/mueller2024.rs.txt");
    let start = text.find("effect diffusion").unwrap();
    let end = start + text[start..].find(";\n").unwrap() + 1;
    TokenStream::from_str(&format!(
        "{}effect diffusion: d(rho)/dt += {term};{}",
        &text[..start],
        &text[end..]
    ))
    .unwrap()
}

fn errors(tokens: TokenStream) -> Vec<String> {
    match compile(tokens) {
        Ok(_) => vec![],
        Err((diag, _)) => diag.messages(),
    }
}

#[test]
fn checked_scheme_snapshot() {
    let c = compile(paper()).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    insta::assert_snapshot!("checked", c.checked.to_string());
}

#[test]
fn plan_snapshot() {
    let c = compile(paper()).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    insta::assert_snapshot!("plan", c.plan.to_string());
}

#[test]
fn graph_snapshot() {
    let c = compile(paper()).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    insta::assert_snapshot!("graph", c.graph.to_string());
}

#[test]
fn every_stage_prints_and_the_expansion_carries_them() {
    let c = compile(paper()).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    let expansion = c.expansion().to_string();
    for s in sph_dsl::STAGES {
        let text = c.stage(s).unwrap();
        assert!(!text.is_empty(), "{s}");
        // Each stage's text is a string literal of the expansion (`emit`: all but STAGES).
        let literal = proc_macro2::Literal::string(&text).to_string();
        assert!(expansion.contains(&literal), "{s}");
    }
    assert!(!c.stage("emit").unwrap().contains("pub const STAGES"));
    assert!(expansion.contains("pub const STAGES"));
    assert!(c.stage("typed").is_none());
}

#[test]
fn expansion_snapshot() {
    let c = compile(paper()).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    let file: syn::File = syn::parse2(c.tokens).expect("the expansion is valid Rust");
    insta::assert_snapshot!("expansion", prettyplease::unparse(&file));
}

#[test]
fn expanding_twice_gives_identical_tokens() {
    let a = sph_dsl::expand(paper()).to_string();
    let b = sph_dsl::expand(paper()).to_string();
    assert_eq!(a, b);
}

#[test]
fn fusion_shares_geometry_and_splits_passes_by_rate() {
    let c = compile(paper()).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    let plan = &c.plan;
    assert_eq!(plan.passes.len(), 2, "a density pass and a momentum pass");
    for pass in &plan.passes {
        // one dx, one kernel evaluation per pair however many sums use them
        let dx = pass
            .pair_nodes
            .iter()
            .filter(|&&n| {
                matches!(
                    plan.graph.node(n),
                    sph_dsl::graph::Node::Pair(sph_dsl::builtins::PairTerm::Dx)
                )
            })
            .count();
        assert_eq!(dx, 1);
        assert_eq!(pass.sums.len(), 2, "two sums share each pass");
    }
    // W is never needed by this scheme, only F (gradW = F dx)
    assert!(plan
        .passes
        .iter()
        .all(|p| !p.pair_terms.contains(&sph_dsl::builtins::PairTerm::W)));
}

#[test]
fn printed_diffusion_term_is_a_unit_error() {
    let printed = "c0 * sum_j((rho_j - rho_i) * dot(dx_ij, gradW_ij) / r2_ij * V_j)";
    let e = errors(with_diffusion(printed));
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(
        e[0].contains("found `kg m^-4 s^-1`, expected `kg m^-3 s^-1`"),
        "{e:?}"
    );
    let corrected = "delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j)";
    assert!(errors(with_diffusion(corrected)).is_empty());
}

#[test]
fn every_error_in_a_block_is_reported() {
    let e = errors(with_diffusion(
        "sum_j(rhoo_j) + sum_j(sum_j(W_ij)) + sqrt(u_i)",
    ));
    assert!(e.len() >= 3, "{e:?}");
    assert!(
        e.iter().any(|m| m.contains("did you mean `rho_j`")),
        "{e:?}"
    );
    assert!(e.iter().any(|m| m.contains("nested `sum_j`")), "{e:?}");
    assert!(
        e.iter()
            .any(|m| m.contains("expected a scalar, found a vector")),
        "{e:?}"
    );
}

#[test]
fn restricting_to_an_effect_set_drops_what_only_the_others_need() {
    let c = compile(paper()).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    let plan = &c.plan;
    let names: Vec<&str> = plan.effects.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "continuity",
            "diffusion",
            "pressure",
            "viscosity",
            "gravity"
        ]
    );
    // continuity and pressure always on, gravity per row: diffusion x viscosity = 4 sets.
    assert_eq!(plan.variants.len(), 4);
    assert!(plan.complete);
    let bit = |name: &str| 1u64 << names.iter().position(|n| *n == name).unwrap();
    let all = plan.variants.iter().copied().max().unwrap();
    let no_viscosity = plan.restrict(all & !bit("viscosity"));
    let ug_j = (
        sph_dsl::builtins::Storage::Ug,
        sph_dsl::builtins::Locality::J,
    );
    let momentum = |p: &sph_dsl::plan::Plan| {
        p.pass(sph_dsl::plan::PassKind::Momentum)
            .map(|m| (m.sums.len(), m.gathers.contains(&ug_j)))
    };
    assert_eq!(momentum(plan), Some((2, true)));
    assert_eq!(momentum(&no_viscosity), Some((1, false)));
    assert!(!no_viscosity.to_string().contains("[viscosity]"));
    // The density pass is untouched.
    let density = |p: &sph_dsl::plan::Plan| {
        p.pass(sph_dsl::plan::PassKind::Density)
            .unwrap()
            .pair_nodes
            .clone()
    };
    assert_eq!(density(plan), density(&no_viscosity));
}

#[test]
fn a_pass_only_an_inactive_effect_needs_does_not_run() {
    // The momentum rate's only sum is viscous; gravity adds a per-row term.
    let text = include_str!("fixtures/mueller2024.rs.txt")
        .replace(
            "    effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);\n",
            "",
        )
        .replace("always: continuity, pressure;", "always: continuity;");
    let c = compile(TokenStream::from_str(&text).unwrap())
        .unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    let names: Vec<&str> = c.plan.effects.iter().map(|e| e.name.as_str()).collect();
    let bit = |name: &str| 1u64 << names.iter().position(|n| *n == name).unwrap();
    let set = bit("continuity") | bit("gravity");
    let p = c.plan.restrict(set);
    assert!(p.pass(sph_dsl::plan::PassKind::Momentum).is_none());
    assert!(p.pass(sph_dsl::plan::PassKind::Density).is_some());
    assert!(c
        .plan
        .restrict(set | bit("viscosity"))
        .pass(sph_dsl::plan::PassKind::Momentum)
        .is_some());
    // The generated momentum function for that set loops over rows only, not over pairs.
    let code = c.tokens.to_string();
    assert!(code.matches("for_each_row").count() >= 2, "{code}");
}

/// A block that evolves the pressure by its own rate (EDAC-like) instead of an equation of
/// state, its sound speed called `c`, with `extra` items added.
fn evolved_pressure(extra: &str, c: &str) -> TokenStream {
    TokenStream::from_str(&format!(
        "pub scheme Edac {{
            kernel: wendland_c2;
            param {c}: m/s, rho0: kg/m^3;
            field rho: kg/m^3, p: Pa, u: vec m/s;
            effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
            effect compressibility: d(p)/dt += rho_i * {c} * {c} * sum_j(dot(u_i - u_j, gradW_ij) * V_j);
            effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
            d(x)/dt = u;
            {extra}
        }}"
    ))
    .unwrap()
}

#[test]
fn an_evolved_pressure_shares_the_density_pass_and_needs_no_equation_of_state() {
    let c =
        compile(evolved_pressure("", "c0")).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    let plan = &c.plan;
    assert!(plan.evolves_p);
    let density = plan
        .pass(sph_dsl::plan::PassKind::Density)
        .expect("a density pass");
    assert_eq!(
        density.sums.len(),
        2,
        "the continuity and the pressure sums share one pass:\n{plan}"
    );
    assert_eq!(plan.passes.len(), 2, "{plan}");
    assert!(plan.to_string().contains("pressure evolved by d(p)/dt"));
}

#[test]
fn an_evolved_pressure_needs_c0_and_rho0_and_no_equation_of_state() {
    let e = errors(evolved_pressure("", "c"));
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(e[0].contains("`c0`") && e[0].contains("`rho0`"), "{e:?}");
    let e = errors(evolved_pressure("p = c0 * c0 * (rho - rho0);", "c0"));
    assert_eq!(e.len(), 1, "{e:?}");
    assert!(e[0].contains("already has an equation"), "{e:?}");
}
