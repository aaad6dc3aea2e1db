//! Particle shifting in the δ⁺-SPH style (Sun, Colagrossi, Marrone & Zhang 2017,
//! J. Comput. Phys. 337:1) with Lind's anti-clumping factor (Lind et al. 2012).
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
//! check before this project started found shifting without it does not cure Taylor–Green); particles
//! whose kernel sum `sum_j W_ij V_j` (self included) is below a threshold are left alone, a
//! crude free-surface test; the shift is capped at `max_shift` (in units of `dp`).
//! Fields are not Taylor-corrected to the new position.

use crate::domain::Domain;
use crate::kernel::{Kernel, SmoothingKernel};
use crate::neighbours::PairList;
use crate::pair_pass::{for_each_row, Execution};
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
    /// Skip particles whose kernel sum is below this (near a free surface).
    pub surface_threshold: Option<f64>,
    /// Largest shift, in particle spacings.
    pub max_shift: f64,
}

impl Default for Shifting {
    fn default() -> Self {
        Self {
            beta: 4.0,
            anti_clumping: true,
            anti_clumping_r: 0.2,
            anti_clumping_n: 4,
            velocity_scale: None,
            surface_threshold: None,
            max_shift: 0.2,
        }
    }
}

impl Shifting {
    /// Moves the fluid particles of `p` by the shifting displacement for a step `dt`.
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
    ) {
        let h = kernel.h();
        let u_scale = self.velocity_scale.unwrap_or_else(|| p.max_speed());
        let w_dp = kernel.w(spacing * spacing);
        let nf = p.n_fluid();
        let mut grad_c = vec![(Vector::<D>::zeros(), 0.0); nf];
        {
            let q: &Particles<D> = p;
            for_each_row(
                exec,
                pairs,
                0..nf,
                &mut grad_c,
                |i| (Vector::<D>::zeros(), kernel.w(0.0) * q.volume(i)),
                |i, j, (g, sum)| {
                    let dx = domain.delta(&q.x[i], &q.x[j]);
                    let (w, f) = kernel.w_f(dx.norm_squared());
                    let vj = q.volume(j);
                    let factor = if self.anti_clumping {
                        1.0 + self.anti_clumping_r * (w / w_dp).powi(self.anti_clumping_n)
                    } else {
                        1.0
                    };
                    *g += dx * (factor * f * vj);
                    *sum += w * vj;
                },
            );
        }
        let coef = self.beta * h * u_scale * dt;
        let cap = self.max_shift * spacing;
        for (i, (g, sum)) in grad_c.iter().enumerate() {
            if self.surface_threshold.is_some_and(|t| *sum < t) {
                continue;
            }
            let mut dr = -g * coef;
            let n = dr.norm();
            if n > cap {
                dr *= cap / n;
            }
            p.x[i] += dr;
            domain.wrap(&mut p.x[i]);
        }
    }
}
