// A kernel a block defines may not take a library kernel's name.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel wendland_c2 {
            support: 2;
            sigma_2: 7 / (4 * pi);
            w(q) = pow(1 - q / 2, 4) * (2 * q + 1);
        }
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

fn main() {}
