//! Rate terms may read the run's constants `dp` (the initial particle spacing) and
//! `W_dp = W(dp)`: here a repulsion that grows as a pair closes in below one spacing, the
//! shape of Monaghan's (2000) artificial stress, `-c0^2 (dp/h) sum_j (W_ij / W_dp)^4 gradW_ij V_j`.
use sph::sph_scheme;
use sph_runtime::kernel::{Kernel, KernelChoice, SmoothingKernel};
use sph_runtime::neighbours::brute_force;
use sph_runtime::pair_pass::Execution;
use sph_runtime::{Domain, Particle, Particles, RateContext, RateSet, Rates, Scheme, Vector2};

sph_scheme! {
    pub scheme Repelled {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * (rho - rho0);
        d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        d(u)/dt += -c0 * c0 * dp / h * sum_j(pow(W_ij / W_dp, 4) * gradW_ij * V_j);
        d(x)/dt = u;
    }
}

#[test]
fn a_rate_term_reads_the_spacing_and_the_kernel_there() {
    let (dp, h) = (0.1, 0.13);
    let scheme = Repelled::new(
        h,
        RepelledParams {
            c0: 10.0,
            rho0: 1.0,
        },
    );
    // Two particles half a spacing apart.
    let at = |x: f64| Particle {
        x: Vector2::new(x, 0.5),
        u: Vector2::zeros(),
        rho: 1.0,
        p: 0.0,
        m: dp * dp,
    };
    let p = Particles::new(&[at(0.5), at(0.5 + 0.5 * dp)], &[]);
    let domain = Domain::new(Vector2::zeros(), Vector2::new(1.0, 1.0));
    let kernel = Kernel::new(KernelChoice::of(&sph::kernels::WENDLAND_C2), h, 2);
    let pairs = brute_force(&p.x, &domain, kernel.support());
    let mut out = Rates::zeros(p.len());
    let ctx = RateContext {
        particles: &p,
        pairs: &pairs,
        domain: &domain,
        body_force: Vector2::zeros(),
        wall_density_rates: false,
        set: RateSet::All,
        exec: Execution::Serial,
        spacing: dp,
    };
    scheme.rates(&ctx, &mut out);
    // By hand: gradW_ij = F dx_ij with dx_ij = x_j - x_i, V_j = m / rho.
    let dx = Vector2::new(0.5 * dp, 0.0);
    let (w, f) = kernel.w_f(dx.norm_squared());
    let expected = -100.0 * (dp / h) * (w / kernel.w(dp * dp)).powi(4) * f * (dp * dp) * dx;
    assert!(
        (out.du[0] - expected).norm() < 1e-12 * expected.norm(),
        "{} vs {expected}",
        out.du[0]
    );
    // Pushed apart: particle 0 towards -x.
    assert!(out.du[0].x < 0.0 && out.du[1].x > 0.0);
}
