// A block is checked for 2D and 3D unless it says otherwise, so the kernel it defines needs
// `sigma_3` as well as `sigma_2`: the error names the kernel, the dimension and both ways out.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Flat {
        kernel wendland_flat {
            support: 2;
            sigma_2: 7 / (4 * pi);
            w(q) = pow(1 - q / 2, 4) * (2 * q + 1);
        }
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        d(x)/dt = u;
    }
}

fn main() {}
