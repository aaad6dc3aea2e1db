//! Particle shifting in the δ⁺-SPH style (Sun, Colagrossi, Marrone & Zhang 2017,
//! J. Comput. Phys. 337:1) with Lind's anti-clumping factor (Lind et al. 2012), made to
//! respect walls and to conserve the fluid's volume.
//!
//! After each step every fluid particle moves by
//!
//! ```text
//! dr_i  = -beta h U dt grad C_i,          (beta = 4 is Sun's CFL * Ma * (2h)^2 written with dt)
//! grad C_i = sum_j [1 + R (W_ij / W(dp))^n] gradW_ij V_j,      R = 0.2, n = 4
//! ```
//!
//! where `dp` is the particle spacing and `U` a velocity scale (the current largest fluid speed
//! unless the scene fixes one). `gradW_ij` points from `i` to `j`, so `-grad C` moves a particle
//! away from crowded neighbours. Options: the anti-clumping factor can be switched off (a
//! check before this project started found shifting without it does not cure Taylor–Green);
//! the shift is capped at `max_shift` (in units of `dp`).
//!
//! **Free surfaces** (on by default, `free_surface`): the particles are classified by
//! [`crate::free_surface`] (the renormalisation matrix's smallest eigenvalue, Marrone et al.
//! 2010) and, as in Sun et al. 2017, a particle on the surface does not move, one near it
//! (within the kernel's reach of a surface particle) moves only along the surface,
//! `dr <- (I - n n^T) dr`, and an interior particle moves by the full `dr`. Without this, the
//! normal part of `-grad C` at a cut support pushes the surface particles outward. In a
//! closed box (walls fill the support) every particle is interior and nothing changes. The
//! classification costs no pass of its own: the shifting pass accumulates each particle's
//! renormalisation matrix at the current positions (its own class is current) and reads
//! its neighbours' classes from the previous step's pass (one step old, while a particle
//! moves a small fraction of `dp` per step); the first call classifies in a pass of its
//! own. `Simulation::free_surface` (frames) computes the field afresh, with the same code.
//!
//! Wall particles are neighbours like any other in `grad C` (a fluid particle at a regular
//! wall feels no push), but they never move. Two options, both off by default because
//! neither conserves a closed box's volume (measured below):
//!
//! - `wall_reach > 0`: a fluid particle whose nearest wall particle is closer than
//!   `wall_reach` spacings is *at the wall*, and the component of its shift along the wall's
//!   normal `n_i` (the direction of `sum_{j wall} gradW_ij V_j`, towards the wall) is
//!   removed, so shifting only slides it along the wall.
//! - `correct_density`: each density takes the divergence of the shift, the continuity
//!   equation for the transport velocity (the `-rho div(dr)` term of the quasi-Lagrangian
//!   form, Sun et al. 2019, Comput. Methods Appl. Mech. Eng. 348:912):
//!
//! ```text
//! rho_i <- rho_i (1 + sum_j (dr_i - dr_j) . gradW_ij V_j)        (dr_j = 0 for walls)
//! ```
//!
//! **Volume in a closed box.** The continuity equation is written for `u`, not for the
//! transport velocity `u + dr/dt`, so shifting changes the fluid's volume `sum m/rho` at
//! `d/dt sum_i V_i = -2 sum_i V_i u_i . grad C_i` (plus wall terms) whenever the flow keeps
//! undoing the shifts. Measured in the lid-driven cavity (`scenes/lid_driven_cavity.toml`,
//! Re = 100, 50², background pressure, δ-SPH diffusion; no shifting: -0.10% by t = 20):
//! plain shifting -0.59% at t = 2 and -1.50% at t = 20, the kinetic energy 14% below the
//! run without shifting; `correct_density` +0.75% at t = 3; `wall_reach = 1.5` +0.96% at
//! t = 3 and a particle through the corner of the lid. The drift changes sign with either
//! option but does not vanish: the anti-clumping weighting makes `grad C` of the shift and
//! `grad C` of the continuity sum differ. Velocities are not Taylor-corrected to the new
//! position.

use crate::domain::Domain;
use crate::free_surface::{FreeSurface, SurfaceClass, SurfaceSums};
use crate::kernel::{Kernel, SmoothingKernel};
use crate::neighbours::PairList;
use crate::pair_pass::{for_each_row, Execution, Neighbourhood};
use crate::particles::Particles;
use crate::vector::Vector;

