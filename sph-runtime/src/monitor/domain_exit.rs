//! Fluid leaving the domain: a fluid particle outside the box on a closed (non-periodic)
//! axis. For a walled tank the box holds the fluid and the wall layers, so a particle outside
//! it has gone through a wall; periodic axes wrap positions and are never breached. An open
//! side (the top of a tank) is given as an infinite bound ([`super::DomainCheck::Box`]).

use super::finding::{scan, Candidate, Finding};
use super::report::Check;
use crate::domain::Domain;
use crate::pair_pass::Execution;
use crate::particles::Particles;
use crate::vector::Vector;

/// The box checked: per axis `[min, max]`, infinite bounds for open sides or periodic axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bounds<const D: usize> {
    pub min: Vector<D>,
    pub max: Vector<D>,
}

impl<const D: usize> Bounds<D> {
    /// The domain's box with its periodic axes left unbounded.
    pub fn of_domain(domain: &Domain<D>) -> Self {
        let mut b = Self {
            min: domain.min,
            max: domain.max,
        };
        for a in 0..D {
            if domain.periodic[a] {
                b.min[a] = f64::NEG_INFINITY;
                b.max[a] = f64::INFINITY;
            }
        }
        b
    }

    /// How far `x` lies outside (0 inside or on the boundary).
    pub fn outside(&self, x: &Vector<D>) -> f64 {
        (0..D)
            .map(|a| (self.min[a] - x[a]).max(x[a] - self.max[a]).max(0.0))
            .fold(0.0, f64::max)
    }

    fn describe(&self) -> String {
        let axis = |a: usize| {
            let show = |v: f64| {
                if v.is_finite() {
                    format!("{v}")
                } else {
                    "open".into()
                }
            };
            format!("[{}, {}]", show(self.min[a]), show(self.max[a]))
        };
        (0..D).map(axis).collect::<Vec<_>>().join(" x ")
    }
}

/// Fluid particles with a finite position outside `bounds`, farthest first.
pub(crate) fn find<const D: usize>(
    p: &Particles<D>,
    bounds: &Bounds<D>,
    cap: usize,
    exec: Execution,
) -> Option<Finding> {
    let found = scan(exec, p.fluid(), |i| {
        let d = bounds.outside(&p.x[i]);
        (d > 0.0).then_some((
            d,
            Candidate {
                index: i,
                field: "x",
                value: d,
                partner: None,
            },
        ))
    });
    Finding::ranked(Check::LeftDomain, found, cap, |_| {
        format!(
            "distance outside the box {} (walls included, open sides and periodic axes unbounded)",
            bounds.describe()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vector::Vector2;

    #[test]
    fn periodic_axes_are_unbounded_and_distance_is_the_largest_excess() {
        let d = Domain::new(Vector2::new(0.0, 0.0), Vector2::new(1.0, 2.0))
            .with_periodic([true, false]);
        let b = Bounds::of_domain(&d);
        assert_eq!(b.outside(&Vector2::new(-5.0, 1.0)), 0.0);
        assert_eq!(b.outside(&Vector2::new(0.5, 2.25)), 0.25);
        assert_eq!(b.outside(&Vector2::new(0.5, -0.5)), 0.5);
        assert_eq!(b.outside(&Vector2::new(0.5, 2.0)), 0.0);
    }
}
