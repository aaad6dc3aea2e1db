// `clamp`'s bounds have the value's unit and come in order (low, high).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (clamp(rho, rho0, 2 * rho0) - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect a: d(rho)/dt += clamp(rho_i, 0, c0) / h * 0;
        effect b: d(u)/dt += body_force * clamp(c0 / c0, 2, 1);
        d(x)/dt = u;
    }
}

fn main() {}