/// Shifting parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shifting {
    /// `beta` in `dr = -beta h U dt grad C`.
    pub beta: f64,
    /// Apply Lind's factor `1 + R (W_ij/W(dp))^n`.
    pub anti_clumping: bool,
    /// `R` of the anti-clumping factor.
    pub anti_clumping_r: f64,
    /// `n` of the anti-clumping factor.
    pub anti_clumping_n: i32,
    /// Velocity scale `U`; `None` uses the current largest fluid speed.
    pub velocity_scale: Option<f64>,
    /// Respect free surfaces: none on the surface, only tangential near it (`None`: every
    /// particle shifts fully, right only where there is no free surface).
    pub free_surface: Option<FreeSurface>,
    /// Largest shift, in particle spacings.
    pub max_shift: f64,
    /// A fluid particle closer than this to a wall particle (in spacings) shifts only along
    /// the wall.
    pub wall_reach: f64,
    /// Give each density the divergence of the shift (conserves the fluid's volume).
    pub correct_density: bool,
}

impl Default for Shifting {
    fn default() -> Self {
        Self {
            beta: 4.0,
            anti_clumping: true,
            anti_clumping_r: 0.2,
            anti_clumping_n: 4,
            velocity_scale: None,
            free_surface: Some(FreeSurface::default()),
            max_shift: 0.2,
            wall_reach: 0.0,
            correct_density: false,
        }
    }
}

impl Shifting {
    /// Moves the fluid particles of `p` by the shifting displacement for a step `dt` (and,
    /// with `correct_density`, gives their densities its divergence). `surface` carries the
    /// fluid particles' surface classes from one call to the next (see the module docs; empty
    /// at the start).
    #[allow(clippy::too_many_arguments)]
    pub fn apply<const D: usize>(
        &self,
        p: &mut Particles<D>,
        pairs: &PairList,
        domain: &Domain<D>,
        kernel: &Kernel,
        spacing: f64,
        dt: f64,
        exec: Execution,
        surface: &mut Vec<SurfaceClass>,
    ) {
        let nf = p.n_fluid();
        let around = Neighbourhood {
            pairs,
            domain,
            kernel,
            exec,
        };
        let dr = self.displacements(p, &around, spacing, dt, surface);
        if self.correct_density {
            let mut divergence = vec![0.0; nf];
            let q: &Particles<D> = p;
            for_each_row(
                exec,
                pairs,
                0..nf,
                &mut divergence,
                |_| 0.0,
                |i, j, div| {
                    let dx = domain.delta(&q.x[i], &q.x[j]);
                    let (_, f) = kernel.w_f(dx.norm_squared());
                    let drj = if j < nf { dr[j] } else { Vector::<D>::zeros() };
                    *div += (dr[i] - drj).dot(&dx) * f * q.volume(j);
                },
            );
            for (i, div) in divergence.iter().enumerate() {
                p.rho[i] *= 1.0 + div;
            }
        }
        for (i, d) in dr.iter().enumerate() {
            p.x[i] += d;
            domain.wrap(&mut p.x[i]);
        }
    }

    /// The shift of every fluid particle (capped, none at a free surface, along the wall at
    /// a wall), and the surface classes for the next call.
    fn displacements<const D: usize>(
        &self,
        p: &Particles<D>,
        around: &Neighbourhood<'_, D>,
        spacing: f64,
        dt: f64,
        previous: &mut Vec<SurfaceClass>,
    ) -> Vec<Vector<D>> {
        let kernel = around.kernel;
        let h = kernel.h();
        let u_scale = self.velocity_scale.unwrap_or_else(|| p.max_speed());
        let w_dp = kernel.w(spacing * spacing);
        let nf = p.n_fluid();
        if let Some(fs) = self.free_surface {
            if previous.len() != nf {
                // The first call: the classes from a pass of their own.
                *previous = (fs.points(p, around).iter()).map(|pt| pt.class).collect();
            }
        }
        // The volumes once per particle rather than a division per pair (measured by
        // `cargo bench --bench shifting`).
        let volumes: Vec<f64> = (0..p.len()).map(|j| p.volume(j)).collect();
        let rows = Rows {
            p,
            volumes: &volumes,
            previous: previous.as_slice(),
            w_dp,
            nf,
        };
        let sums = self.sums_with_power(&rows, around, kernel);
        let coef = self.beta * h * u_scale * dt;
        let cap = self.max_shift * spacing;
        let reach2 = (self.wall_reach * spacing).powi(2);
        // The classes from `lambda`; the normal only where the shift needs it (near the
        // surface), which is a few particles in a large body.
        let classes: Option<(FreeSurface, Vec<SurfaceClass>)> = self.free_surface.map(|fs| {
            let classes = sums.iter().map(|s| fs.class_of(s.surface.lambda()));
            (fs, classes.collect())
        });
        if let Some((_, classes)) = &classes {
            previous.clone_from(classes);
        }
        sums.iter()
            .enumerate()
            .map(|(i, s)| {
                let mut dr = -s.grad_c * coef;
                if let Some((fs, classes)) = &classes {
                    match fs.refine_class(classes[i], s.surface_neighbour) {
                        SurfaceClass::Surface => return Vector::<D>::zeros(),
                        SurfaceClass::NearSurface => {
                            let normal = s.surface.normal();
                            dr -= normal * dr.dot(&normal);
                        }
                        SurfaceClass::Interior => {}
                    }
                }
                let n = s.wall_normal.norm();
                if s.wall_r2 < reach2 && n > 0.0 {
                    let normal = s.wall_normal / n;
                    dr -= normal * dr.dot(&normal);
                }
                let len = dr.norm();
                if len > cap {
                    dr *= cap / len;
                }
                dr
            })
            .collect()
    }

