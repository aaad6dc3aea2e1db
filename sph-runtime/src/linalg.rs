//! Small dense matrices for per-particle corrections: the `D x D` type of the compiler's
//! matrix values and the safeguarded inverse that renormalisation needs.
//!
//! A renormalisation matrix `M_i = sum_j gradW_ij (x_j - x_i)^T V_j` is the identity on a
//! full, regular neighbourhood and becomes singular when particle `i` has too few neighbours
//! (isolated, or a line of particles at a free surface). Its inverse corrects gradients where
//! it exists; where it does not, the uncorrected gradient (the identity) is the only finite
//! choice, so [`inverse_or_identity`] returns that instead of infinities.

/// A `D x D` matrix (stack-allocated).
pub type Matrix<const D: usize> = nalgebra::SMatrix<f64, D, D>;

/// `m^-1`, or the identity when `m` is singular or ill-conditioned: `|det m|` at most
/// `1e-6 * max|m_ab|^D` (a neighbourhood far too sparse to correct), or a non-finite entry.
///
/// ```
/// use sph_runtime::linalg::{inverse_or_identity, Matrix};
/// let m = Matrix::<2>::new(2.0, 0.0, 0.0, 4.0);
/// assert_eq!(inverse_or_identity(&m), Matrix::<2>::new(0.5, 0.0, 0.0, 0.25));
/// assert_eq!(inverse_or_identity(&Matrix::<2>::zeros()), Matrix::<2>::identity());
/// ```
pub fn inverse_or_identity<const D: usize>(m: &Matrix<D>) -> Matrix<D> {
    let scale = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if !(scale.is_finite() && scale > 0.0) {
        return Matrix::<D>::identity();
    }
    // Gauss–Jordan elimination with partial pivoting on `[a | inv]`; `det` is the product of
    // the pivots (up to sign).
    let (mut a, mut inv) = (*m, Matrix::<D>::identity());
    let mut det = 1.0f64;
    for c in 0..D {
        let pivot = (c..D)
            .max_by(|&x, &y| a[(x, c)].abs().total_cmp(&a[(y, c)].abs()))
            .unwrap_or(c);
        if a[(pivot, c)] == 0.0 {
            return Matrix::<D>::identity();
        }
        a.swap_rows(c, pivot);
        inv.swap_rows(c, pivot);
        let d = a[(c, c)];
        det *= d;
        for k in 0..D {
            a[(c, k)] /= d;
            inv[(c, k)] /= d;
        }
        for r in (0..D).filter(|&r| r != c) {
            let f = a[(r, c)];
            for k in 0..D {
                a[(r, k)] -= f * a[(c, k)];
                inv[(r, k)] -= f * inv[(c, k)];
            }
        }
    }
    if det.abs() > 1e-6 * scale.powi(D as i32) && inv.iter().all(|v| v.is_finite()) {
        inv
    } else {
        Matrix::<D>::identity()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverts_a_full_matrix_and_refuses_a_rank_deficient_one() {
        let m = Matrix::<3>::new(4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0);
        let err = (inverse_or_identity(&m) * m - Matrix::<3>::identity())
            .abs()
            .max();
        assert!(err < 1e-14, "{err}");
        // A line of particles: the matrix has rank one.
        let line = Matrix::<2>::new(2.0, 0.0, 0.0, 1e-12);
        assert_eq!(inverse_or_identity(&line), Matrix::<2>::identity());
        let nan = Matrix::<2>::new(f64::NAN, 0.0, 0.0, 1.0);
        assert_eq!(inverse_or_identity(&nan), Matrix::<2>::identity());
    }
}
