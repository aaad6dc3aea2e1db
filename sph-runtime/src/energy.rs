//! Mechanical energy of the fluid: kinetic, potential and the equation of state's elastic
//! energy.
//!
//! For a weakly-compressible fluid with equation of state `p = p(rho)`, a constant body
//! force `g` per unit mass and a conservative force field `f = -grad phi`
//! ([`crate::force_field`]), the energy that an inviscid, non-diffusive scheme conserves
//! (for a field that does not change in time) is
//!
//! ```text
//! E = sum_i m_i |u_i|^2 / 2                                  (kinetic)
//!   + sum_i m_i (phi(x_i) - g . x_i)                         (potential)
//!   + sum_i m_i e(rho_i),  e(rho) = int_{rho0}^{rho} p(r) / r^2 dr   (elastic)
//! ```
//!
//! over fluid particles. The elastic term is the compression work per unit mass: with
//! `d(rho)/dt = -rho div u`, `de/dt = (p / rho^2) d(rho)/dt = -(p / rho) div u`, which is the
//! work the pressure force does on the particle. For the linear equation of state
//! `p = c0^2 (rho - rho0)` it has the closed form
//! `e(rho) = c0^2 (ln(rho / rho0) + rho0 / rho - 1)`, which is `>= 0` with its minimum at `rho0`.
//! Viscosity and density diffusion dissipate `E` (diffusion only to the order of the
//! smoothing), so a run whose `E` rises above its initial value has gained energy from the
//! discretisation: the sign of an instability.
//!
//! The integral is evaluated with 8-point Gauss–Legendre quadrature on sub-intervals no
//! wider than 5% of `rho0` (one sub-interval for the density variations of WCSPH), which is
//! exact to rounding for any polynomial equation of state of the usual degrees (Tait's
//! exponent 7 included) over such intervals.

use crate::force_field::ForceField;
use crate::particles::Particles;
use crate::scheme::Scheme;
use crate::vector::Vector;

/// The potential energy per unit mass: `-g . x` of the constant body force plus the force
/// field's `phi(x, t)`.
#[derive(Clone, Copy, Debug)]
pub struct Potential<'a, const D: usize> {
    pub g: Vector<D>,
    pub field: Option<&'a dyn ForceField<D>>,
    pub t: f64,
}

impl<'a, const D: usize> Potential<'a, D> {
    /// The constant body force `g` alone.
    pub fn constant(g: Vector<D>) -> Self {
        Self {
            g,
            field: None,
            t: 0.0,
        }
    }

    /// `-g . x + phi(x, t)`; `None` when the field has no potential.
    pub fn at(&self, x: &Vector<D>) -> Option<f64> {
        let field = match self.field {
            Some(f) => f.potential(x, self.t)?,
            None => 0.0,
        };
        Some(field - self.g.dot(x))
    }

    /// Whether the potential is known (no field, or a field that gives one).
    pub fn is_known(&self, at: &Vector<D>) -> bool {
        self.at(at).is_some()
    }
}

/// The fluid's mechanical energy, split by kind.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energy {
    /// `sum_i m_i |u_i|^2 / 2`.
    pub kinetic: f64,
    /// `-sum_i m_i g . x_i` (zero at the origin).
    pub potential: f64,
    /// `sum_i m_i int_{rho0}^{rho_i} p(r) / r^2 dr`.
    pub elastic: f64,
}

impl Energy {
    /// Kinetic + potential + elastic.
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential + self.elastic
    }
}

/// Nodes and weights of 8-point Gauss–Legendre quadrature on `[-1, 1]` (nodes `±x_k`).
const GL8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

/// `int_{rho0}^{rho} p(r) / r^2 dr` for the equation of state `p`.
pub fn elastic_energy_per_mass(p: impl Fn(f64) -> f64, rho0: f64, rho: f64) -> f64 {
    if rho == rho0 {
        return 0.0;
    }
    let n = (((rho - rho0).abs() / (0.05 * rho0)).ceil() as usize).max(1);
    let width = (rho - rho0) / n as f64;
    let mut sum = 0.0;
    for k in 0..n {
        let mid = rho0 + (k as f64 + 0.5) * width;
        let half = 0.5 * width;
        for &(x, w) in &GL8 {
            for r in [mid - half * x, mid + half * x] {
                sum += w * half * p(r) / (r * r);
            }
        }
    }
    sum
}

/// The mechanical energy of the fluid particles of `p` under `scheme`'s equation of state and
/// the potential `potential` (per unit mass; a field without a potential counts as none:
/// check [`Potential::is_known`] first).
pub fn mechanical_energy<const D: usize>(
    p: &Particles<D>,
    scheme: &dyn Scheme<D>,
    potential: &Potential<'_, D>,
) -> Energy {
    mechanical_energy_of(p, scheme, potential, None)
}

