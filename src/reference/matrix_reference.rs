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
//! `(M V)_i = sum_k [rows_k = i] M_k V[cols_k]`, each term's values `M_k` written into the
//! matrix itself. This stores about twenty pair-length vectors, some 370 values per particle
//! beyond what the fused passes hold at about 20 pairs per particle (measured by
//! `sph-bench/matrix_vs_fused.sh`: 3.6 kB per particle against 0.63 kB; the paper's §6
//! estimate was 10N–100N entries); it exists to check the fused loop and to measure what
//! materialising costs.
//!
//! The interaction matrix is a [`nalgebra_sparse::CsrMatrix`] assembled from the pair list
//! at each evaluation (its [`nalgebra_sparse::pattern::SparsityPattern`] is `I`'s; one
//! matrix whose values each product overwrites, so the pattern is stored once). The
//! gathers, the elementwise operations and the products run on the scene's execution
//! (serial, or rows and pair chunks on the rayon pool, [`sph_runtime::pair_pass`]); every
//! entry and every row sum is computed in the same order either way, so the results are the
//! same bits for any thread count.

use super::{delegate_paper_wcsph, PaperWcsph, Viscosity};
use nalgebra_sparse::pattern::SparsityPattern;
use nalgebra_sparse::CsrMatrix;
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::neighbours::PairList;
use sph_runtime::pair_pass::{for_each_particle, Execution};
use sph_runtime::{RateContext, Rates, Scheme};
use std::sync::Mutex;

/// The paper's scheme as gathers, elementwise vector operations and sparse mat-vecs.
#[derive(Debug)]
pub struct MatrixReference {
    pub params: PaperWcsph,
    /// The pair-length and particle-length vectors of the last evaluation, reused by the
    /// next: allocating a dozen fresh vectors per evaluation spent half the time in page
    /// faults (47% of a step in the kernel at 10⁵ particles, `perf`).
    workspace: Mutex<Workspace>,
}

impl Clone for MatrixReference {
    fn clone(&self) -> Self {
        Self::new(self.params)
    }
}

impl MatrixReference {
    pub fn new(params: PaperWcsph) -> Self {
        Self {
            params,
            workspace: Mutex::new(Workspace::default()),
        }
    }
}

/// Vectors kept from one evaluation to the next.
#[derive(Debug, Default)]
pub struct Workspace {
    reals: Vec<Vec<f64>>,
    indices: Vec<Vec<usize>>,
}

impl Workspace {
    /// A vector of `len` values that the caller overwrites (its old contents stay).
    fn reals(&mut self, len: usize) -> Vec<f64> {
        let mut v = self.reals.pop().unwrap_or_default();
        v.resize(len, 0.0);
        v
    }

    fn indices(&mut self) -> Vec<usize> {
        let mut v = self.indices.pop().unwrap_or_default();
        v.clear();
        v
    }
}

/// The interaction matrix `I` of a pair list: its pattern as a CSR matrix (whose values each
/// product sets) and the row of every non-zero (the paper's `rows` vector, for gathers).
pub struct Interaction {
    pub matrix: CsrMatrix<f64>,
    pub rows: Vec<usize>,
    exec: Execution,
    workspace: Workspace,
}

impl Interaction {
    /// `I` of `pairs` (square: every particle is a row and a column), its vectors taken
    /// from `workspace`.
    pub fn new(pairs: &PairList, exec: Execution, mut workspace: Workspace) -> Self {
        let n = pairs.n_rows();
        let mut offsets = workspace.indices();
        offsets.extend(pairs.offsets.iter().map(|&o| o as usize));
        let mut cols = workspace.indices();
        cols.extend(pairs.cols.iter().map(|&c| c as usize));
        let mut rows = workspace.indices();
        rows.extend((0..n).flat_map(|i| std::iter::repeat_n(i, pairs.row(i).len())));
        let pattern = SparsityPattern::try_from_offsets_and_indices(n, n, offsets, cols)
            .expect("a pair list is a valid sparsity pattern: sorted rows, columns in range");
        let values = workspace.reals(pattern.nnz());
        let matrix = CsrMatrix::try_from_pattern_and_values(pattern, values)
            .expect("one value per non-zero");
        Self {
            matrix,
            rows,
            exec,
            workspace,
        }
    }

    /// Vectors taken from [`Self::pair_vector`] or [`Self::product`], back for reuse.
    pub fn recycle(&mut self, used: impl IntoIterator<Item = Vec<f64>>) {
        self.workspace.reals.extend(used);
    }

    /// Every vector back, for the next evaluation.
    pub fn into_workspace(self) -> Workspace {
        let mut ws = self.workspace;
        let (pattern, values) = self.matrix.into_pattern_and_values();
        let (offsets, cols) = pattern.disassemble();
        ws.indices.extend([offsets, cols, self.rows]);
        ws.reals.push(values);
        ws
    }

    /// The number of non-zeros (pairs).
    pub fn nnz(&self) -> usize {
        self.rows.len()
    }

    /// The pair-length vector `f(k, i, j)` over the non-zeros `k = (i, j)` (a gather or an
    /// elementwise operation).
    pub fn pair_vector(&mut self, f: impl Fn(usize, usize, usize) -> f64 + Sync) -> Vec<f64> {
        let mut out = self.workspace.reals(self.nnz());
        fill_pairs(
            self.exec,
            &self.rows,
            self.matrix.col_indices(),
            &mut out,
            f,
        );
        out
    }

