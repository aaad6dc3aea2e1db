//! Polynomials in one variable with `f64` coefficients, and the normal form of a kernel piece.
//!
//! A kernel's `w(q)` is lowered, piece by piece, into
//!
//! ```text
//! w(q) = P(x) exp(E(x)),        x = q   or   x = q^2 (an even kernel, no square root)
//! ```
//!
//! with `P`, `E` polynomials ([`Poly`], lowest power first). That form covers the kernels SPH
//! uses: Wendland's, the B-splines (piecewise polynomials), the Gaussian and its relatives
//! (a polynomial times `exp(-q^2)`); it is closed under the derivative, which gives the
//! gradient factor `F = -(1/r) dW/dr` exactly, and it evaluates by Horner's rule.

/// `c[0] + c[1] x + c[2] x^2 + ...`.
#[derive(Clone, Debug, PartialEq)]
pub struct Poly(pub Vec<f64>);

impl Poly {
    pub fn constant(c: f64) -> Poly {
        Poly(vec![c]).trimmed()
    }

    /// The variable itself, `x`.
    pub fn x() -> Poly {
        Poly(vec![0.0, 1.0])
    }

    /// Drops trailing zero coefficients (the zero polynomial has none).
    pub fn trimmed(mut self) -> Poly {
        while self.0.last() == Some(&0.0) {
            self.0.pop();
        }
        self
    }

    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// `Some(c)` for a constant polynomial.
    pub fn as_constant(&self) -> Option<f64> {
        match self.0.len() {
            0 => Some(0.0),
            1 => Some(self.0[0]),
            _ => None,
        }
    }

    pub fn coefficient(&self, k: usize) -> f64 {
        self.0.get(k).copied().unwrap_or(0.0)
    }

    pub fn add(&self, other: &Poly) -> Poly {
        let n = self.0.len().max(other.0.len());
        Poly(
            (0..n)
                .map(|k| self.coefficient(k) + other.coefficient(k))
                .collect(),
        )
        .trimmed()
    }

    pub fn scale(&self, s: f64) -> Poly {
        Poly(self.0.iter().map(|c| c * s).collect()).trimmed()
    }

    pub fn mul(&self, other: &Poly) -> Poly {
        if self.is_zero() || other.is_zero() {
            return Poly(Vec::new());
        }
        let mut c = vec![0.0; self.0.len() + other.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in other.0.iter().enumerate() {
                c[i + j] += a * b;
            }
        }
        Poly(c).trimmed()
    }

    pub fn pow(&self, n: u32) -> Poly {
        (0..n).fold(Poly::constant(1.0), |acc, _| acc.mul(self))
    }

    /// `dP/dx`.
    pub fn derivative(&self) -> Poly {
        Poly(
            self.0
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| k as f64 * c)
                .collect(),
        )
        .trimmed()
    }

    /// `P(x^2)`: the polynomial in `q` of a polynomial in `x = q^2`.
    pub fn of_square(&self) -> Poly {
        let mut c = vec![0.0; 2 * self.0.len()];
        for (k, a) in self.0.iter().enumerate() {
            c[2 * k] = *a;
        }
        Poly(c).trimmed()
    }

    /// `Some(Q)` with `Q(q^2) = P(q)` when `P` has only even powers.
    pub fn in_square(&self) -> Option<Poly> {
        if self.0.iter().skip(1).step_by(2).any(|c| *c != 0.0) {
            return None;
        }
        Some(Poly(self.0.iter().step_by(2).copied().collect()).trimmed())
    }

    /// `P(x) / x`, dropping the constant term (which the caller has checked is negligible).
    pub fn over_x(&self) -> Poly {
        Poly(self.0.iter().skip(1).copied().collect()).trimmed()
    }

    /// Horner's rule, highest power first (the order the runtime evaluates in).
    pub fn eval(&self, x: f64) -> f64 {
        self.0.iter().rev().fold(0.0, |acc, c| acc * x + c)
    }

    /// `(m, R)` with `P(x) = (c - x)^m R(x)`: the multiplicity of the root `c` (a remainder
    /// below `1e-12` of `P`'s scale at `c` counts as zero) and the quotient. Kernels vanish
    /// at their support to a high order, and evaluating `(c - x)^m R(x)` is both cheaper and
    /// more accurate there than the expanded polynomial.
    pub fn factor_root(&self, c: f64) -> (u32, Poly) {
        let mut m = 0;
        let mut p = self.clone();
        while p.0.len() > 1 {
            let scale: f64 =
                p.0.iter()
                    .enumerate()
                    .map(|(k, a)| a.abs() * c.abs().powi(k as i32))
                    .sum();
            // synthetic division by (x - c), highest power first
            let n = p.0.len();
            let mut q = vec![0.0; n - 1];
            let mut acc = 0.0;
            for k in (1..n).rev() {
                acc = acc * c + p.0[k];
                q[k - 1] = acc;
            }
            let remainder = acc * c + p.0[0];
            if remainder.abs() > 1e-12 * scale {
                break;
            }
            // (x - c) Q = (c - x) (-Q)
            p = Poly(q.into_iter().map(|v| -v).collect()).trimmed();
            m += 1;
        }
        (m, p)
    }

    /// The largest coefficient's magnitude (a scale for "negligible").
    pub fn magnitude(&self) -> f64 {
        self.0.iter().fold(0.0, |m, c| m.max(c.abs()))
    }
}

