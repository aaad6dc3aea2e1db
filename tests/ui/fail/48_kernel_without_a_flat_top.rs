// A kernel whose slope at q = 0 is not zero would give an infinite gradient F = -(1/r) dW/dr
// at r = 0 (coincident particles): refused on its w(q).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel cone {
            support: 2;
            sigma_2: 3 / (4 * pi);
            w(q) = pow(1 - q / 2, 3);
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
