// `u_ij` (= u_i - u_j) is a pair value: outside `sum_j` it is an error that says what it is.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_ij, gradW_ij) * V_j) + dot(u_ij, u_ij) / h / c0 * rho0 * 0;
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

fn main() {}
