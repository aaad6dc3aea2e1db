// Pieces must meet: w is continuous, and so is its slope (the gradient).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel broken_spline {
            support: 2;
            sigma_2: 10 / (7 * pi);
            w(q) = select(q < 1, 1 - 3 / 2 * q * q + 3 / 4 * q * q * q, pow(2 - q, 3) / 2);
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
