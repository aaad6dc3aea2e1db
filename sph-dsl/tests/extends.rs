//! `extends` by expansion: a block that extends the library's `mueller2024` expands to the
//! same tokens as the block written out in full (`sph_dsl::extend` documents the rules).

use quote::quote;

fn expanded(tokens: proc_macro2::TokenStream) -> String {
    let c = sph_dsl::compile(tokens).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    c.tokens.to_string()
}

#[test]
fn replacing_one_effect_equals_the_block_written_out() {
    let extended = quote! {
        /// The paper's scheme with Fourtakas et al.'s hydrostatic-corrected diffusion.
        pub scheme Fourtakas2019 extends mueller2024 {
            remove: diffusion_fluid, viscosity_morris;
            effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i - rho0 * dot(body_force, dx_ij) / (c0 * c0)) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        }
    };
    let written_out = quote! {
        /// The paper's scheme with Fourtakas et al.'s hydrostatic-corrected diffusion.
        pub scheme Fourtakas2019 {
            kernel: wendland_c2;
            param c0: m/s, rho0: kg/m^3, nu: m^2/s, delta: 1;
            field rho: kg/m^3, p: Pa, u: vec m/s;
            pair pi_ij = 2 * (d + 2) * dot(ug_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
            p = c0 * c0 * (rho - rho0);
            effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
            effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i - rho0 * dot(body_force, dx_ij) / (c0 * c0)) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
            effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
            effect viscosity: d(u)/dt += nu * rho0 / rho_i * sum_j(pi_ij * gradW_ij * V_j);
            effect gravity: d(u)/dt += body_force;
            d(x)/dt = u;
            limit viscous: nu;
            conserves: momentum;
            reproduces: constant(u) in continuity, viscosity;
            reproduces: constant(rho) in diffusion;
            always: continuity, pressure;
        }
    };
    assert_eq!(expanded(extended), expanded(written_out));
}

