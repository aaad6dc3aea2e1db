// A parameter no term reads is an error on its name (here `nu`, declared for a viscous term
// that was never written, and `gamma`, left over): `c0` and `rho0` are read by the runtime.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s, gamma: 1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j) + body_force;
        d(x)/dt = u;
    }
}

fn main() {}
