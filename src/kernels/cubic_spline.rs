//! The cubic B-spline (Monaghan & Lattanzio 1985), support `2h`.

use sph_macros::sph_kernel;

sph_kernel! {
    /// Cubic B-spline (Monaghan & Lattanzio 1985), support 2h.
    pub kernel cubic_spline {
        support: 2;
        sigma_1: 2 / 3;
        sigma_2: 10 / (7 * pi);
        sigma_3: 1 / pi;
        w(q) = select(q < 1, 1 - 3 / 2 * q * q + 3 / 4 * q * q * q, pow(2 - q, 3) / 4);
    }
}
