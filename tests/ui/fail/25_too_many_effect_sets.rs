// Five switchable pair effects combine in 32 ways: more than the compiler specialises
// without being told which sets to compile.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect a: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect b: d(rho)/dt += -rho_i * sum_j(dot(u_j, gradW_ij) * V_j);
        effect c: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        effect d: d(u)/dt += -1 / rho_i * sum_j(p_j * gradW_ij * V_j);
        effect e: d(u)/dt += nu / rho_i * sum_j((rho_i + rho_j) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * (ug_j - u_i) * V_j);
        d(x)/dt = u;
    }
}

fn main() {}
