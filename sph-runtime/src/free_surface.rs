//! Free-surface detection from the renormalisation matrix (Marrone et al. 2010, "Fast
//! free-surface detection and level-set function definition in SPH solvers", J. Comput.
//! Phys. 229:3652; the classification of Sun et al. 2017's δ⁺-SPH).
//!
//! For every fluid particle `i`, over all its neighbours `j` (fluid and wall):
//!
//! ```text
//! B_i  = sum_j (x_j - x_i) (x) gradW_ij V_j          (the identity in a full neighbourhood)
//! g_i  = sum_j gradW_ij V_j                          (points into the fluid at a surface)
//! lambda_i = smallest eigenvalue of B_i
//! n_i  = nu_i / |nu_i|,  nu_i = -B_i^-1 g_i          (the outward normal; 0 where nu_i = 0)
//! ```
//!
//! `lambda` is about 1 inside the fluid and next to a wall (the wall particles fill the
//! support), and falls to about 0.5 where a free surface cuts the support in half (exactly
//! 1/2 for a point on the edge of a half-plane); an isolated particle has `lambda = 0` and
//! `n = 0`. A fluid particle is
//!
//! - **surface** when `lambda < surface_below` (default 0.55),
//! - **near the surface** when it is not on it but `lambda <= interior_above` (default 0.75)
//!   or a fluid neighbour within the kernel's support is on it,
//! - **interior** otherwise.
//!
//! Measured on a lattice with Wendland C2 and h = 1.3 dx (the unit tests): the outer row has
//! `lambda` = 0.487, the second 0.905, the rest 0.974. The second row is thus near the
//! surface through its neighbours (Sun et al. 2017 take the band within the kernel's reach
//! of the surface, since a full shift there has a normal part that packs the rows below the
//! surface). Marrone et al.'s thresholds for `lambda` alone are 0.2 and 0.75.
//!
//! Two passes: the sums of a row ([`SurfaceSums::add`], [`FreeSurface::classify`]), then
//! whether a neighbour is on the surface ([`FreeSurface::refine`]). Shifting runs the first
//! and folds the second into its own pass, so that the field it uses and the one written to
//! frames are one implementation.

use crate::kernel::SmoothingKernel;
use crate::linalg::{inverse_or_identity, min_symmetric_eigenvalue, Matrix};
use crate::pair_pass::{for_each_row, Neighbourhood};
use crate::particles::Particles;
use crate::vector::Vector;

/// Where a fluid particle is relative to the free surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SurfaceClass {
    Interior,
    NearSurface,
    Surface,
}

impl SurfaceClass {
    /// The code written to frames: 0 interior, 1 near the surface, 2 surface.
    pub fn code(self) -> u8 {
        match self {
            SurfaceClass::Interior => 0,
            SurfaceClass::NearSurface => 1,
            SurfaceClass::Surface => 2,
        }
    }

    /// The class of a [`Self::code`] (any code above 2 is the surface).
    pub fn from_code(code: u8) -> Self {
        match code {
            0 => SurfaceClass::Interior,
            1 => SurfaceClass::NearSurface,
            _ => SurfaceClass::Surface,
        }
    }
}

/// The classification thresholds on `lambda`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeSurface {
    /// Below this a particle is on the surface.
    pub surface_below: f64,
    /// Above this a particle is in the interior.
    pub interior_above: f64,
}

impl Default for FreeSurface {
    fn default() -> Self {
        Self {
            surface_below: 0.55,
            interior_above: 0.75,
        }
    }
}

/// The per-particle sums the detection needs (accumulated over the neighbours of one row).
#[derive(Clone, Copy, Debug)]
pub struct SurfaceSums<const D: usize> {
    b: Matrix<D>,
    g: Vector<D>,
}

impl<const D: usize> Default for SurfaceSums<D> {
    fn default() -> Self {
        Self {
            b: Matrix::<D>::zeros(),
            g: Vector::<D>::zeros(),
        }
    }
}

impl<const D: usize> SurfaceSums<D> {
    /// `lambda`, the smallest eigenvalue of `B`; a NaN (a non-finite neighbourhood) gives 0,
    /// on the surface.
    pub fn lambda(&self) -> f64 {
        min_symmetric_eigenvalue(&self.matrix()).max(0.0)
    }

    /// The outward unit normal `-B^-1 g / |B^-1 g|` (zero where there is no direction).
    pub fn normal(&self) -> Vector<D> {
        let nu = -(inverse_or_identity(&self.matrix()) * self.g);
        let len = nu.norm();
        if len > 0.0 && len.is_finite() {
            nu / len
        } else {
            Vector::<D>::zeros()
        }
    }

    /// Adds neighbour `j`: `dx = x_j - x_i`, `f = -W'(r)/r` (so `gradW_ij = f dx`), `vj` its
    /// volume.
    #[inline(always)]
    pub fn add(&mut self, dx: &Vector<D>, f: f64, vj: f64) {
        let grad = dx * (f * vj);
        // `B` is symmetric (`dx dx^T f V`): only its upper triangle is summed, and
        // [`SurfaceSums::matrix`] mirrors it.
        for a in 0..D {
            for b in a..D {
                self.b[(a, b)] += dx[a] * grad[b];
            }
        }
        self.g += grad;
    }

