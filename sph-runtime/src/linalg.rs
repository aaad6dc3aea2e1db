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
    // Refused where `m` is singular relative to its own scale.
    match determinant_and_inverse(m) {
        Some((det, inv))
            if det.abs() > 1e-6 * scale.powi(D as i32) && inv.iter().all(|v| v.is_finite()) =>
        {
            inv
        }
        _ => Matrix::<D>::identity(),
    }
}

/// `det m` and `m^-1` (`None` where nalgebra finds `m` singular), by nalgebra's closed forms
/// for 2 x 2 and 3 x 3 (its fixed-size types, which a generic `D` cannot name) and its LU
/// decomposition otherwise.
fn determinant_and_inverse<const D: usize>(m: &Matrix<D>) -> Option<(f64, Matrix<D>)> {
    let entries = m.iter().copied();
    let back = |inv: &[f64]| Matrix::<D>::from_iterator(inv.iter().copied());
    match D {
        2 => {
            let a = nalgebra::Matrix2::from_iterator(entries);
            Some((a.determinant(), back(a.try_inverse()?.as_slice())))
        }
        3 => {
            let a = nalgebra::Matrix3::from_iterator(entries);
            Some((a.determinant(), back(a.try_inverse()?.as_slice())))
        }
        _ => {
            let a = nalgebra::DMatrix::from_iterator(D, D, entries);
            Some((a.determinant(), back(a.try_inverse()?.as_slice())))
        }
    }
}

/// The smallest eigenvalue of the symmetric matrix `m` (its lower triangle is ignored), by
/// cyclic Jacobi rotations: exact to rounding for `D <= 3` within a few sweeps, and never NaN
/// for a finite `m` (the zero matrix gives 0).
///
/// ```
/// use sph_runtime::linalg::{min_symmetric_eigenvalue, Matrix};
/// let m = Matrix::<2>::new(2.0, 1.0, 1.0, 2.0); // eigenvalues 1 and 3
/// assert!((min_symmetric_eigenvalue(&m) - 1.0).abs() < 1e-12);
/// ```
pub fn min_symmetric_eigenvalue<const D: usize>(m: &Matrix<D>) -> f64 {
    if D == 1 {
        return m[(0, 0)];
    }
    if D == 2 {
        // Closed form: (a + d)/2 - sqrt(((a - d)/2)^2 + b^2).
        let (a, b, d) = (m[(0, 0)], m[(0, 1)], m[(1, 1)]);
        let half = 0.5 * (a - d);
        return 0.5 * (a + d) - half.hypot(b);
    }
    let mut a = *m;
    for r in 0..D {
        for c in 0..r {
            a[(r, c)] = a[(c, r)];
        }
    }
    for _sweep in 0..16 {
        let off: f64 = (0..D)
            .flat_map(|r| (r + 1..D).map(move |c| (r, c)))
            .map(|(r, c)| a[(r, c)] * a[(r, c)])
            .sum();
        let diag: f64 = (0..D).map(|k| a[(k, k)] * a[(k, k)]).sum();
        if off <= 1e-30 * diag.max(f64::MIN_POSITIVE) {
            break;
        }
        for p in 0..D {
            for q in p + 1..D {
                if a[(p, q)] == 0.0 {
                    continue;
                }
                // The rotation that zeroes a_pq (Golub & Van Loan, Algorithm 8.4.1).
                let theta = (a[(q, q)] - a[(p, p)]) / (2.0 * a[(p, q)]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..D {
                    let (akp, akq) = (a[(k, p)], a[(k, q)]);
                    a[(k, p)] = c * akp - s * akq;
                    a[(k, q)] = s * akp + c * akq;
                }
                for k in 0..D {
                    let (apk, aqk) = (a[(p, k)], a[(q, k)]);
                    a[(p, k)] = c * apk - s * aqk;
                    a[(q, k)] = s * apk + c * aqk;
                }
            }
        }
    }
    (0..D).map(|k| a[(k, k)]).fold(f64::INFINITY, f64::min)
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

    #[test]
    fn the_smallest_eigenvalue_agrees_with_nalgebras_decomposition() {
        let mut seed = 7u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..200 {
            let a = Matrix::<3>::from_fn(|_, _| next());
            let m = a + a.transpose();
            let exact = m.symmetric_eigenvalues().min();
            assert!((min_symmetric_eigenvalue(&m) - exact).abs() < 1e-12, "{m}");
            let b = Matrix::<2>::from_fn(|_, _| next());
            let m2 = b + b.transpose();
            let exact2 = m2.symmetric_eigenvalues().min();
            assert!(
                (min_symmetric_eigenvalue(&m2) - exact2).abs() < 1e-12,
                "{m2}"
            );
        }
        assert_eq!(min_symmetric_eigenvalue(&Matrix::<2>::zeros()), 0.0);
        assert_eq!(min_symmetric_eigenvalue(&Matrix::<1>::new(-3.0)), -3.0);
    }
}
