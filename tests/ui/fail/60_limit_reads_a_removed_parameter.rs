// The parent's `limit viscous: nu;` reads `nu`: removing `nu` without giving the block its
// own viscous limit is an error on the removed name (the limit is not silently dropped).
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad extends mueller2024 {
        remove: viscosity, viscosity_morris, nu;
        param alpha: 1;
        effect viscosity: d(u)/dt += alpha * h * c0 / rho_i * sum_j(dot(u_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h) * gradW_ij * m_j);
    }
}

fn main() {}