    /// `B` from its summed upper triangle.
    fn matrix(&self) -> Matrix<D> {
        let mut m = self.b;
        for a in 0..D {
            for b in 0..a {
                m[(a, b)] = m[(b, a)];
            }
        }
        m
    }
}

/// One fluid particle's surface data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint<const D: usize> {
    /// The smallest eigenvalue of `B_i`.
    pub lambda: f64,
    /// The outward unit normal (zero where there is no direction).
    pub normal: Vector<D>,
    pub class: SurfaceClass,
}

/// The surface data of every fluid particle, in storage order.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceField<const D: usize> {
    pub points: Vec<SurfacePoint<D>>,
}

impl<const D: usize> SurfaceField<D> {
    /// The field of no particle (what a pass that reads none is given).
    pub fn empty() -> Self {
        Self { points: Vec::new() }
    }

    /// The class code of particle `i` as a number (0 interior, 1 near the surface, 2 on
    /// it): what a block reads as `surface_i`. A particle without a point (a wall) is
    /// interior.
    #[inline]
    pub fn code(&self, i: usize) -> f64 {
        self.points.get(i).map_or(0.0, |pt| pt.class.code() as f64)
    }

    /// The outward unit normal of particle `i` (zero where there is none, and for a
    /// particle without a point): what a block reads as `normal_i`.
    #[inline]
    pub fn normal(&self, i: usize) -> Vector<D> {
        self.points
            .get(i)
            .map_or(Vector::<D>::zeros(), |pt| pt.normal)
    }

    /// The number of fluid particles of each class: `[interior, near, surface]`.
    pub fn counts(&self) -> [usize; 3] {
        let mut c = [0; 3];
        for p in &self.points {
            c[p.class.code() as usize] += 1;
        }
        c
    }
}

impl FreeSurface {
    /// `lambda`, the normal and the class from a row's sums.
    pub fn classify<const D: usize>(&self, s: &SurfaceSums<D>) -> SurfacePoint<D> {
        let lambda = s.lambda();
        SurfacePoint {
            lambda,
            normal: s.normal(),
            class: self.class_of(lambda),
        }
    }

    /// The class `lambda` alone gives (before [`FreeSurface::refine`]).
    pub fn class_of(&self, lambda: f64) -> SurfaceClass {
        if lambda < self.surface_below {
            SurfaceClass::Surface
        } else if lambda <= self.interior_above {
            SurfaceClass::NearSurface
        } else {
            SurfaceClass::Interior
        }
    }

    /// An interior point with a fluid neighbour on the surface is near the surface.
    pub fn refine<const D: usize>(
        &self,
        point: SurfacePoint<D>,
        surface_neighbour: bool,
    ) -> SurfacePoint<D> {
        SurfacePoint {
            class: self.refine_class(point.class, surface_neighbour),
            ..point
        }
    }

    /// [`FreeSurface::refine`] of a class alone.
    pub fn refine_class(&self, class: SurfaceClass, surface_neighbour: bool) -> SurfaceClass {
        match class {
            SurfaceClass::Interior if surface_neighbour => SurfaceClass::NearSurface,
            c => c,
        }
    }

    /// `lambda`, the normal and the class from `lambda` alone, for every fluid particle
    /// (the first pass; see [`FreeSurface::refine`] for the second).
    pub fn points<const D: usize>(
        &self,
        p: &Particles<D>,
        around: &Neighbourhood<'_, D>,
    ) -> Vec<SurfacePoint<D>> {
        let (domain, kernel) = (around.domain, around.kernel);
        let nf = p.n_fluid();
        let mut sums = vec![SurfaceSums::<D>::default(); nf];
        for_each_row(
            around.exec,
            around.pairs,
            0..nf,
            &mut sums,
            |_| SurfaceSums::default(),
            |i, j, s| {
                let dx = domain.delta(&p.x[i], &p.x[j]);
                let (_, f) = kernel.w_f(dx.norm_squared());
                s.add(&dx, f, p.volume(j));
            },
        );
        sums.iter().map(|s| self.classify(s)).collect()
    }

    /// The surface field of the fluid particles of `p` over the pair list (two passes).
    pub fn detect<const D: usize>(
        &self,
        p: &Particles<D>,
        around: &Neighbourhood<'_, D>,
    ) -> SurfaceField<D> {
        self.detect_exchanging(p, around, &mut |_| {})
    }

