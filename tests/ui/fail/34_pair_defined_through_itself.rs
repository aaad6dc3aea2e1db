// A pair value defined through itself is named as recursion (not as an unknown name), and its
// use in a rate adds no error of its own.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair q_ij = r_ij / h + q_ij;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += body_force + sum_j(q_ij * gradW_ij * V_j) * c0 * c0 * h;
        d(x)/dt = u;
    }
}

fn main() {}
