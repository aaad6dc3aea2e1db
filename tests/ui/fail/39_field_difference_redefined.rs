// `rho_ij` is built in (rho_i - rho_j): a pair definition of that name is refused.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair rho_ij = rho_j - rho_i;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += 0.1 * h * c0 * sum_j(2 * rho_ij * dot(dx_ij, gradW_ij) / r2_ij * V_j);
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

fn main() {}