    /// [`Shifting::sums`] with the anti-clumping power: Lind's `n = 4` (the default) as two
    /// squarings, compiled as such (`powi` with an exponent known only at run time is a
    /// library call per pair).
    fn sums_with_power<const D: usize, K: SmoothingKernel>(
        &self,
        rows: &Rows<'_, D>,
        around: &Neighbourhood<'_, D>,
        k: &K,
    ) -> Vec<Sums<D>> {
        match self.anti_clumping_n {
            4 => self.sums(rows, around, k, |q| (q * q) * (q * q)),
            n => self.sums(rows, around, k, |q| q.powi(n)),
        }
    }

    /// The sums of every fluid row with kernel `k`; `power(q)` is `q^n`.
    fn sums<const D: usize, K: SmoothingKernel>(
        &self,
        rows: &Rows<'_, D>,
        around: &Neighbourhood<'_, D>,
        k: &K,
        power: impl Fn(f64) -> f64 + Sync,
    ) -> Vec<Sums<D>> {
        let Rows {
            p,
            volumes,
            previous,
            w_dp,
            nf,
        } = *rows;
        let domain = around.domain;
        let support2 = k.support().powi(2);
        let inv_w_dp = 1.0 / w_dp;
        let aware = self.free_surface.is_some();
        let mut sums = vec![Sums::<D>::default(); nf];
        for_each_row(
            around.exec,
            around.pairs,
            0..nf,
            &mut sums,
            |_| Sums::default(),
            |i, j, s| {
                let dx = domain.delta(&p.x[i], &p.x[j]);
                let r2 = dx.norm_squared();
                let (w, f) = k.w_f(r2);
                let vj = volumes[j];
                let factor = if self.anti_clumping {
                    1.0 + self.anti_clumping_r * power(w * inv_w_dp)
                } else {
                    1.0
                };
                s.grad_c += dx * (factor * f * vj);
                if aware {
                    s.surface.add(&dx, f, vj);
                    s.surface_neighbour |=
                        j < nf && previous[j] == SurfaceClass::Surface && r2 < support2;
                }
                if j >= nf && self.wall_reach > 0.0 {
                    s.wall_normal += dx * (f * vj);
                    s.wall_r2 = s.wall_r2.min(r2);
                }
            },
        );
        sums
    }
}

/// What the shifting pass reads of the particles.
#[derive(Clone, Copy)]
struct Rows<'a, const D: usize> {
    p: &'a Particles<D>,
    /// `m / rho` of every particle.
    volumes: &'a [f64],
    /// The fluid particles' classes from the previous call.
    previous: &'a [SurfaceClass],
    /// `W(dp)`.
    w_dp: f64,
    nf: usize,
}

/// What the shifting pass sums over a fluid particle's neighbours.
#[derive(Clone, Copy, Debug)]
struct Sums<const D: usize> {
    grad_c: Vector<D>,
    /// The free-surface sums at the current positions.
    surface: SurfaceSums<D>,
    /// A fluid neighbour within the support was on the free surface at the last call.
    surface_neighbour: bool,
    /// `sum_{j wall} gradW_ij V_j`: towards the walls.
    wall_normal: Vector<D>,
    /// The squared distance to the nearest wall particle.
    wall_r2: f64,
}

impl<const D: usize> Default for Sums<D> {
    fn default() -> Self {
        Self {
            grad_c: Vector::<D>::zeros(),
            surface: SurfaceSums::default(),
            surface_neighbour: false,
            wall_normal: Vector::<D>::zeros(),
            wall_r2: f64::INFINITY,
        }
    }
}
