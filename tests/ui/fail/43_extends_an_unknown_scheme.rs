// `extends` names a library block; a misspelt one is an error on the name, with a suggestion.
use sph::sph_scheme;

sph_scheme! {
    pub scheme Mine extends mueler2024 {
        remove: diffusion_fluid;
    }
}

fn main() {}
