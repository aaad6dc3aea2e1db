// Pair values that read each other in a cycle: one error naming the whole cycle, on the
// definition written first; a definition that reads the cycle and the rate that uses it are
// silent. Definitions may come in any order otherwise (`w_ij` reads `s_ij`, defined below).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair a_ij = b_ij * 2;
        pair w_ij = s_ij * W_ij;
        pair b_ij = c_ij + 1;
        pair c_ij = a_ij / 2;
        pair s_ij = r_ij / h;
        pair t_ij = a_ij + w_ij;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += body_force + sum_j(t_ij * gradW_ij * V_j) * c0 * c0 * h * h;
        d(x)/dt = u;
    }
}

fn main() {}