/// `(root - x)^power rest(x)`: a polynomial with a root factored out (see
/// [`Poly::factored`]); what the compiler emits and the runtime's `Factored` holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Factored {
    pub root: f64,
    pub power: u32,
    pub rest: Poly,
}

impl Poly {
    /// [`Poly::factor_root`] as a [`Factored`].
    pub fn factored(&self, root: f64) -> Factored {
        let (power, rest) = self.factor_root(root);
        Factored { root, power, rest }
    }
}

/// `P(x) exp(E(x))`; `E` is the zero polynomial for a piece without an exponential.
#[derive(Clone, Debug, PartialEq)]
pub struct Form {
    pub p: Poly,
    pub e: Poly,
}

impl Form {
    pub fn polynomial(p: Poly) -> Form {
        Form {
            p,
            e: Poly(Vec::new()),
        }
    }

    /// `d/dx [P exp(E)] = (P' + P E') exp(E)`.
    pub fn derivative(&self) -> Form {
        Form {
            p: self.p.derivative().add(&self.p.mul(&self.e.derivative())),
            e: self.e.clone(),
        }
    }

    pub fn eval(&self, x: f64) -> f64 {
        self.p.eval(x) * self.exp_factor(x)
    }

    /// `exp(E(x))`, exactly 1 without an exponential.
    pub fn exp_factor(&self, x: f64) -> f64 {
        if self.e.is_zero() {
            1.0
        } else {
            self.e.eval(x).exp()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wendland_c2_expands_to_its_known_coefficients() {
        // (1 - q/2)^4 (2q + 1) = 1 - 5/2 q^2 + 5/2 q^3 - 15/16 q^4 + 1/8 q^5
        let t = Poly::constant(1.0).add(&Poly::x().scale(-0.5));
        let w = t.pow(4).mul(&Poly(vec![1.0, 2.0]));
        assert_eq!(w, Poly(vec![1.0, 0.0, -2.5, 2.5, -15.0 / 16.0, 0.125]));
        // -w'/q = 5 (1 - q/2)^3
        let f = w.derivative().scale(-1.0);
        assert_eq!(f.coefficient(0), 0.0);
        assert_eq!(f.over_x(), t.pow(3).scale(5.0));
    }

    #[test]
    fn roots_at_the_support_factor_out() {
        // (1 - q/2)^4 (2q + 1) = (2 - q)^4 (2q + 1) / 16
        let t = Poly(vec![1.0, -0.5]);
        let w = t.pow(4).mul(&Poly(vec![1.0, 2.0]));
        let (m, r) = w.factor_root(2.0);
        assert_eq!(m, 4);
        assert_eq!(r, Poly(vec![1.0 / 16.0, 2.0 / 16.0]));
        // no root: untouched
        let (m, r) = Poly(vec![1.0, 1.0]).factor_root(2.0);
        assert_eq!((m, r), (0, Poly(vec![1.0, 1.0])));
    }

    #[test]
    fn the_derivative_of_a_gaussian_keeps_its_exponential() {
        // d/ds exp(-s) = -exp(-s)
        let g = Form {
            p: Poly::constant(1.0),
            e: Poly(vec![0.0, -1.0]),
        };
        let d = g.derivative();
        assert_eq!(d.p, Poly::constant(-1.0));
        assert_eq!(d.e, g.e);
        assert!((d.eval(0.7) + (-0.7f64).exp()).abs() < 1e-16);
    }

    #[test]
    fn squares_round_trip_and_odd_powers_refuse() {
        let p = Poly(vec![1.0, 0.0, -3.0, 0.0, 2.0]);
        let s = p.in_square().unwrap();
        assert_eq!(s, Poly(vec![1.0, -3.0, 2.0]));
        assert_eq!(s.of_square(), p);
        assert!(Poly(vec![1.0, 1.0]).in_square().is_none());
        assert_eq!(Poly(Vec::new()).in_square(), Some(Poly(Vec::new())));
    }

    #[test]
    fn horner_matches_the_sum_of_powers() {
        let p = Poly(vec![0.5, -1.0, 0.25, 3.0]);
        let x: f64 = 1.3;
        let direct = 0.5 - x + 0.25 * x * x + 3.0 * x.powi(3);
        assert!((p.eval(x) - direct).abs() < 1e-14);
    }
}
