// The effects a `reproduces` item lists must exist, each once, and one order of a field is
// claimed in one item: each mistake is an error on its token.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Bad extends mueller2024 {
        reproduces: constant(u) in continuity, viscossity, continuity;
        reproduces: linear(rho) in diffusion;
        reproduces: linear(rho) in diffusion_fluid;
    }
}

fn main() {}
