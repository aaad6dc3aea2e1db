// The paper's §1 diffusion term as printed is not a density rate (kg m^-4 s^-1, not kg m^-3 s^-1).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += c0 * sum_j((rho_j - rho_i) * dot(dx_ij, gradW_ij) / r2_ij * V_j);
        d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

fn main() {}
