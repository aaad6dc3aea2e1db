// Matrix values: `outer` takes vectors, `inverse` a matrix, a matrix multiplies a vector from
// the left, and an auxiliary field is defined by an equation, not evolved by a rate.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        field grad_rho: vec kg/m^4;
        grad_rho = sum_j((rho_j - rho_i) * gradW_ij * V_j) * inverse(sum_j(outer(gradW_ij, dx_ij) * V_j));
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j) + sum_j(inverse(r2_ij) * V_j);
        d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * outer(gradW_ij, r_ij) * V_j);
        d(grad_rho)/dt += grad_rho;
        d(x)/dt = u;
    }
}

fn main() {}
