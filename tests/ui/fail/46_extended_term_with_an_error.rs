// An error in a term a block adds to its parent points at the block's own tokens; an
// inherited parameter that no term reads any more (`nu`, once both viscous effects are
// removed) is named too, with a hint to remove it.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Mine extends mueller2024 {
        remove: viscosity, viscosity_morris;
        effect diffusion: d(rho)/dt += delta * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / r2_ij * V_j);
    }
}

sph_scheme! {
    pub scheme Inviscid extends mueller2024 {
        remove: viscosity, viscosity_morris;
    }
}

fn main() {}
