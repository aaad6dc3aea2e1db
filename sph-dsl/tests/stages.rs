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
