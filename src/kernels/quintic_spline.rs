//! The quintic B-spline (Morris, Fox & Zhu 1997), support `3h`.

use sph_macros::sph_kernel;

sph_kernel! {
    /// Quintic B-spline (Morris, Fox & Zhu 1997), support 3h.
    pub kernel quintic_spline {
        support: 3;
        sigma_1: 1 / 120;
        sigma_2: 7 / (478 * pi);
        sigma_3: 1 / (120 * pi);
        w(q) = select(
            q < 1,
            pow(3 - q, 5) - 6 * pow(2 - q, 5) + 15 * pow(1 - q, 5),
            select(q < 2, pow(3 - q, 5) - 6 * pow(2 - q, 5), pow(3 - q, 5))
        );
    }
}
