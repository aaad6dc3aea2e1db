//! A user's variant in under 25 lines: Fourtakas et al. (2019, Comput. Fluids 190:346, §2.2)
//! density diffusion with the hydrostatic density of the Tait equation of state,
//! `rho^H_ji = rho0 ((1 + gamma g.dx_ij / c0^2)^(1/gamma) - 1)` (`C_B = c0^2 rho0 / gamma`),
//! which needs `pow` with a real exponent. The library's `fourtakas2019` is the same scheme
//! with the linear equation of state, so at `gamma = 1` the two must agree term by term; at
//! `gamma = 7`, in a column at rest in the Tait hydrostatic state on a regular lattice, the
//! Tait-consistent term leaves a much smaller interior residual than the linear one.
//!
//! Why, and where it stops: with `s = 1 + eps (H - y_i)`, `eps = gamma g / c0^2` and
//! `D = y_i - y_j`, the exact difference is `rho0 s^(1/gamma) ((1 + eps D / s)^(1/gamma) - 1)`.
//! Both forms miss its first-order term by the factor `s^(1/gamma - 1)` (the local sound
//! speed is not `c0`); that error is odd in `D` and cancels in the sum on a regular lattice
//! (but not on a disordered one, where the two forms leave nearly the same residual: 0.875 of
//! the linear one at 6% jitter). At second order the linear form misses the whole curvature,
//! the Tait form only its change with depth, a factor `(2 - 1/gamma) eps (H - y)` smaller
//! (0.133 at the bottom of this column).
use crate::common;
use sph::schemes::{Fourtakas2019, Fourtakas2019Params};
use sph::sph_scheme;
use sph_runtime::{Contribution, Domain, Particle, Particles, Vector2};

sph_scheme! {
    pub scheme FourtakasTait {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s, delta: 1, gamma: 1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair pi_ij = 2 * (d + 2) * dot(ug_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
        pair rhoh_ij = rho0 * (pow(1 + gamma * dot(body_force, dx_ij) / (c0 * c0), 1 / gamma) - 1);
        p = c0 * c0 * rho0 / gamma * (pow(rho / rho0, gamma) - 1);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i - rhoh_ij) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        effect viscosity: d(u)/dt += nu * rho0 / rho_i * sum_j(pi_ij * gradW_ij * V_j);
        effect gravity: d(u)/dt += body_force;
        d(x)/dt = u;
        always: continuity, pressure;
    }
}

const C0: f64 = 30.0;
const RHO0: f64 = 1000.0;
const G: f64 = 9.81;
const DX: f64 = 0.02;

fn tait(gamma: f64) -> FourtakasTait {
    FourtakasTait::new(
        1.3 * DX,
        FourtakasTaitParams {
            c0: C0,
            rho0: RHO0,
            nu: 1e-3,
            delta: 0.1,
            gamma,
        },
    )
}

fn library() -> Fourtakas2019 {
    Fourtakas2019::new(
        1.3 * DX,
        Fourtakas2019Params {
            c0: C0,
            rho0: RHO0,
            nu: 1e-3,
            delta: 0.1,
        },
    )
}

/// A column `nx` wide (periodic in x) and `ny` high at spacing `DX`, densities from `rho(y)`,
/// velocities from `u(k)`, positions moved by up to `jitter` spacings.
fn column(
    nx: usize,
    ny: usize,
    jitter: f64,
    rho: impl Fn(f64) -> f64,
    u: impl Fn(usize) -> Vector2,
) -> Particles<2> {
    let mut ps = Vec::new();
    for r in 0..ny {
        for c in 0..nx {
            let x = Vector2::new((c as f64 + 0.5) * DX, (r as f64 + 0.5) * DX);
            let k = r * nx + c;
            // A deterministic jitter so that no sum cancels by the lattice's symmetry.
            let offset = Vector2::new(((k * 37) % 11) as f64 - 5.0, ((k * 53) % 13) as f64 - 6.0);
            let x = x + jitter / 6.0 * DX * offset;
            ps.push(Particle {
                x,
                u: u(k),
                rho: rho(x.y),
                p: 0.0,
                m: RHO0 * DX * DX,
            });
        }
    }
    Particles::new(&ps, &[])
}

fn domain(nx: usize, ny: usize) -> Domain<2> {
    Domain::new(
        Vector2::new(0.0, -1.0),
        Vector2::new(nx as f64 * DX, ny as f64 * DX + 1.0),
    )
    .with_periodic([true, false])
}

