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
//! wall feels no push), but they never move. Two options, both off by default:
//!
//! - `wall_reach > 0`: a fluid particle whose nearest wall particle is closer than
//!   `wall_reach` spacings is *at the wall*, and the component of its shift along the wall's
//!   normal `n_i` (the direction of `sum_{j wall} gradW_ij V_j`, towards the wall) is
//!   removed, so shifting only slides it along the wall.
//! - `correct_density`: each density follows its kernel sum through the shift. The shift
//!   changes `sum_j m_j W_ij` of particle `i` by `c_i` (computed exactly, at the positions
//!   before and after the shift, walls included); the density takes `c_i` smoothed over the
//!   fluid neighbours by a conservative Shepard filter (see `kernel_sum_change`), which keeps
//!   the mean of the `c_i` exactly. Two pair passes after the shift.
//!
//! **Volume in a closed box.** The continuity equation is written for `u`, not for the
//! transport velocity `u + dr/dt`, so a shift that the density does not follow changes the
//! fluid's volume `sum m/rho`: shifting towards a uniform arrangement lowers the kernel sums
//! on average (to first order, without the anti-clumping factor and the cap,
//! `sum_i c_i = -2 beta h U dt sum_i rho_i |grad C_i|^2`), while the
//! densities stay, and in a flow that keeps disordering the particles this accumulates.
//! Measured in the lid-driven cavity (`scenes/lid_driven_cavity.toml`, Re = 100, 50²,
//! background pressure, δ-SPH diffusion; `cargo test --release --test suite cavity --
//! --include-ignored --nocapture`), volume at t = 2 and t = 20:
//!
//! | | t = 2 | t = 20 | kinetic energy at t = 20 | centreline u vs Ghia et al. 1982 (RMS of U) |
//! | --- | --- | --- | --- | --- |
//! | no shifting | +0.02% | -0.09% | 0.01971 | 8.65% |
//! | shifting | -0.51% | -2.54% | 0.78 × | 8.70% |
//! | shifting, `correct_density` | +0.13% | +0.76% | 1.08 × | 8.46% |
//!
//! In the periodic Taylor–Green box (`scenes/taylor_green.toml`, 50²) the volume goes
//! -0.70% by t = 0.25 without the correction (the initial lattice relaxing) and -0.005% with
//! it. What is
//! left in the cavity is not the shift: each corrected shift keeps `rho_i - sum_j m_j W_ij`
//! to round-off, and the drift comes from the flow's steps between shifts at a shifted
//! arrangement (measured with shifting switched off for single steps). The earlier
//! correction `rho_i (1 + sum_j (dr_i - dr_j) . gradW_ij V_j)` (Sun et al. 2019's `-rho div
//! dr`, linear in the shift) gave +0.75% at t = 3; the exact change without the filter,
//! +2.24% at t = 20 (the density diffusion turns the kernel sums' noise into a drift); a
//! non-conservative Shepard filter, -0.98%. `wall_reach = 1.5`: +0.96% at t = 3 and a
//! particle through the corner of the lid. Velocities are not Taylor-corrected to the new
//! position (tried: the volume at t = 2 moved from -0.59% to -0.56%). Nor is it the pair list
//! the next step starts from: the table is measured with the list brought up to date after
//! each shift (`Simulation::step_untimed`); while the next step's density rate summed the pairs
//! of the positions before the shift the figures were -2.11% and +0.77% at t = 20.

use crate::domain::Domain;
use crate::free_surface::{FreeSurface, SurfaceClass, SurfaceSums};
use crate::kernel::{Kernel, SmoothingKernel};
use crate::neighbours::PairList;
use crate::pair_pass::{for_each_row, for_each_row_with_kernel, Execution, Neighbourhood};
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
    /// Each density follows its kernel sum through the shift (see the module docs).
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

/// What a shift over several ranks exchanges between its passes: a later pass reads at
/// the halo copies what only their owners compute. Nothing to do in one process (`()`).
pub trait ShiftExchange<const D: usize> {
    /// The owners' shifted positions over the fluid halo copies'.
    fn positions(&mut self, p: &mut Particles<D>);
    /// The owners' `values` (`width` per fluid particle) over the fluid halo copies'.
    fn fluid_values(&mut self, values: &mut [f64], width: usize);
}

impl<const D: usize> ShiftExchange<D> for () {
    fn positions(&mut self, _p: &mut Particles<D>) {}
    fn fluid_values(&mut self, _values: &mut [f64], _width: usize) {}
}

