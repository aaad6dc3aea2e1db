//! The fluid's bodies: how many pieces the fluid is in.
//!
//! Two fluid particles belong to the same body when a chain of fluid pairs joins them, each
//! pair closer than `reach`: the connected components of the graph whose vertices are the
//! fluid particles and whose edges are the fluid–fluid pairs of the pair list with
//! `|x_i - x_j| < reach`. With `reach` a little above the particle spacing (1.5 dx), a body
//! of fluid that holds together is one component, a splash or a clump thrown off is one
//! more. Wall particles join nothing (two drops resting on the same wall are two bodies).
//!
//! Union–find with path halving over the pair list, each root the smallest index of its
//! component, so the result does not depend on the order of the pairs or the thread count.
//! Cost: one pass over the pair list, O(pairs · α(N)).
//!
//! ```
//! use sph_runtime::connectivity::fluid_bodies;
//! use sph_runtime::neighbours::brute_force;
//! use sph_runtime::{Domain, Particle, Particles, Vector2};
//!
//! // Two rows of fluid, 0.1 apart along each row, the rows 1 apart: two bodies.
//! let particle = |x: f64, y: f64| Particle {
//!     x: Vector2::new(x, y),
//!     u: Vector2::zeros(),
//!     rho: 1.0,
//!     p: 0.0,
//!     m: 0.01,
//! };
//! let fluid: Vec<_> = (0..10).map(|k| particle(0.1 * (k % 5) as f64, (k / 5) as f64)).collect();
//! let p = Particles::new(&fluid, &[]);
//! let domain = Domain::new(Vector2::new(-1.0, -1.0), Vector2::new(2.0, 2.0));
//! let pairs = brute_force(&p.x, &domain, 0.25);
//! assert_eq!(fluid_bodies(&p, &pairs, &domain, 0.15), vec![5, 5]);
//! ```

use crate::domain::Domain;
use crate::neighbours::PairList;
use crate::particles::Particles;

/// The sizes of the fluid's bodies (see the module docs), largest first; empty without
/// fluid.
pub fn fluid_bodies<const D: usize>(
    p: &Particles<D>,
    pairs: &PairList,
    domain: &Domain<D>,
    reach: f64,
) -> Vec<usize> {
    let n = p.n_fluid();
    let mut root: Vec<usize> = (0..n).collect();
    let reach2 = reach * reach;
    for i in 0..n.min(pairs.n_rows()) {
        for &j in pairs.row(i) {
            let j = j as usize;
            if j < n && j > i && domain.delta(&p.x[i], &p.x[j]).norm_squared() < reach2 {
                let (a, b) = (find(&mut root, i), find(&mut root, j));
                let (low, high) = (a.min(b), a.max(b));
                root[high] = low;
            }
        }
    }
    let mut size = vec![0usize; n];
    for i in 0..n {
        let r = find(&mut root, i);
        size[r] += 1;
    }
    let mut sizes: Vec<usize> = size.into_iter().filter(|&s| s > 0).collect();
    sizes.sort_unstable_by(|a, b| b.cmp(a));
    sizes
}

/// The root of `i`'s component, halving the path on the way.
fn find(root: &mut [usize], mut i: usize) -> usize {
    while root[i] != i {
        root[i] = root[root[i]];
        i = root[i];
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lattice::block;
    use crate::neighbours::brute_force;
    use crate::particles::Particle;
    use crate::vector::Vector2;

    fn particles(points: Vec<Vector2>) -> Vec<Particle<2>> {
        let particle = |x| Particle {
            x,
            u: Vector2::zeros(),
            rho: 1.0,
            p: 0.0,
            m: 1.0,
        };
        points.into_iter().map(particle).collect()
    }

    fn domain() -> Domain<2> {
        Domain::new(Vector2::new(-5.0, -5.0), Vector2::new(5.0, 5.0))
    }

    #[test]
    fn a_block_is_one_body_and_a_gap_wider_than_the_reach_makes_two() {
        let dx = 0.1;
        let one = Particles::new(&particles(block(Vector2::zeros(), 6, 6, dx)), &[]);
        let pairs = brute_force(&one.x, &domain(), 0.3);
        assert_eq!(fluid_bodies(&one, &pairs, &domain(), 1.5 * dx), vec![36]);

        // A second block 2 dx to the right of the first: apart at reach 1.5 dx, joined at
        // reach 2.5 dx.
        let mut points = block(Vector2::zeros(), 6, 6, dx);
        points.extend(block(Vector2::new(0.7, 0.0), 3, 3, dx));
        let two = Particles::new(&particles(points), &[]);
        let pairs = brute_force(&two.x, &domain(), 0.3);
        assert_eq!(fluid_bodies(&two, &pairs, &domain(), 1.5 * dx), vec![36, 9]);
        assert_eq!(fluid_bodies(&two, &pairs, &domain(), 2.5 * dx), vec![45]);
    }

    #[test]
    fn wall_particles_join_nothing() {
        let dx = 0.1;
        let fluid = particles(vec![Vector2::new(0.0, 0.1), Vector2::new(0.2, 0.1)]);
        let wall = particles(block(Vector2::zeros(), 3, 1, dx));
        let p = Particles::new(&fluid, &wall);
        let pairs = brute_force(&p.x, &domain(), 0.3);
        assert_eq!(fluid_bodies(&p, &pairs, &domain(), 1.5 * dx), vec![1, 1]);
    }
}
