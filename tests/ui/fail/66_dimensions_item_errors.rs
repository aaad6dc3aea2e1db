// `dimensions` lists 1, 2 or 3, each once, in one item: a 4, a repeated number and a second
// item are each an error on its token.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Four {
        kernel: wendland_c2;
        dimensions: 2, 4;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        d(x)/dt = u;
    }
}

sph_scheme! {
    pub scheme Twice {
        kernel: wendland_c2;
        dimensions: 2, 3, 2;
        dimensions: 3;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        d(x)/dt = u;
    }
}

fn main() {}
