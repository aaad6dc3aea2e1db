//! The paper's scheme as one fused per-particle neighbour loop (the paper's §1 "common
//! approach"): for each particle, one pass over its neighbours accumulates every sum.
//! See [`super`] for the equations.

use super::{delegate_paper_wcsph, PaperWcsph, Viscosity};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::pair_pass::for_each_row;
use sph_runtime::{RateContext, Rates, Scheme, Vector};

/// The paper's scheme, hand-written as a neighbour loop.
#[derive(Clone, Debug)]
pub struct LoopReference {
    pub params: PaperWcsph,
}

impl LoopReference {
    pub fn new(params: PaperWcsph) -> Self {
        Self { params }
    }
}

/// Per-row accumulators.
#[derive(Clone, Copy)]
struct Acc<const D: usize> {
    continuity: f64,
    diffusion: f64,
    pressure: Vector<D>,
    viscous: Vector<D>,
}

impl<const D: usize> Scheme<D> for LoopReference {
    fn name(&self) -> String {
        "paper WCSPH (hand-written loop)".into()
    }
    delegate_paper_wcsph!();

    fn rates(&self, ctx: &RateContext<'_, D>, out: &mut Rates<D>) {
        let prm = &self.params;
        let p = ctx.particles;
        let kernel = prm.kernel;
        let eta2 = prm.eta2();
        let diff_coef = prm.diffusion_coefficient();
        let nf = p.n_fluid();
        let (want_rho, want_u) = (ctx.set.density(), ctx.set.momentum());
        let n_rows = if ctx.wall_density_rates && want_rho {
            p.owned().end
        } else {
            nf
        };
        let visc_factor = 2.0 * (D as f64 + 2.0);
        let zero = Acc {
            continuity: 0.0,
            diffusion: 0.0,
            pressure: Vector::<D>::zeros(),
            viscous: Vector::<D>::zeros(),
        };
        let mut acc = vec![zero; n_rows];
        for_each_row(
            ctx.exec,
            ctx.pairs,
            0..n_rows,
            &mut acc,
            |_| zero,
            |i, j, a| {
                let dx = ctx.domain.delta(&p.x[i], &p.x[j]);
                let r2 = dx.norm_squared();
                let (_, f) = kernel.w_f(r2);
                let grad_w = dx * f;
                let vj = p.m[j] / p.rho[j];
                if want_rho {
                    a.continuity += (p.u[j] - p.u[i]).dot(&grad_w) * vj;
                    if prm.diffusion_with_walls || j < nf {
                        a.diffusion += (p.rho[j] - p.rho[i]) * dx.dot(&grad_w) / (r2 + eta2) * vj;
                    }
                }
                if want_u && i < nf {
                    a.pressure += grad_w * ((p.p[j] + p.p[i]) * vj);
                    let du = p.ug[j] - p.u[i];
                    match prm.viscosity {
                        Viscosity::None => {}
                        Viscosity::Paper { .. } => {
                            let pi = visc_factor * du.dot(&dx) / (r2 + eta2);
                            a.viscous += grad_w * (pi * vj);
                        }
                        Viscosity::Morris { .. } => {
                            a.viscous +=
                                du * ((p.rho[i] + p.rho[j]) * dx.dot(&grad_w) / (r2 + eta2) * vj);
                        }
                    }
                }
            },
        );
        for (i, a) in acc.iter().enumerate() {
            let rho_i = p.rho[i];
            if want_rho {
                out.drho[i] = -rho_i * a.continuity + diff_coef * a.diffusion;
            }
            if want_u && i < nf {
                let visc = match prm.viscosity {
                    Viscosity::None => Vector::<D>::zeros(),
                    Viscosity::Paper { nu } => a.viscous * (nu * prm.rho0 / rho_i),
                    Viscosity::Morris { nu } => a.viscous * (nu / rho_i),
                };
                out.du[i] = -a.pressure / rho_i + ctx.body_force + visc;
            }
        }
    }
}
