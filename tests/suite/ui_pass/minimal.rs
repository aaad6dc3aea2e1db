//! The block every `fail/` case starts from compiles: each failing case differs from it only by
//! the error it shows.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Minimal {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

#[test]
fn compiles_and_runs() {
    use sph::runtime::Scheme;
    let s = Minimal::<2>::new(
        0.01,
        MinimalParams {
            c0: 10.0,
            rho0: 1000.0,
        },
    );
    assert_eq!(s.pressure(1000.0), 0.0);
}