fn term<'a>(terms: &'a [Contribution], effect: &str) -> &'a Contribution {
    terms
        .iter()
        .find(|t| t.effect == effect)
        .unwrap_or_else(|| panic!("no term {effect}"))
}

#[test]
fn at_gamma_one_the_tait_variant_equals_the_library_scheme_term_by_term() {
    let (nx, ny) = (12, 12);
    let rho = |y: f64| RHO0 * (1.0 + 0.003 * (7.0 * y).sin());
    let u = |k: usize| {
        Vector2::new(
            ((k * 7) % 5) as f64 * 0.1 - 0.2,
            ((k * 3) % 7) as f64 * 0.05,
        )
    };
    let g = Vector2::new(0.0, -G);
    let mut a = column(nx, ny, 0.06, rho, u);
    let mut b = a.clone();
    let ours = common::step_terms(&tait(1.0), &mut a, &domain(nx, ny), g, DX);
    let theirs = common::step_terms(&library(), &mut b, &domain(nx, ny), g, DX);
    let mut worst = 0.0f64;
    for (i, (t_ours, t_lib)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(t_ours.len(), t_lib.len(), "particle {i}");
        for e in [
            "continuity",
            "diffusion",
            "pressure",
            "viscosity",
            "gravity",
        ] {
            let (x, y) = (term(t_ours, e), term(t_lib, e));
            let scale = y.magnitude().max(1e-300);
            let diff: f64 = x
                .value
                .iter()
                .zip(&y.value)
                .map(|(p, q)| (p - q).powi(2))
                .sum();
            worst = worst.max(diff.sqrt() / scale);
            // Round-off of the two equations of state (`c0^2 rho0 (rho/rho0 - 1)` against
            // `c0^2 (rho - rho0)`), amplified by the cancellation in the pressure sum.
            assert!(
                diff.sqrt() <= 1e-9 * scale,
                "particle {i}, {e}: {x:?} vs {y:?}"
            );
        }
    }
    println!("Tait variant at gamma = 1 vs fourtakas2019: largest relative difference per term {worst:.1e}");
}

#[test]
fn in_a_tait_hydrostatic_column_the_tait_consistent_term_leaves_a_smaller_residual() {
    let (nx, ny) = (8, 50);
    let (gamma, height) = (7.0, ny as f64 * DX);
    // Tait at rest: p = rho0 g (H - y) = (c0^2 rho0 / gamma) ((rho/rho0)^gamma - 1).
    let rho = |y: f64| RHO0 * (1.0 + gamma * G * (height - y) / (C0 * C0)).powf(1.0 / gamma);
    let g = Vector2::new(0.0, -G);
    let still = |_| Vector2::zeros();
    let mut a = column(nx, ny, 0.0, rho, still);
    let mut b = a.clone();
    let ours = common::step_terms(&tait(gamma), &mut a, &domain(nx, ny), g, DX);
    let theirs = common::step_terms(&library(), &mut b, &domain(nx, ny), g, DX);
    // Rows whose kernel support lies inside the column (2h = 2.6 dx: three rows of margin).
    let interior: Vec<usize> = (0..a.len())
        .filter(|&i| (3.0 * DX..height - 3.0 * DX).contains(&a.x[i].y))
        .collect();
    let largest = |terms: &[Vec<Contribution>]| {
        interior
            .iter()
            .map(|&i| term(&terms[i], "diffusion").magnitude())
            .fold(0.0, f64::max)
    };
    let (tait_residual, linear_residual) = (largest(&ours), largest(&theirs));
    println!(
        "Tait column at rest, gamma = 7, H/dx = 50: interior diffusion residual {tait_residual:.3e} (Tait-consistent) vs {linear_residual:.3e} (linear), ratio {:.3}",
        tait_residual / linear_residual
    );
    // Measured 0.138; the second-order estimate of the module docs at the deepest interior
    // row (H - y = 0.94 H) is (2 - 1/7) eps 0.94 H = 0.133.
    let ratio = tait_residual / linear_residual;
    assert!(
        linear_residual > 0.0 && (0.10..0.17).contains(&ratio),
        "{ratio}"
    );
}

#[test]
fn the_tait_variant_passes_the_checks_of_every_correct_scheme() {
    let report = sph::check::properties(&tait(7.0), DX);
    println!("{report}");
    assert!(report.holds(), "{report}");
    for effect in ["pressure", "viscosity"] {
        assert!(report.momentum(effect).unwrap() < 1e-12, "{report}");
    }
}
