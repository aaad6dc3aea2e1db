//! Generalized wall boundary condition of Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057.
//!
//! For each wall particle `w`, sums run over fluid neighbours `f` only:
//!
//! ```text
//! p_w  = ( sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf ) / sum_f W_wf     (eq. 27)
//! ug_w = 2 u_w - sum_f u_f W_wf / sum_f W_wf          (no-slip, eq. 22-23)
//! ug_w = sum_f u_f W_wf / sum_f W_wf                    (free-slip: no mean shear from the wall)
//! rho_w = rho(p_w)                                                                      (inverse EOS)
//! ```
//!
//! For walls at rest (`u_w = a_w = 0`) `ug_w` is minus the kernel-averaged fluid velocity:
//! the no-slip condition seen by the viscous term. A moving wall ([`crate::wall_motion`])
//! brings its velocity `u_w` and acceleration `a_w`. The continuity and pressure terms see the
//! wall's true velocity `u_w`. A wall particle with no fluid neighbour gets
//! `p_w = 0`, `rho_w = rho(0)`, `ug_w = 0` (no division by an empty sum). When the scheme
//! does not read `ug` (no viscous term active), its sum is skipped and `ug_w` is left as is.

use super::BoundaryContext;
use crate::kernel::SmoothingKernel;
use crate::pair_pass::for_each_row;
use crate::particles::Particles;
use crate::vector::Vector;

/// Per-wall sums over fluid neighbours.
#[derive(Clone, Copy)]
struct Sums<const D: usize> {
    w: f64,
    pw: f64,
    rho_r_w: Vector<D>,
    u_w: Vector<D>,
}

/// Extrapolates pressure, density and ghost velocity onto the wall particles.
pub fn apply<const D: usize>(particles: &mut Particles<D>, ctx: &BoundaryContext<'_, D>) {
    let nf = particles.n_fluid();
    let walls = particles.walls();
    let zero = Sums {
        w: 0.0,
        pw: 0.0,
        rho_r_w: Vector::<D>::zeros(),
        u_w: Vector::<D>::zeros(),
    };
    let mut sums = vec![zero; walls.len()];
    let ghost = ctx.scheme.reads_ghost_velocity();
    {
        let p: &Particles<D> = particles;
        for_each_row(
            ctx.exec,
            ctx.pairs,
            walls.clone(),
            &mut sums,
            |_| zero,
            |w, f, s| {
                if f >= nf {
                    return; // wall neighbours do not contribute
                }
                let dx = ctx.domain.delta(&p.x[w], &p.x[f]); // x_f - x_w
                let wf = ctx.kernel.w(dx.norm_squared());
                s.w += wf;
                s.pw += p.p[f] * wf;
                s.rho_r_w -= dx * (p.rho[f] * wf);
                if ghost {
                    s.u_w += p.u[f] * wf;
                }
            },
        );
    }
    for (k, s) in sums.iter().enumerate() {
        let w = walls.start + k;
        if s.w > 0.0 {
            let g = match ctx.wall_acceleration.get(k) {
                Some(a) => ctx.body_force - a,
                None => ctx.body_force,
            };
            let pw = (s.pw + g.dot(&s.rho_r_w)) / s.w;
            particles.p[w] = pw;
            particles.rho[w] = ctx.scheme.density(pw);
            if ghost {
                let mean = s.u_w / s.w;
                particles.ug[w] = if ctx.free_slip.get(k).copied().unwrap_or(false) {
                    mean
                } else {
                    particles.u[w] * 2.0 - mean
                };
            }
        } else {
            particles.p[w] = 0.0;
            particles.rho[w] = ctx.scheme.density(0.0);
            if ghost {
                particles.ug[w] = particles.u[w];
            }
        }
    }
}
