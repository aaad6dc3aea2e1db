// An unknown entry in a kernel item lists the ones there are; the rest of the block is
// still checked (the unknown name below is reported too).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel bare {
            support: 2;
            radius: 2;
            w(q) = pow(1 - q / 2, 4) * (2 * q + 1);
        }
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rhoo_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

fn main() {}
