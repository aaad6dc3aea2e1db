//! `pow` takes a negative integer power written as a literal (`-2` is a negation in Rust's
//! grammar), in a rate term and in the equation of state (whose derivative is taken).
use sph::sph_scheme;

sph_scheme! {
    pub scheme NegativePower {
        kernel: cubic_spline;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * rho0 * (1 - pow(rho / rho0, -1));
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(rho)/dt += 0 * c0 * rho0 * h * pow(h, -2);
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

#[test]
fn compiles_and_runs() {
    let s = NegativePower::<2>::new(
        0.01,
        NegativePowerParams {
            c0: 10.0,
            rho0: 1000.0,
        },
    );
    // p = c0^2 rho0 (1 - rho0 / rho): dp/drho = c0^2 rho0^2 / rho^2 = c0^2 at rho = rho0.
    assert!((s.dp_drho(1000.0) - 100.0).abs() < 1e-9);
}
