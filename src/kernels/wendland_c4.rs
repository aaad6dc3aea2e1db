//! Wendland C4 (Wendland 1995), support `2h`; the normalisation of Dehnen & Aly (2012),
//! Table 1, with their support `H = 2h`.

use sph_macros::sph_kernel;

sph_kernel! {
    /// Wendland C4 (Wendland 1995), support 2h.
    pub kernel wendland_c4 {
        support: 2;
        sigma_2: 9 / (4 * pi);
        sigma_3: 495 / (256 * pi);
        w(q) = pow(1 - q / 2, 6) * (35 / 12 * q * q + 3 * q + 1);
    }
}
