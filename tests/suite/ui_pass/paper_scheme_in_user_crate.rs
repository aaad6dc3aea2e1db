//! The paper's scheme block (src/schemes/mueller2024_paper_wcsph.rs) in a user crate that depends
//! only on `sph` and imports only `sph::sph_scheme`: the generated code must name the runtime
//! through a path that resolves from here.
use sph::sph_scheme;

sph_scheme! {
    /// The paper's scheme: continuity, Molteni–Colagrossi diffusion over all neighbours
    /// (walls included), pressure in the `(p_i + p_j)` form, the paper's viscous term and
    /// the scene's body force.
    pub scheme Mueller2024 {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s, delta: 1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair pi_ij = 2 * (d + 2) * dot(ug_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        effect viscosity: d(u)/dt += nu * rho0 / rho_i * sum_j(pi_ij * gradW_ij * V_j);
        effect gravity: d(u)/dt += body_force;
        d(x)/dt = u;
        limit viscous: nu;
        conserves: momentum;
    }
}

#[test]
fn compiles_and_runs() {
    let params = Mueller2024Params {
        c0: 20.0,
        rho0: 1000.0,
        nu: 1e-3,
        delta: 0.1,
    };
    let s2 = Mueller2024::<2>::new(0.01, params);
    let s3 = Mueller2024::<3>::new(
        0.01,
        Mueller2024Params {
            c0: 20.0,
            rho0: 1000.0,
            nu: 1e-3,
            delta: 0.1,
        },
    );
    // Through the runtime trait, as the simulator drives it.
    let schemes: Vec<Box<dyn sph::runtime::Scheme<2>>> = vec![Box::new(s2.clone())];
    for s in &schemes {
        assert_eq!(s.pressure(1000.0), 0.0);
        assert!((s.pressure(1001.0) - 400.0).abs() < 1e-9);
    }
    assert!((s2.dp_drho(1000.0) - 400.0).abs() < 1e-9);
    assert!((sph::runtime::Scheme::<3>::pressure(&s3, 1001.0) - 400.0).abs() < 1e-9);
}
