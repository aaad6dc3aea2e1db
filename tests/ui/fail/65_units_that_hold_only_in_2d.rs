// A term whose units hold in 2D but not in 3D (`h * W_ij` is dimensionless only where W is
// m^-2) is an error in a block checked for both (the default), saying which dimension; the
// same block with `dimensions: 2;` compiles (see the second block).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Both {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect smoothing: d(rho)/dt += c0 / h * sum_j((rho_j - rho_i) * h * h * W_ij);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        d(x)/dt = u;
    }
}

sph_scheme! {
    pub scheme Flat {
        kernel: wendland_c2;
        dimensions: 2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect smoothing: d(rho)/dt += c0 / h * sum_j((rho_j - rho_i) * h * h * W_ij);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        d(x)/dt = u;
    }
}

fn main() {
    let _ = Flat::<2>::DIMENSIONS;
}
