//! The paper's §1 diffusion term in Molteni & Colagrossi's dimensionally correct form (compare
//! `fail/08_unit_mismatch_paper_diffusion.rs`, the term as printed): `delta * h` restores the
//! missing length and `0.01 * h * h` regularises the pair denominator.
use sph::sph_scheme;

sph_scheme! {
    pub scheme CorrectedDiffusion {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, delta: 1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

#[test]
fn compiles_and_runs() {
    let _ = CorrectedDiffusion::<2>::new(
        0.01,
        CorrectedDiffusionParams {
            c0: 20.0,
            rho0: 1000.0,
            delta: 0.1,
        },
    );
}
