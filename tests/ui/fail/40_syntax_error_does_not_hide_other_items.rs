// A syntax error in one item (an unknown kernel) does not hide another item's error
// (a real power of a dimensioned base), and adds no `no kernel` error.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: quintic;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += body_force * pow(c0, 0.5);
        d(x)/dt = u;
    }
}

fn main() {}
