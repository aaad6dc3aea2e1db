// A kernel piece is a polynomial, or one times the exponential of a polynomial: a division
// by an expression of q, an unknown name and a real power are refused, each on its tokens.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel odd {
            support: 2;
            sigma_2: 1;
            w(q) = select(q < 1, 1 / (1 + q * q), select(q < 1.5, pow(2 - r, 3), pow(2 - q, 2.5)));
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