    /// `M v`, where `M` has the pattern of `I` and the value `vals(k, i, j)` at each non-zero
    /// `k = (i, j)`, written into the matrix's own values.
    pub fn product(
        &mut self,
        vals: impl Fn(usize, usize, usize) -> f64 + Sync,
        v: &[f64],
    ) -> Vec<f64> {
        let mut y = self.workspace.reals(self.matrix.nrows());
        let (pattern, values) = self.matrix.pattern_and_values_mut();
        fill_pairs(self.exec, &self.rows, pattern.minor_indices(), values, vals);
        let m = &self.matrix;
        for_each_particle(self.exec, 0..y.len(), &mut y, |i, yi| {
            let row = m.row(i);
            *yi = (row.values().iter().zip(row.col_indices()))
                .map(|(a, &c)| a * v[c])
                .sum();
        });
        y
    }
}

/// `out[k] = f(k, rows[k], cols[k])` over the non-zeros, on `exec`.
fn fill_pairs(
    exec: Execution,
    rows: &[usize],
    cols: &[usize],
    out: &mut [f64],
    f: impl Fn(usize, usize, usize) -> f64 + Sync,
) {
    for_each_particle(exec, 0..out.len(), out, |k, o| *o = f(k, rows[k], cols[k]));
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
        let workspace = std::mem::take(&mut *self.workspace.lock().expect("not poisoned"));
        let mut inter = Interaction::new(pairs, ctx.exec, workspace);

        // Gathers: one pair-length vector per matrix and component.
        let delta = |i: usize, j: usize| ctx.domain.delta(&p.x[i], &p.x[j]);
        let dx: Vec<Vec<f64>> = (0..D)
            .map(|a| inter.pair_vector(|_, i, j| delta(i, j)[a]))
            .collect();
        let du: Vec<Vec<f64>> = (0..D)
            .map(|a| inter.pair_vector(|_, i, j| p.u[j][a] - p.u[i][a]))
            .collect();
        let dug: Vec<Vec<f64>> = (0..D)
            .map(|a| inter.pair_vector(|_, i, j| p.ug[j][a] - p.u[i][a]))
            .collect();
        let drho = inter.pair_vector(|_, i, j| p.rho[j] - p.rho[i]);
        let dp = inter.pair_vector(|_, i, j| p.p[j] + p.p[i]);

        // Elementwise.
        let r2 = inter.pair_vector(|k, _, _| (0..D).map(|a| dx[a][k] * dx[a][k]).sum());
        let grad_w_size = inter.pair_vector(|k, _, _| prm.kernel.w_f(r2[k]).1);
        let grad_w: Vec<Vec<f64>> = (0..D)
            .map(|a| inter.pair_vector(|k, _, _| dx[a][k] * grad_w_size[k]))
            .collect();
        let dot = |u: &[Vec<f64>], v: &[Vec<f64>], k: usize| {
            (0..D).map(|a| u[a][k] * v[a][k]).sum::<f64>()
        };
        let visc_factor = 2.0 * (D as f64 + 2.0);
        let pi = inter.pair_vector(|k, _, _| visc_factor * dot(&dug, &dx, k) / (r2[k] + eta2));

        // Continuity and diffusion.
        let cont = inter.product(|k, _, _| dot(&du, &grad_w, k), &volume);
        let diff_vals = |k: usize, _: usize, j: usize| {
            if j >= nf && !prm.diffusion_with_walls {
                0.0
            } else {
                drho[k] * dot(&dx, &grad_w, k) / (r2[k] + eta2)
            }
        };
        let diff = inter.product(diff_vals, &volume);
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

        // Momentum, component by component.
        for a in (0..D).filter(|_| ctx.set.momentum()) {
            let press = inter.product(|k, _, _| dp[k] * grad_w[a][k], &volume);
            let visc = match prm.viscosity {
                Viscosity::None => None,
                Viscosity::Paper { .. } => {
                    Some(inter.product(|k, _, _| pi[k] * grad_w[a][k], &volume))
                }
                Viscosity::Morris { .. } => {
                    let vals = |k: usize, i: usize, j: usize| {
                        (p.rho[i] + p.rho[j]) * dot(&dx, &grad_w, k) / (r2[k] + eta2) * dug[a][k]
                    };
                    Some(inter.product(vals, &volume))
                }
            };
            for i in 0..nf {
                let visc_coef = match prm.viscosity {
                    Viscosity::None => 0.0,
                    Viscosity::Paper { nu } => nu * prm.rho0 / p.rho[i],
                    Viscosity::Morris { nu } => nu / p.rho[i],
                };
                let visc_i = visc.as_ref().map_or(0.0, |v| v[i]);
                out.du[i][a] = -press[i] / p.rho[i] + ctx.body_force[a] + visc_coef * visc_i;
            }
            inter.recycle([press].into_iter().chain(visc));
        }
        inter.recycle([drho, dp, r2, grad_w_size, pi, cont, diff]);
        inter.recycle(dx.into_iter().chain(du).chain(dug).chain(grad_w));
        *self.workspace.lock().expect("not poisoned") = inter.into_workspace();
    }
}
