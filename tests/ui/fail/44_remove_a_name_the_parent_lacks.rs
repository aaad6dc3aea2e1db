// `remove:` names what the parent has: an effect, parameter, field or pair value. A name it
// lacks is an error on that name, with a suggestion; the other names are removed as asked.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Mine extends mueller2024 {
        remove: diffusion_fluids, viscosity_morris;
    }
}

fn main() {}
