//! The language's maths beyond `+ - * /`: `pow` with a real (here a parameter's) exponent,
//! `ln`, `tanh`, `sign`, `clamp`, units written `1/s`, and the paper's difference notation
//! `u_ij = u_i - u_j`, `x_ij = x_i - x_j = -dx_ij`. Each effect's contribution is compared with
//! the same sum written out by hand, and the equation of state's derivative (taken through
//! `powf`) with the closed form.
use crate::common;
use sph::sph_scheme;
use sph_runtime::kernel::{Kernel, KernelChoice, SmoothingKernel};
use sph_runtime::{Domain, Particle, Particles, Scheme, Vector2};

sph_scheme! {
    pub scheme Maths {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, gamma: 1, omega: 1/s;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        p = c0 * c0 * rho0 / gamma * (pow(rho / rho0, gamma) - 1);
        effect paper_notation: d(rho)/dt += rho_i * sum_j(dot(u_ij, gradW_ij) * V_j);
        effect logs: d(rho)/dt += rho0 * omega * sum_j(ln(rho_j / rho_i) * tanh(r_ij / h) * sign(rho_j - rho_i) * W_ij * V_j);
        effect clamped: d(u)/dt += omega * omega * sum_j(clamp(dot(u_ij, x_ij) / (c0 * h), -0.5, 0.5) * x_ij * W_ij * V_j);
        d(x)/dt = u;
    }
}

#[test]
fn real_powers_logs_signs_clamps_and_the_papers_differences_match_the_sums_by_hand() {
    let (h, dp) = (0.13, 0.1);
    let params = MathsParams {
        c0: 10.0,
        rho0: 1000.0,
        gamma: 7.0,
        omega: 3.0,
    };
    let scheme = Maths::new(h, params);
    // The Tait equation of state through `powf`: dp/drho = c0^2 (rho/rho0)^(gamma - 1).
    for rho in [990.0, 1000.0, 1013.0] {
        let exact = 100.0 * (rho / 1000.0f64).powf(6.0);
        assert!((scheme.dp_drho(rho) - exact).abs() < 1e-12 * exact, "{rho}");
        let p = 100.0 * 1000.0 / 7.0 * ((rho / 1000.0f64).powf(7.0) - 1.0);
        assert!((scheme.pressure(rho) - p).abs() < 1e-9, "{rho}");
    }
    let at = |x: f64, y: f64, u: f64, v: f64, rho: f64| Particle {
        x: Vector2::new(x, y),
        u: Vector2::new(u, v),
        rho,
        p: 0.0,
        m: 1000.0 * dp * dp,
    };
    let mut p = Particles::new(
        &[
            at(0.50, 0.50, 0.3, -0.1, 1000.0),
            at(0.57, 0.52, -12.0, 0.4, 1004.0), // clamped against the first
            at(0.46, 0.58, 0.1, 2.5, 997.0),
            // Coincident with the first: r = 0 must give no NaN (W(0) finite, tanh(0) = 0).
            at(0.50, 0.50, 0.0, 0.0, 1000.0),
        ],
        &[],
    );
    let domain = Domain::new(Vector2::zeros(), Vector2::new(1.0, 1.0));
    let kernel = Kernel::new(KernelChoice::of(&sph::kernels::WENDLAND_C2), h, 2);
    let all_terms = common::step_terms(&scheme, &mut p, &domain, Vector2::zeros(), dp);
    let sign = |x: f64| {
        if x > 0.0 {
            1.0
        } else if x < 0.0 {
            -1.0
        } else {
            0.0
        }
    };
    for (i, terms) in all_terms.iter().enumerate() {
        let (mut notation, mut logs, mut clamped) = (0.0, 0.0, Vector2::zeros());
        for j in 0..p.len() {
            let dx = p.x[j] - p.x[i];
            let r2 = dx.norm_squared();
            if j == i || r2 >= kernel.support().powi(2) {
                continue;
            }
            let (w, f) = kernel.w_f(r2);
            let v = p.m[j] / p.rho[j];
            let (u_ij, x_ij) = (p.u[i] - p.u[j], -dx);
            notation += p.rho[i] * u_ij.dot(&(f * dx)) * v;
            logs += 1000.0
                * 3.0
                * (p.rho[j] / p.rho[i]).ln()
                * (r2.sqrt() / h).tanh()
                * sign(p.rho[j] - p.rho[i])
                * w
                * v;
            let c = (u_ij.dot(&x_ij) / (10.0 * h)).clamp(-0.5, 0.5);
            clamped += 9.0 * c * x_ij * w * v;
        }
        let term = |name: &str| {
            terms
                .iter()
                .find(|t| t.effect == name)
                .unwrap_or_else(|| panic!("no term {name}"))
                .value
                .clone()
        };
        let close = |a: f64, b: f64, what: &str| {
            assert!(
                a.is_finite() && (a - b).abs() <= 1e-12 * (1.0 + b.abs()),
                "particle {i}, {what}: generated {a}, by hand {b}"
            )
        };
        close(term("paper_notation")[0], notation, "u_ij");
        close(term("logs")[0], logs, "ln, tanh, sign");
        let c = term("clamped");
        close(c[0], clamped.x, "clamp, x_ij (x)");
        close(c[1], clamped.y, "clamp, x_ij (y)");
    }
    // The paper's continuity with `u_ij` is minus the project's `(u_j - u_i)` form: the sum
    // is not trivially zero here (the particles converge).
    let t = &all_terms[0];
    assert!(t[0].value[0].abs() > 1.0, "{t:?}");
}
