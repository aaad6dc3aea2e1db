//! The fluid's total mechanical energy: kinetic, potential in the body force, and the
//! equation of state's elastic energy.
//!
//! ```text
//! E = sum_i m_i |u_i|^2 / 2  -  sum_i m_i g . x_i  +  sum_i m_i e(rho_i),
//! e(rho) = int_{rho0}^{rho} p(r) / r^2 dr
//! ```
//!
//! over fluid particles. `e` is the compression work per unit mass (`de = p d(1/rho)` with
//! the sign of compression); for `p = c0^2 (rho - rho0)` it is
//! `c0^2 (ln(rho/rho0) + rho0/rho - 1) >= 0`. An inviscid, non-diffusive scheme conserves `E`
//! up to its time-integration error; viscosity and density diffusion remove energy.
//!
//! The integral is computed by 4-point Gauss–Legendre quadrature on sub-intervals at most 1%
//! of `rho0` wide, which integrates the usual equations of state (linear, Tait) to rounding
//! over WCSPH's density range.

use crate::particles::Particles;
use crate::scheme::Scheme;
use crate::vector::Vector;

/// The parts of the mechanical energy.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energy {
    /// `sum_i m_i |u_i|^2 / 2`.
    pub kinetic: f64,
    /// `-sum_i m_i g . x_i` (zero at the origin).
    pub potential: f64,
    /// `sum_i m_i e(rho_i)`.
    pub elastic: f64,
}

impl Energy {
    /// Kinetic + potential + elastic.
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential + self.elastic
    }
}

/// Gauss–Legendre nodes and weights on `[-1, 1]`, 4 points.
const NODES: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_85),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_85),
];

/// `int_{rho0}^{rho} p(r) / r^2 dr`.
pub fn elastic_energy_per_mass(p: impl Fn(f64) -> f64, rho0: f64, rho: f64) -> f64 {
    if rho == rho0 || !rho.is_finite() {
        return if rho == rho0 { 0.0 } else { f64::NAN };
    }
    let pieces = ((rho - rho0).abs() / (0.01 * rho0.abs()))
        .ceil()
        .clamp(1.0, 1e6) as usize;
    let width = (rho - rho0) / pieces as f64;
    (0..pieces)
        .map(|k| {
            let mid = rho0 + (k as f64 + 0.5) * width;
            NODES
                .iter()
                .map(|&(x, w)| {
                    let r = mid + 0.5 * width * x;
                    w * p(r) / (r * r)
                })
                .sum::<f64>()
                * 0.5
                * width
        })
        .sum()
}

/// The mechanical energy of the fluid particles of `p` under `scheme`'s equation of state
/// and the body force `body_force` per unit mass.
pub fn mechanical_energy<const D: usize>(
    p: &Particles<D>,
    scheme: &dyn Scheme<D>,
    body_force: Vector<D>,
) -> Energy {
    let rho0 = scheme.rho0();
    p.fluid().fold(Energy::default(), |e, i| Energy {
        kinetic: e.kinetic + 0.5 * p.m[i] * p.u[i].norm_squared(),
        potential: e.potential - p.m[i] * body_force.dot(&p.x[i]),
        elastic: e.elastic
            + p.m[i] * elastic_energy_per_mass(|r| scheme.pressure(r), rho0, p.rho[i]),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_linear_equation_of_state_matches_its_closed_form() {
        let (c0, rho0) = (20.0_f64, 1000.0);
        let p = |r: f64| c0 * c0 * (r - rho0);
        for rho in [950.0, 999.0, 1000.0, 1003.0, 1080.0] {
            let exact = c0 * c0 * ((rho / rho0).ln() + rho0 / rho - 1.0);
            let e = elastic_energy_per_mass(p, rho0, rho);
            assert!(
                (e - exact).abs() <= 1e-9 * exact.abs().max(1e-9),
                "{rho}: {e} vs {exact}"
            );
            assert!(e >= 0.0);
        }
    }
}
