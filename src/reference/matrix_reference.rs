//! The paper's scheme in its literal matrix formulation (§2–4).
//!
//! Every per-pair quantity is a vector over the non-zeros of the interaction matrix `I`
//! (`rows`, `cols`), one materialised vector per matrix, component by component:
//!
//! ```text
//! Dx_a   = x_a[cols] - x_a[rows]  (minimum image)    Du_a  = u_a[cols] - u_a[rows]
//! Drho   = rho[cols] - rho[rows]                     Dp    = p[cols] + p[rows]   (a sum)
//! r2     = sum_a Dx_a^2                              gradW_size = F(r2)
//! gradW_a = Dx_a gradW_size                          pi = 2(d+2) sum_a Dug_a Dx_a / (r2 + eta^2)
//! ```
//!
//! and each sum over `j` is a sparse matrix-vector product with the volume vector,
//! `(M V)_i = sum_k [rows_k = i] M_k V[cols_k]`. This stores about a dozen pair-length vectors
//! (the paper's §6 estimate of 10N–100N entries); it exists to check the fused loop and to
//! measure what materialising costs. Execution is serial, as in the paper.

use super::{delegate_paper_wcsph, PaperWcsph, Viscosity};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::neighbours::PairList;
use sph_runtime::{RateContext, Rates, Scheme};

/// The paper's scheme as gathers, elementwise vector operations and sparse mat-vecs.
#[derive(Clone, Debug)]
pub struct MatrixReference {
    pub params: PaperWcsph,
}

impl MatrixReference {
    pub fn new(params: PaperWcsph) -> Self {
        Self { params }
    }
}

/// `y_i = sum_{k in row i} vals_k v[cols_k]`.
pub fn spmv(pairs: &PairList, vals: &[f64], v: &[f64]) -> Vec<f64> {
    (0..pairs.n_rows())
        .map(|i| {
            let (a, b) = (pairs.offsets[i] as usize, pairs.offsets[i + 1] as usize);
            (a..b).map(|k| vals[k] * v[pairs.cols[k] as usize]).sum()
        })
        .collect()
}

/// `field[cols] - field[rows]` for a scalar field.
fn gather_diff(pairs: &PairList, f: &[f64]) -> Vec<f64> {
    pairs.iter().map(|(i, j)| f[j] - f[i]).collect()
}

impl<const D: usize> Scheme<D> for MatrixReference {
    fn name(&self) -> String {
        "paper WCSPH (literal matrix formulation)".into()
    }
    delegate_paper_wcsph!();

    fn rates(&self, ctx: &RateContext<'_, D>, out: &mut Rates<D>) {
        let prm = &self.params;
        let p = ctx.particles;
        let pairs = ctx.pairs;
        let nf = p.n_fluid();
        let eta2 = prm.eta2();
        let volume: Vec<f64> = (0..p.len()).map(|i| p.volume(i)).collect();

        // Gathers: one pair-length vector per matrix and component.
        let dx_pairs: Vec<_> = pairs
            .iter()
            .map(|(i, j)| ctx.domain.delta(&p.x[i], &p.x[j]))
            .collect();
        let dx: Vec<Vec<f64>> = (0..D)
            .map(|a| dx_pairs.iter().map(|d| d[a]).collect())
            .collect();
        let du: Vec<Vec<f64>> = (0..D)
            .map(|a| pairs.iter().map(|(i, j)| p.u[j][a] - p.u[i][a]).collect())
            .collect();
        let dug: Vec<Vec<f64>> = (0..D)
            .map(|a| pairs.iter().map(|(i, j)| p.ug[j][a] - p.u[i][a]).collect())
            .collect();
        let drho = gather_diff(pairs, &p.rho);
        let dp: Vec<f64> = pairs.iter().map(|(i, j)| p.p[j] + p.p[i]).collect();

        // Elementwise.
        let r2: Vec<f64> = (0..pairs.len())
            .map(|k| (0..D).map(|a| dx[a][k] * dx[a][k]).sum())
            .collect();
        let grad_w_size: Vec<f64> = r2.iter().map(|&r| prm.kernel.w_f(r).1).collect();
        let grad_w: Vec<Vec<f64>> = (0..D)
            .map(|a| dx[a].iter().zip(&grad_w_size).map(|(d, g)| d * g).collect())
            .collect();
        let dot = |u: &[Vec<f64>], v: &[Vec<f64>], k: usize| {
            (0..D).map(|a| u[a][k] * v[a][k]).sum::<f64>()
        };
        let visc_factor = 2.0 * (D as f64 + 2.0);
        let pi: Vec<f64> = (0..pairs.len())
            .map(|k| visc_factor * dot(&dug, &dx, k) / (r2[k] + eta2))
            .collect();

        // Continuity and diffusion.
        let cont_vals: Vec<f64> = (0..pairs.len()).map(|k| dot(&du, &grad_w, k)).collect();
        let diff_vals: Vec<f64> = (0..pairs.len())
            .map(|k| {
                let wall_col = pairs.cols[k] as usize >= nf;
                if wall_col && !prm.diffusion_with_walls {
                    0.0
                } else {
                    drho[k] * dot(&dx, &grad_w, k) / (r2[k] + eta2)
                }
            })
            .collect();
        let cont = spmv(pairs, &cont_vals, &volume);
        let diff = spmv(pairs, &diff_vals, &volume);
        let dcoef = prm.diffusion_coefficient();
        let n_rows = if ctx.wall_density_rates {
            p.owned().end
        } else {
            nf
        };
        if ctx.set.density() {
            for i in 0..n_rows {
                out.drho[i] = -p.rho[i] * cont[i] + dcoef * diff[i];
            }
        }
        if !ctx.set.momentum() {
            return;
        }

        // Momentum, component by component.
        for a in 0..D {
            let press = spmv(
                pairs,
                &dp.iter()
                    .zip(&grad_w[a])
                    .map(|(x, g)| x * g)
                    .collect::<Vec<_>>(),
                &volume,
            );
            let visc = match prm.viscosity {
                Viscosity::None => vec![0.0; pairs.n_rows()],
                Viscosity::Paper { .. } => spmv(
                    pairs,
                    &pi.iter()
                        .zip(&grad_w[a])
                        .map(|(x, g)| x * g)
                        .collect::<Vec<_>>(),
                    &volume,
                ),
                Viscosity::Morris { .. } => {
                    let vals: Vec<f64> = pairs
                        .iter()
                        .enumerate()
                        .map(|(k, (i, j))| {
                            (p.rho[i] + p.rho[j]) * dot(&dx, &grad_w, k) / (r2[k] + eta2)
                                * dug[a][k]
                        })
                        .collect();
                    spmv(pairs, &vals, &volume)
                }
            };
            for i in 0..nf {
                let visc_coef = match prm.viscosity {
                    Viscosity::None => 0.0,
                    Viscosity::Paper { nu } => nu * prm.rho0 / p.rho[i],
                    Viscosity::Morris { nu } => nu / p.rho[i],
                };
                out.du[i][a] = -press[i] / p.rho[i] + ctx.body_force[a] + visc_coef * visc[i];
            }
        }
    }
}