impl Shifting {
    /// Moves the fluid particles of `p` by the shifting displacement for a step `dt` (and,
    /// with `correct_density`, gives their densities its divergence). `surface` carries the
    /// fluid particles' surface classes from one call to the next (see the module docs; empty
    /// at the start). On one rank of several, `exchange` brings the halo copies the owners'
    /// shifted positions before `correct_density`'s kernel sums, and its sums before its
    /// filter; `&mut ()` in one process.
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
        exchange: &mut dyn ShiftExchange<D>,
    ) {
        let around = Neighbourhood {
            pairs,
            domain,
            kernel,
            exec,
        };
        let (dr, sums_before) = self.displacements(p, &around, spacing, dt, surface);
        for (i, d) in dr.iter().enumerate() {
            p.x[i] += d;
            domain.wrap(&mut p.x[i]);
        }
        if self.correct_density {
            exchange.positions(p);
            let change = kernel_sum_change(p, &around, &sums_before, exchange);
            for (rho, c) in p.rho.iter_mut().zip(change) {
                *rho += c;
            }
        }
    }

    /// The fluid particles' surface classes from a pass of their own (what the first call
    /// of [`Self::apply`] starts from); empty without free-surface detection. Over several
    /// ranks the halo copies' classes are then the owners' (their rows are cut).
    pub fn classify<const D: usize>(
        &self,
        p: &Particles<D>,
        pairs: &PairList,
        domain: &Domain<D>,
        kernel: &Kernel,
        exec: Execution,
    ) -> Vec<SurfaceClass> {
        let around = Neighbourhood {
            pairs,
            domain,
            kernel,
            exec,
        };
        self.free_surface.map_or(Vec::new(), |fs| {
            (fs.points(p, &around).iter()).map(|pt| pt.class).collect()
        })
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
    ) -> (Vec<Vector<D>>, Vec<f64>) {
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
        let sums = self.sums_with_power(&rows, around);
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
        let kernel_sums = sums.iter().map(|s| s.kernel_sum).collect();
        let dr = sums
            .iter()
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
            .collect();
        (dr, kernel_sums)
    }

    /// [`Shifting::sums`] with the anti-clumping power: Lind's `n = 4` (the default) as two
    /// squarings, compiled as such (`powi` with an exponent known only at run time is a
    /// library call per pair).
    fn sums_with_power<const D: usize>(
        &self,
        rows: &Rows<'_, D>,
        around: &Neighbourhood<'_, D>,
    ) -> Vec<Sums<D>> {
        match self.anti_clumping_n {
            4 => self.sums(rows, around, |q| (q * q) * (q * q)),
            n => self.sums(rows, around, |q| q.powi(n)),
        }
    }

    /// The sums of every fluid row; `power(q)` is `q^n`.
    fn sums<const D: usize>(
        &self,
        rows: &Rows<'_, D>,
        around: &Neighbourhood<'_, D>,
        power: impl Fn(f64) -> f64 + Sync,
    ) -> Vec<Sums<D>> {
        let Rows {
            p,
            volumes,
            previous,
            w_dp,
            nf,
        } = *rows;
        let support2 = around.kernel.support().powi(2);
        let inv_w_dp = 1.0 / w_dp;
        let aware = self.free_surface.is_some();
        let mut sums = vec![Sums::<D>::default(); nf];
        for_each_row_with_kernel(
            around,
            &p.x,
            0..nf,
            &mut sums,
            |_| Sums::default(),
            |_, n, s| {
                let (j, dx, r2, w, f) = (n.j, n.dx, n.r2, n.w, n.f);
                let vj = volumes[j];
                let factor = if self.anti_clumping {
                    1.0 + self.anti_clumping_r * power(w * inv_w_dp)
                } else {
                    1.0
                };
                s.grad_c += dx * (factor * f * vj);
                s.kernel_sum += p.m[j] * w;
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

/// The density change that `correct_density` gives each fluid particle after a shift.
///
/// The change of its kernel sum, `c_i = sum_j m_j W_ij` at the current positions minus
/// `before` (the same sum before the shift), is exact but noisy: the shift moves particles
/// on a scale below the kernel's, and the density diffusion would turn that noise into a
/// drift of the mean. So the change is smoothed over the fluid neighbours by a conservative
/// Shepard filter,
///
/// ```text
/// c~_i = c_i + sum_j (c_j - c_i) W_ij 2 / (S_i + S_j),      S_i = W(0) + sum_j W_ij,
/// ```
///
/// which is Shepard's average `(c_i W(0) + sum_j c_j W_ij) / S_i` where `S` is uniform and,
/// its weights being symmetric, keeps `sum_i c_i` exactly.
fn kernel_sum_change<const D: usize>(
    p: &Particles<D>,
    around: &Neighbourhood<'_, D>,
    before: &[f64],
    exchange: &mut dyn ShiftExchange<D>,
) -> Vec<f64> {
    let Neighbourhood {
        pairs,
        domain,
        kernel,
        exec,
    } = *around;
    let nf = p.n_fluid();
    let w0 = kernel.w(0.0);
    // (c_i, S_i)
    let mut sums = vec![(0.0, 0.0); nf];
    for_each_row_with_kernel(
        around,
        &p.x,
        0..nf,
        &mut sums,
        |i| (-before[i], w0),
        |_, n, (change, shepard)| {
            *change += p.m[n.j] * n.w;
            if n.j < nf {
                *shepard += n.w;
            }
        },
    );
    // The filter reads `(c_j, S_j)` at neighbours: the owners' at the halo copies.
    let mut flat: Vec<f64> = sums.iter().flat_map(|&(c, w)| [c, w]).collect();
    exchange.fluid_values(&mut flat, 2);
    let sums: Vec<(f64, f64)> = flat.chunks(2).map(|v| (v[0], v[1])).collect();
    let mut smoothed = vec![0.0; nf];
    for_each_row(
        exec,
        pairs,
        0..nf,
        &mut smoothed,
        |i| sums[i].0,
        |i, j, c| {
            if j < nf {
                let w = kernel.w(domain.delta(&p.x[i], &p.x[j]).norm_squared());
                *c += (sums[j].0 - sums[i].0) * w * 2.0 / (sums[i].1 + sums[j].1);
            }
        },
    );
    smoothed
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
    /// `sum_j m_j W_ij` at the positions before the shift (the self term left out).
    kernel_sum: f64,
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
            kernel_sum: 0.0,
            surface: SurfaceSums::default(),
            surface_neighbour: false,
            wall_normal: Vector::<D>::zeros(),
            wall_r2: f64::INFINITY,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::test_kernel;
    use crate::lattice::block;
    use crate::neighbours::brute_force;
    use crate::particles::Particle;
    use crate::vector::Vector2;

    /// A periodic 16 x 16 box (`dx = 1`) whose lattice is perturbed by a smooth, deterministic
    /// field, its kernel and its pairs.
    fn perturbed_box() -> (Particles<2>, Domain<2>, Kernel, PairList) {
        let fluid: Vec<_> = block(Vector2::zeros(), 16, 16, 1.0)
            .into_iter()
            .enumerate()
            .map(|(k, x)| {
                let a = 0.7 * k as f64;
                Particle {
                    x: x + Vector2::new(0.15 * a.sin(), 0.15 * (1.3 * a).cos()),
                    u: Vector2::zeros(),
                    rho: 1.0,
                    p: 0.0,
                    m: 1.0,
                }
            })
            .collect();
        let p = Particles::new(&fluid, &[]);
        let domain =
            Domain::new(Vector2::zeros(), Vector2::new(16.0, 16.0)).with_periodic([true, true]);
        let kernel = Kernel::new(test_kernel::wendland_c2(), 1.3, 2);
        // A skin, so that the pairs the shift brings within the support are listed.
        let pairs = brute_force(&p.x, &domain, 1.2 * kernel.support());
        (p, domain, kernel, pairs)
    }

    fn kernel_sums(p: &Particles<2>, domain: &Domain<2>, kernel: &Kernel) -> Vec<f64> {
        (p.fluid())
            .map(|i| {
                (0..p.len())
                    .map(|j| p.m[j] * kernel.w(domain.delta(&p.x[i], &p.x[j]).norm_squared()))
                    .sum()
            })
            .collect()
    }

    fn shifted(correct_density: bool) -> (Particles<2>, Particles<2>, Domain<2>, Kernel) {
        let (mut p, domain, kernel, pairs) = perturbed_box();
        let before = p.clone();
        let shifting = Shifting {
            velocity_scale: Some(1.0),
            free_surface: None,
            correct_density,
            ..Shifting::default()
        };
        let mut classes = Vec::new();
        let exec = Execution::Serial;
        shifting.apply(
            &mut p,
            &pairs,
            &domain,
            &kernel,
            1.0,
            0.01,
            exec,
            &mut classes,
            &mut (),
        );
        (before, p, domain, kernel)
    }

    #[test]
    fn corrected_densities_keep_the_mean_change_of_the_kernel_sums_and_smooth_its_noise() {
        let (before, after, domain, kernel) = shifted(true);
        let moved = (before.fluid())
            .map(|i| domain.delta(&before.x[i], &after.x[i]).norm())
            .fold(0.0, f64::max);
        assert!(moved > 0.01, "the shift moved particles by at most {moved}");
        let (s0, s1) = (
            kernel_sums(&before, &domain, &kernel),
            kernel_sums(&after, &domain, &kernel),
        );
        let n = before.n_fluid() as f64;
        let exact: Vec<f64> = s1.iter().zip(&s0).map(|(a, b)| a - b).collect();
        let given: Vec<f64> = (after.rho.iter().zip(&before.rho))
            .map(|(a, b)| a - b)
            .collect();
        let mean = |v: &[f64]| v.iter().sum::<f64>() / n;
        let spread = |v: &[f64]| {
            let m = mean(v);
            (v.iter().map(|c| (c - m).powi(2)).sum::<f64>() / n).sqrt()
        };
        // Shifting towards a uniform lattice lowers the kernel sums on average; the densities
        // follow that mean change, to a small fraction of it.
        assert!(mean(&exact) < 0.0, "{}", mean(&exact));
        let off = (mean(&given) - mean(&exact)).abs() / mean(&exact).abs();
        assert!(
            off < 0.05,
            "mean change {} against {}",
            mean(&given),
            mean(&exact)
        );
        // ... and carry less of the particle-to-particle noise.
        assert!(
            spread(&given) < 0.5 * spread(&exact),
            "{} {}",
            spread(&given),
            spread(&exact)
        );
    }

    #[test]
    fn without_the_correction_a_shift_leaves_the_densities_alone() {
        let (before, after, ..) = shifted(false);
        assert_eq!(before.rho, after.rho);
        assert_ne!(before.x, after.x);
    }
}
