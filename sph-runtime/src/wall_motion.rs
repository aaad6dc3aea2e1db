//! Walls that move with a prescribed velocity.
//!
//! A group of wall particles (a range of the wall block) follows a velocity field
//! `u_w(x, t)` given by a [`WallMotion`]: a translation, a rotation about a point, an
//! oscillation, or any expression of `x` and `t`. Each step of length `dt` from time `t`:
//!
//! ```text
//! x_mid = x_w + dt/2 u_w(x_w, t)
//! u_w   = u_w(x_mid, t + dt/2)        (seen by the density pass and the drift)
//! x_w  += dt u_w                      (the midpoint rule: second order, like the fluid's drift)
//! u_w   = u_w(x_w, t + dt),  a_w = du_w/dt along the path at (x_w, t + dt)
//! ```
//!
//! A *sliding* group (a cavity's lid, a conveyor belt) has a surface velocity but its particles
//! keep their places: it is never drifted, its velocity is `u_w(x_w, t)` at the fixed position
//! and its acceleration the local `∂u_w/∂t`.
//!
//! The wall models use both: Adami et al.'s pressure extrapolation has `(g - a_w)` in its
//! hydrostatic term and its ghost velocity `2 u_w - <u_f>`; DBC gives the viscous term
//! `ug_w = u_w`. The acceleration is the material derivative `∂u/∂t + (u·∇)u`, taken by a
//! central difference along the particle's path unless a motion gives it exactly.

use crate::particles::Particles;
use crate::vector::Vector;
use crate::Domain;
use std::fmt;
use std::ops::Range;
use std::sync::Arc;

/// A prescribed wall velocity field.
pub trait WallMotion<const D: usize>: Send + Sync + fmt::Debug {
    /// The velocity of the wall point at `x` at time `t`.
    fn velocity(&self, x: &Vector<D>, t: f64) -> Vector<D>;

    /// Its acceleration following the wall point (default: [`path_acceleration`]).
    fn acceleration(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        path_acceleration(self, x, t)
    }
}

/// `du/dt` following the wall point at `x`, by a central difference along its path:
/// `(u(x + u tau, t + tau) - u(x - u tau, t - tau)) / (2 tau)` with `u = u(x, t)`.
pub fn path_acceleration<const D: usize, M: WallMotion<D> + ?Sized>(
    motion: &M,
    x: &Vector<D>,
    t: f64,
) -> Vector<D> {
    let u = motion.velocity(x, t);
    let tau = 1e-6 * (1.0 + t.abs());
    let ahead = motion.velocity(&(x + u * tau), t + tau);
    let behind = motion.velocity(&(x - u * tau), t - tau);
    (ahead - behind) / (2.0 * tau)
}

/// A constant translation velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Translation<const D: usize>(pub Vector<D>);

impl<const D: usize> WallMotion<D> for Translation<D> {
    fn velocity(&self, _x: &Vector<D>, _t: f64) -> Vector<D> {
        self.0
    }
    fn acceleration(&self, _x: &Vector<D>, _t: f64) -> Vector<D> {
        Vector::<D>::zeros()
    }
}

/// One group of moving wall particles: `walls` indexes the wall block (0 is its first
/// particle).
#[derive(Clone, Debug)]
pub struct MovingGroup<const D: usize> {
    pub walls: Range<usize>,
    pub motion: Arc<dyn WallMotion<D>>,
    /// The surface slides at `motion`'s velocity while the particles stay in place.
    pub sliding: bool,
}

impl<const D: usize> MovingGroup<D> {
    /// A group whose particles follow `motion`.
    pub fn moving(walls: Range<usize>, motion: Arc<dyn WallMotion<D>>) -> Self {
        Self {
            walls,
            motion,
            sliding: false,
        }
    }

    /// A group whose surface slides at `motion`'s velocity, its particles fixed.
    pub fn sliding(walls: Range<usize>, motion: Arc<dyn WallMotion<D>>) -> Self {
        Self {
            walls,
            motion,
            sliding: true,
        }
    }

    /// The acceleration the wall model sees at `x` at time `t`: along the path for a moving
    /// group, the local `∂u/∂t` (a central difference in time) for a sliding one.
    fn acceleration(&self, x: &Vector<D>, t: f64) -> Vector<D> {
        if self.sliding {
            let tau = 1e-6 * (1.0 + t.abs());
            (self.motion.velocity(x, t + tau) - self.motion.velocity(x, t - tau)) / (2.0 * tau)
        } else {
            self.motion.acceleration(x, t)
        }
    }
}

/// Every moving group of a simulation, and the walls' current accelerations.
#[derive(Clone, Debug, Default)]
pub struct MovingWalls<const D: usize> {
    pub groups: Vec<MovingGroup<D>>,
    /// `a_w` per wall particle (empty when nothing moves).
    pub acceleration: Vec<Vector<D>>,
}

impl<const D: usize> MovingWalls<D> {
    /// No moving walls.
    pub fn none() -> Self {
        Self::default()
    }

    pub fn is_empty(&self) -> bool {
        self.groups.is_empty()
    }