    /// [`Self::detect`] on one rank of several: `exchange` gives the halo copies their
    /// owners' first classes (which the refinement reads at neighbours) between the passes.
    pub fn detect_exchanging<const D: usize>(
        &self,
        p: &Particles<D>,
        around: &Neighbourhood<'_, D>,
        exchange: &mut dyn FnMut(&mut [SurfaceClass]),
    ) -> SurfaceField<D> {
        let mut first = self.points(p, around);
        let mut classes: Vec<SurfaceClass> = first.iter().map(|pt| pt.class).collect();
        exchange(&mut classes);
        for (pt, c) in first.iter_mut().zip(classes) {
            pt.class = c;
        }
        let (domain, kernel) = (around.domain, around.kernel);
        let nf = p.n_fluid();
        let support2 = kernel.support().powi(2);
        let mut near = vec![false; nf];
        for_each_row(
            around.exec,
            around.pairs,
            0..nf,
            &mut near,
            |_| false,
            |i, j, n| {
                *n |= j < nf
                    && first[j].class == SurfaceClass::Surface
                    && domain.delta(&p.x[i], &p.x[j]).norm_squared() < support2;
            },
        );
        SurfaceField {
            points: first
                .into_iter()
                .zip(near)
                .map(|(pt, n)| self.refine(pt, n))
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::Domain;
    use crate::kernel::{test_kernel, Kernel};
    use crate::lattice::block;
    use crate::neighbours::brute_force;
    use crate::particles::Particle;
    use crate::vector::Vector2;

    /// A 20 x 10 block of fluid, `dx = 1`, and its surface field.
    fn block_field(walls_below: bool) -> (Particles<2>, SurfaceField<2>) {
        let dx = 1.0;
        let particle = |x: Vector2| Particle {
            x,
            u: Vector2::zeros(),
            rho: 1.0,
            p: 0.0,
            m: 1.0,
        };
        let fluid: Vec<_> = block(Vector2::zeros(), 20, 10, dx)
            .into_iter()
            .map(particle)
            .collect();
        let wall: Vec<_> = if walls_below {
            block(Vector2::new(-3.0, -3.0), 26, 3, dx)
                .into_iter()
                .map(particle)
                .collect()
        } else {
            Vec::new()
        };
        let p = Particles::new(&fluid, &wall);
        let kernel = Kernel::new(test_kernel::wendland_c2(), 1.3 * dx, 2);
        let domain = Domain::new(Vector2::new(-5.0, -5.0), Vector2::new(25.0, 15.0));
        let pairs = brute_force(&p.x, &domain, kernel.support());
        let around = Neighbourhood {
            pairs: &pairs,
            domain: &domain,
            kernel: &kernel,
            exec: crate::pair_pass::Execution::Serial,
        };
        let field = FreeSurface::default().detect(&p, &around);
        (p, field)
    }

    #[test]
    fn a_block_has_its_edges_on_the_surface_and_its_middle_inside() {
        let (p, field) = block_field(false);
        for i in p.fluid() {
            let (x, pt) = (p.x[i], field.points[i]);
            let depth = [x.x, 20.0 - x.x, x.y, 10.0 - x.y]
                .into_iter()
                .fold(f64::INFINITY, f64::min);
            assert!(pt.lambda.is_finite() && pt.normal.iter().all(|v| v.is_finite()));
            if depth < 1.0 {
                // The outer row: on the surface, the normal pointing out of the block.
                assert_eq!(pt.class, SurfaceClass::Surface, "{x} {pt:?}");
                let out = Vector2::new(
                    if x.x < 1.0 {
                        -1.0
                    } else if x.x > 19.0 {
                        1.0
                    } else {
                        0.0
                    },
                    if x.y < 1.0 {
                        -1.0
                    } else if x.y > 9.0 {
                        1.0
                    } else {
                        0.0
                    },
                )
                .normalize();
                assert!(pt.normal.dot(&out) > 0.9, "{x}: {pt:?}");
            }
            if (1.0..2.0).contains(&depth) {
                // The second row: within the kernel's reach of the surface.
                assert_eq!(pt.class, SurfaceClass::NearSurface, "{x} {pt:?}");
            }
            if depth > 3.0 {
                assert_eq!(pt.class, SurfaceClass::Interior, "{x} {pt:?}");
                assert!((pt.lambda - 1.0).abs() < 0.05, "{x} {pt:?}");
            }
        }
        let [_, _, surface] = field.counts();
        assert!(surface > 0);
    }

    #[test]
    fn a_wall_is_not_a_free_surface() {
        let (p, field) = block_field(true);
        for i in p
            .fluid()
            .filter(|&i| p.x[i].y < 1.0 && (4.0..16.0).contains(&p.x[i].x))
        {
            assert_eq!(field.points[i].class, SurfaceClass::Interior, "{}", p.x[i]);
        }
    }

    #[test]
    fn an_isolated_or_coincident_particle_gives_no_nan() {
        let s = SurfaceSums::<2>::default();
        let pt = FreeSurface::default().classify(&s);
        assert_eq!(pt.lambda, 0.0);
        assert_eq!(pt.normal, Vector2::zeros());
        assert_eq!(pt.class, SurfaceClass::Surface);
        // A coincident neighbour adds dx = 0: nothing.
        let mut s = SurfaceSums::<2>::default();
        s.add(&Vector2::zeros(), 3.0, 1.0);
        let pt = FreeSurface::default().classify(&s);
        assert_eq!((pt.lambda, pt.class), (0.0, SurfaceClass::Surface));
    }
}
