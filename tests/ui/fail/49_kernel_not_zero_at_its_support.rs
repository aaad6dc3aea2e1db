// A compact kernel must vanish at its support (or be declared `truncated`).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel short {
            support: 2;
            sigma_2: 1;
            w(q) = pow(1 - q / 3, 4) * (4 * q / 3 + 1);
        }
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

fn main() {}
