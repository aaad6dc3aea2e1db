//! Wendland C2 (Wendland 1995), support `2h`; the normalisation of Dehnen & Aly (2012),
//! Table 1, with their support `H = 2h`.

use sph_macros::sph_kernel;

sph_kernel! {
    /// Wendland C2 (Wendland 1995), support 2h.
    pub kernel wendland_c2 {
        support: 2;
        sigma_2: 7 / (4 * pi);
        sigma_3: 21 / (16 * pi);
        w(q) = pow(1 - q / 2, 4) * (2 * q + 1);
    }
}
