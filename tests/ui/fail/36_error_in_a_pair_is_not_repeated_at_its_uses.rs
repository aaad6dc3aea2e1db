// A pair definition with an error is reported once: the terms that use it do not add
// `unknown name` errors.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair bad_ij = rho_j + u_j;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += sum_j(bad_ij * W_ij * V_j) * h;
        d(u)/dt += body_force + sum_j(bad_ij * gradW_ij) * c0;
        d(x)/dt = u;
    }
}

fn main() {}
