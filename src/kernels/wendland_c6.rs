//! Wendland C6 (Wendland 1995), support `2h`; the normalisation of Dehnen & Aly (2012),
//! Table 1, with their support `H = 2h`.

use sph_macros::sph_kernel;

sph_kernel! {
    /// Wendland C6 (Wendland 1995), support 2h.
    pub kernel wendland_c6 {
        support: 2;
        sigma_2: 39 / (14 * pi);
        sigma_3: 1365 / (512 * pi);
        w(q) = pow(1 - q / 2, 8) * (4 * q * q * q + 25 / 4 * q * q + 4 * q + 1);
    }
}