/// [`mechanical_energy`] of the fluid particles `owned` marks (all with `None`): one rank's
/// share of a run over several.
pub fn mechanical_energy_of<const D: usize>(
    p: &Particles<D>,
    scheme: &dyn Scheme<D>,
    potential: &Potential<'_, D>,
    owned: Option<&[bool]>,
) -> Energy {
    let rho0 = scheme.rho0();
    let mut e = Energy::default();
    for i in p.fluid().filter(|&i| owned.is_none_or(|o| o[i])) {
        let m = p.m[i];
        e.kinetic += 0.5 * m * p.u[i].norm_squared();
        e.potential += m * potential.at(&p.x[i]).unwrap_or(0.0);
        e.elastic += m * elastic_energy_per_mass(|r| scheme.pressure(r), rho0, p.rho[i]);
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The linear equation of state: quadrature against the closed form.
    #[test]
    fn linear_eos_matches_closed_form() {
        let (c0, rho0) = (10.0_f64, 1000.0_f64);
        for rho in [
            900.0, 950.0, 990.0, 999.999, 1000.0, 1000.001, 1010.0, 1050.0, 1200.0,
        ] {
            let q = elastic_energy_per_mass(|r| c0 * c0 * (r - rho0), rho0, rho);
            let exact = c0 * c0 * ((rho / rho0).ln() + rho0 / rho - 1.0);
            let tol = 1e-13 * c0 * c0 + 1e-12 * exact.abs();
            assert!((q - exact).abs() <= tol, "rho = {rho}: {q} vs {exact}");
            assert!(
                q >= 0.0,
                "elastic energy is non-negative, got {q} at rho = {rho}"
            );
        }
    }

    /// Small compressions: `e ≈ c0^2 (delta rho)^2 / (2 rho0^2)`.
    #[test]
    fn small_compression_is_quadratic() {
        let (c0, rho0) = (20.0_f64, 1.0_f64);
        let d = 1e-3;
        let q = elastic_energy_per_mass(|r| c0 * c0 * (r - rho0), rho0, rho0 + d);
        let approx = c0 * c0 * d * d / (2.0 * rho0 * rho0);
        assert!(((q - approx) / approx).abs() < 2e-3, "{q} vs {approx}");
    }

    /// Tait's equation with exponent 7: the quadrature is exact to rounding.
    #[test]
    fn tait_eos_integrates_exactly() {
        let (b, rho0) = (1.0e5_f64, 1000.0_f64);
        let tait = |r: f64| b * ((r / rho0).powi(7) - 1.0);
        // Antiderivative of b ((r/rho0)^7 - 1) / r^2 is b (r^6 / (6 rho0^7) + 1 / r).
        let f = |r: f64| b * (r.powi(6) / (6.0 * rho0.powi(7)) + 1.0 / r);
        for rho in [950.0, 1020.0, 1150.0] {
            let q = elastic_energy_per_mass(tait, rho0, rho);
            let exact = f(rho) - f(rho0);
            assert!(
                ((q - exact) / exact).abs() < 1e-12,
                "rho = {rho}: {q} vs {exact}"
            );
        }
    }

    /// A scheme with the linear equation of state and no rates, for `mechanical_energy`.
    struct LinearEos;

    impl Scheme<2> for LinearEos {
        fn name(&self) -> String {
            "linear-eos".into()
        }
        fn kernel(&self) -> crate::kernel::Kernel {
            crate::kernel::Kernel::new(crate::kernel::test_kernel::wendland_c2(), 1.0, 2)
        }
        fn rho0(&self) -> f64 {
            1000.0
        }
        fn sound_speed(&self) -> f64 {
            10.0
        }
        fn kinematic_viscosity(&self) -> f64 {
            0.0
        }
        fn pressure(&self, rho: f64) -> f64 {
            100.0 * (rho - 1000.0)
        }
        fn density(&self, p: f64) -> f64 {
            1000.0 + p / 100.0
        }
        fn rates(&self, _: &crate::scheme::RateContext<'_, 2>, _: &mut crate::scheme::Rates<2>) {}
    }

    /// Sums over fluid particles only; wall particles carry no energy.
    #[test]
    fn mechanical_energy_of_two_particles() {
        use crate::particles::Particle;
        use crate::vector::Vector2;
        let q = |x: [f64; 2], u: [f64; 2], rho: f64, m: f64| Particle {
            x: Vector2::new(x[0], x[1]),
            u: Vector2::new(u[0], u[1]),
            rho,
            p: 0.0,
            m,
        };
        let fluid = [
            q([0.0, 2.0], [3.0, 4.0], 1010.0, 2.0),
            q([1.0, 0.5], [0.0, 1.0], 990.0, 1.0),
        ];
        let walls = [q([0.0, -1.0], [7.0, 7.0], 1100.0, 5.0)];
        let p = Particles::new(&fluid, &walls);
        let e = mechanical_energy(
            &p,
            &LinearEos,
            &Potential::constant(Vector2::new(0.0, -9.81)),
        );
        // The closed form, written so that its cancellation loses little: with x = rho/rho0 - 1,
        // ln(1 + x) - x / (1 + x).
        let elastic = |rho: f64| {
            let x = rho / 1000.0 - 1.0;
            100.0 * (x.ln_1p() - x / (1.0 + x))
        };
        let expect = Energy {
            kinetic: 0.5 * 2.0 * 25.0 + 0.5 * 1.0 * 1.0,
            potential: 2.0 * 9.81 * 2.0 + 1.0 * 9.81 * 0.5,
            elastic: 2.0 * elastic(1010.0) + elastic(990.0),
        };
        assert_eq!(e.kinetic, expect.kinetic);
        assert!((e.potential - expect.potential).abs() < 1e-12);
        assert!((e.elastic - expect.elastic).abs() < 1e-10 * expect.elastic);
        assert!((e.total() - (expect.kinetic + expect.potential + expect.elastic)).abs() < 1e-12);
    }
}