#[test]
fn additions_follow_the_parents_items_and_redefinitions_stay_in_place() {
    let extended = quote! {
        pub scheme Stressed extends mueller2024 {
            kernel: cubic_spline;
            param nu: m^2/s, eps: 1;
            remove: diffusion_fluid;
            effect artificial_stress: d(u)/dt += -eps / rho_i * sum_j((max(-p_i, 0) + max(-p_j, 0)) * pow(W_ij / W_dp, 4) * gradW_ij * V_j);
            exclusive: artificial_stress, viscosity_morris;
        }
    };
    let written_out = quote! {
        pub scheme Stressed {
            kernel: cubic_spline;
            param c0: m/s, rho0: kg/m^3, nu: m^2/s, delta: 1;
            field rho: kg/m^3, p: Pa, u: vec m/s;
            pair pi_ij = 2 * (d + 2) * dot(ug_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
            p = c0 * c0 * (rho - rho0);
            effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
            effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
            effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
            effect viscosity: d(u)/dt += nu * rho0 / rho_i * sum_j(pi_ij * gradW_ij * V_j);
            effect viscosity_morris: d(u)/dt += nu / rho_i * sum_j((rho_i + rho_j) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * (ug_j - u_i) * V_j);
            effect gravity: d(u)/dt += body_force;
            d(x)/dt = u;
            limit viscous: nu;
            conserves: momentum;
            reproduces: constant(u) in continuity, viscosity, viscosity_morris;
            reproduces: constant(rho) in diffusion;
            always: continuity, pressure;
            exclusive: viscosity, viscosity_morris;
            param eps: 1;
            effect artificial_stress: d(u)/dt += -eps / rho_i * sum_j((max(-p_i, 0) + max(-p_j, 0)) * pow(W_ij / W_dp, 4) * gradW_ij * V_j);
            exclusive: artificial_stress, viscosity_morris;
        }
    };
    assert_eq!(expanded(extended), expanded(written_out));
}

#[test]
fn removing_the_continuity_effect_and_a_parameter_trims_always_and_exclusive() {
    let extended = quote! {
        pub scheme Becker2007 extends mueller2024 {
            remove: continuity, diffusion, diffusion_fluid, delta;
            param rho_floor: kg/m^3;
            rho = max(rho_floor, m_i * W0 + sum_j(m_j * W_ij));
        }
    };
    let written_out = quote! {
        pub scheme Becker2007 {
            kernel: wendland_c2;
            param c0: m/s, rho0: kg/m^3, nu: m^2/s;
            field rho: kg/m^3, p: Pa, u: vec m/s;
            pair pi_ij = 2 * (d + 2) * dot(ug_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
            p = c0 * c0 * (rho - rho0);
            effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
            effect viscosity: d(u)/dt += nu * rho0 / rho_i * sum_j(pi_ij * gradW_ij * V_j);
            effect viscosity_morris: d(u)/dt += nu / rho_i * sum_j((rho_i + rho_j) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * (ug_j - u_i) * V_j);
            effect gravity: d(u)/dt += body_force;
            d(x)/dt = u;
            limit viscous: nu;
            conserves: momentum;
            // The claim on `rho` lost all its effects and went.
            reproduces: constant(u) in viscosity, viscosity_morris;
            always: pressure;
            exclusive: viscosity, viscosity_morris;
            param rho_floor: kg/m^3;
            rho = max(rho_floor, m_i * W0 + sum_j(m_j * W_ij));
        }
    };
    assert_eq!(expanded(extended), expanded(written_out));
}

#[test]
fn a_child_inherits_the_parents_claims_and_limits_and_may_withdraw_or_replace_them() {
    let compile =
        |tokens| sph_dsl::compile(tokens).unwrap_or_else(|(d, _)| panic!("{:?}", d.messages()));
    let inherited = compile(quote! {
        pub scheme Same extends mueller2024 {}
    });
    assert_eq!(
        inherited.checked.conserves,
        [sph_dsl::check::Conserved::Momentum]
    );
    assert_eq!(inherited.checked.limits.len(), 1);
    assert_eq!(inherited.checked.limits[0].params, ["nu"]);
    let changed = compile(quote! {
        pub scheme Drag extends mueller2024 {
            conserves: none;
            limit viscous: 2 * nu;
            param k: 1/s;
            effect drag: d(u)/dt += -k * u;
        }
    });
    assert!(changed.checked.conserves.is_empty());
    assert_eq!(changed.checked.limits.len(), 1);
    assert_eq!(changed.checked.limits[0].expr.to_string(), "(2 * param#2)");
}

/// Any library scheme can be extended, also one that extends another: extending `crespo2015`
/// (itself `extends mueller2024`) equals extending the paper's block with crespo2015's items
/// and the change written out.
#[test]
fn extending_a_scheme_that_extends_equals_its_items_written_out() {
    let extended = quote! {
        pub scheme Mine extends crespo2015 {
            param beta: 1;
            effect viscosity: d(u)/dt += alpha * c0 * sum_j(m_j * select(mu_ij < 0, -mu_ij * (beta * mu_ij / c0 - 1), 0) * 2 / (rho_i + rho_j) * gradW_ij);
        }
    };
    let written_out = quote! {
        pub scheme Mine extends mueller2024 {
            remove: nu, pi_ij, viscosity_morris, diffusion_fluid;
            param alpha: 1;
            param beta: 1;
            pair mu_ij = h * dot(u_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
            p = c0 * c0 * rho0 / 7 * (pow(rho / rho0, 7) - 1);
            effect continuity: d(rho)/dt += sum_j(m_j * dot(u_i - u_j, gradW_ij));
            effect pressure: d(u)/dt += -sum_j(m_j * (p_i / (rho_i * rho_i) + p_j / (rho_j * rho_j)) * gradW_ij);
            effect viscosity: d(u)/dt += alpha * c0 * sum_j(m_j * select(mu_ij < 0, -mu_ij * (beta * mu_ij / c0 - 1), 0) * 2 / (rho_i + rho_j) * gradW_ij);
            limit viscous: alpha * h * c0 / (2 * (d + 2));
        }
    };
    assert_eq!(expanded(extended), expanded(written_out));
}