    /// Checks the groups against the number of wall particles and that each velocity is
    /// finite at `t = 0` at every one of its particles.
    pub fn check(&self, particles: &Particles<D>) -> Result<(), crate::Error> {
        let walls = particles.walls();
        for (k, g) in self.groups.iter().enumerate() {
            if g.walls.end > walls.len() {
                return Err(crate::Error::WallGroupOutOfRange {
                    group: k,
                    walls: g.walls.clone(),
                    count: walls.len(),
                });
            }
            for w in g.walls.clone() {
                let x = particles.x[walls.start + w];
                let u = g.motion.velocity(&x, 0.0);
                if !u.iter().all(|c| c.is_finite()) {
                    return Err(crate::Error::WallVelocityNotFinite {
                        group: k,
                        at: x.as_slice().to_vec(),
                    });
                }
            }
        }
        Ok(())
    }

    /// Sets every moving wall's velocity (and acceleration) at its position at time `t`.
    pub fn set_velocity(&mut self, particles: &mut Particles<D>, t: f64) {
        if self.is_empty() {
            return;
        }
        let start = particles.walls().start;
        self.acceleration
            .resize(particles.walls().len(), Vector::<D>::zeros());
        for g in &self.groups {
            for w in g.walls.clone() {
                let x = particles.x[start + w];
                particles.u[start + w] = g.motion.velocity(&x, t);
                self.acceleration[w] = g.acceleration(&x, t);
            }
        }
    }

    /// Sets the velocities of the step from `t` to `t + dt`: at the path's midpoint.
    pub fn set_midpoint_velocity(&mut self, particles: &mut Particles<D>, t: f64, dt: f64) {
        let start = particles.walls().start;
        for g in &self.groups {
            for w in g.walls.clone() {
                let x = particles.x[start + w];
                let mid = if g.sliding {
                    x
                } else {
                    x + g.motion.velocity(&x, t) * (0.5 * dt)
                };
                particles.u[start + w] = g.motion.velocity(&mid, t + 0.5 * dt);
            }
        }
    }

    /// Moves the (non-sliding) walls by `dt` at their current velocity, wrapping through
    /// periodic axes.
    pub fn drift(&self, particles: &mut Particles<D>, domain: &Domain<D>, dt: f64) {
        let start = particles.walls().start;
        for g in self.groups.iter().filter(|g| !g.sliding) {
            for w in g.walls.clone() {
                let i = start + w;
                let u = particles.u[i];
                particles.x[i] += u * dt;
                domain.wrap(&mut particles.x[i]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vector2;

    /// Rigid rotation about the origin at rate `omega`.
    #[derive(Debug)]
    struct Spin(f64);

    impl WallMotion<2> for Spin {
        fn velocity(&self, x: &Vector2, _t: f64) -> Vector2 {
            Vector2::new(-self.0 * x.y, self.0 * x.x)
        }
    }

    #[test]
    fn the_default_acceleration_is_the_material_derivative() {
        // Rotation: a = -omega^2 x (centripetal), though du/dt at a fixed point is zero.
        let a = Spin(2.0).acceleration(&Vector2::new(1.0, 0.5), 3.0);
        assert!((a - Vector2::new(-4.0, -2.0)).norm() < 1e-6, "{a:?}");
    }

    /// One wall particle at `x`, at rest, moved by `group`.
    fn one_wall(x: Vector2, group: MovingGroup<2>) -> (Particles<2>, MovingWalls<2>) {
        let walls = [crate::Particle {
            x,
            u: Vector2::zeros(),
            rho: 1.0,
            p: 0.0,
            m: 1.0,
        }];
        let moving = MovingWalls {
            groups: vec![group],
            acceleration: Vec::new(),
        };
        (Particles::new(&[], &walls), moving)
    }

    #[test]
    fn a_rotating_ring_keeps_its_radius_over_a_revolution() {
        let (mut p, mut moving) = one_wall(
            Vector2::new(1.0, 0.0),
            MovingGroup::moving(0..1, Arc::new(Spin(1.0))),
        );
        let domain = Domain::new(Vector2::repeat(-2.0), Vector2::repeat(2.0));
        let n = 1000;
        let dt = 2.0 * std::f64::consts::PI / n as f64;
        for k in 0..n {
            moving.set_midpoint_velocity(&mut p, k as f64 * dt, dt);
            moving.drift(&mut p, &domain, dt);
        }
        let x = p.x[0];
        assert!((x.norm() - 1.0).abs() < 1e-5, "{x:?}");
        assert!((x - Vector2::new(1.0, 0.0)).norm() < 1e-4, "{x:?}");
    }

    #[test]
    fn a_sliding_wall_keeps_its_place_and_sees_only_the_local_time_derivative() {
        // A lid whose speed ramps as u = (t, 0): it stays put, a = (1, 0) however it is placed.
        #[derive(Debug)]
        struct Ramp;
        impl WallMotion<2> for Ramp {
            fn velocity(&self, x: &Vector2, t: f64) -> Vector2 {
                Vector2::new(t * (1.0 + x.x), 0.0)
            }
        }
        let (mut p, mut moving) = one_wall(
            Vector2::new(0.0, 1.0),
            MovingGroup::sliding(0..1, Arc::new(Ramp)),
        );
        let domain = Domain::new(Vector2::repeat(-2.0), Vector2::repeat(2.0));
        for k in 0..100 {
            moving.set_midpoint_velocity(&mut p, k as f64 * 0.01, 0.01);
            moving.drift(&mut p, &domain, 0.01);
        }
        moving.set_velocity(&mut p, 1.0);
        assert_eq!(p.x[0], Vector2::new(0.0, 1.0));
        assert!((p.u[0] - Vector2::new(1.0, 0.0)).norm() < 1e-12);
        assert!((moving.acceleration[0] - Vector2::new(1.0, 0.0)).norm() < 1e-6);
    }
}
