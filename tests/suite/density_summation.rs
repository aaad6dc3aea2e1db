//! Multi-pass planning: a density computed by summation feeds the pressure sum of the
//! momentum equation, so the plan runs a field pass, then the equation of state, then the
//! momentum pass. Checked against a direct loop and the hand-written reference.

use sph::check::{random_set, RandomSet};
use sph::reference::{Diffusion, LoopReference, PaperWcsph, Viscosity};
use sph::runtime::kernel::{KernelChoice, SmoothingKernel};
use sph::runtime::neighbours::{CellListRebuild, NeighbourSearch, PairList};
use sph::runtime::pair_pass::Execution;
use sph::runtime::{FieldContext, RateContext, RateSet, Rates, Scheme, Vector2};
use sph::sph_scheme;

sph_scheme! {
    /// Density by summation (self term included), linear equation of state, pressure only.
    pub scheme Summation {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        rho = m_i * W0 + sum_j(m_j * W_ij);
        p = c0 * c0 * (rho - rho0);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        d(x)/dt = u;
    }
}

#[test]
fn summed_density_feeds_the_momentum_pass() {
    let plan = Summation::<2>::PLAN;
    let field = plan.find("pair pass `Field(Rho)`").expect("a field pass");
    let momentum = plan.find("pair pass `Momentum`").expect("a momentum pass");
    assert!(field < momentum, "the field pass runs first:\n{plan}");

    let (h, dx, rho0) = (0.13, 0.1, 1000.0);
    let scheme = Summation::new(h, SummationParams { c0: 20.0, rho0 });
    for set in [
        RandomSet {
            seed: 11,
            n: 18,
            periodic: true,
        },
        RandomSet {
            seed: 12,
            n: 14,
            periodic: false,
        },
    ] {
        let (mut p, domain) = random_set::<2>(set, dx, rho0);
        let mut pairs = PairList::default();
        CellListRebuild::new(scheme.kernel().support()).update(&p.x, &domain, &mut pairs);
        let before = p.clone();
        scheme.update_fields(&mut FieldContext {
            particles: &mut p,
            pairs: &pairs,
            domain: &domain,
            exec: Execution::Parallel,
        });

        // Direct loop: rho_i = m_i W(0) + sum_j m_j W_ij, fluid rows only.
        let k = scheme.kernel();
        for i in p.fluid() {
            let direct: f64 = before.m[i] * k.w(0.0)
                + pairs
                    .row(i)
                    .iter()
                    .map(|&j| {
                        before.m[j as usize]
                            * k.w(domain
                                .delta(&before.x[i], &before.x[j as usize])
                                .norm_squared())
                    })
                    .sum::<f64>();
            assert!(
                (p.rho[i] - direct).abs() < 1e-12 * direct,
                "row {i}: {} vs {direct}",
                p.rho[i]
            );
        }
        assert_eq!(
            &p.rho[p.walls()],
            &before.rho[before.walls()],
            "walls keep their density"
        );

        // Then the equation of state and the momentum pass, against the hand-written loop.
        for i in 0..p.len() {
            p.p[i] = scheme.pressure(p.rho[i]);
        }
        let reference = LoopReference::new(PaperWcsph {
            kernel: sph::runtime::kernel::Kernel::new(
                KernelChoice::of(&sph::kernels::WENDLAND_C2),
                h,
                2,
            ),
            rho0,
            c0: 20.0,
            diffusion: Diffusion::None,
            diffusion_with_walls: false,
            viscosity: Viscosity::None,
        });
        let rates = |s: &dyn Scheme<2>| {
            let mut out = Rates::zeros(p.len());
            let ctx = RateContext {
                particles: &p,
                pairs: &pairs,
                domain: &domain,
                body_force: Vector2::zeros(),
                wall_density_rates: false,
                set: RateSet::Momentum,
                exec: Execution::Serial,
                spacing: dx,
            };
            s.rates(&ctx, &mut out);
            out
        };
        let (a, b) = (rates(&scheme), rates(&reference));
        let scale = a.du.iter().map(|v| v.norm()).fold(0.0, f64::max);
        let diff =
            a.du.iter()
                .zip(&b.du)
                .map(|(x, y)| (x - y).norm())
                .fold(0.0, f64::max);
        assert!(
            scale > 0.0 && diff < 1e-12 * scale,
            "momentum rates differ by {diff} (scale {scale})"
        );
    }
}
