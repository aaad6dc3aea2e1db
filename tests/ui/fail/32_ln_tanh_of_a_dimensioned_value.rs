// `ln` and `tanh` take dimensionless arguments; each error is on its own argument.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect a: d(rho)/dt += rho_i * ln(rho_i) / h * 0;
        effect b: d(u)/dt += body_force * tanh(c0);
        d(x)/dt = u;
    }
}

fn main() {}
