//! Smoothing kernels `W(r, h)` and their gradients, evaluated from one descriptor per kernel.
//!
//! Every kernel here is radial, `W(x_i - x_j) = W(r)`, `r = |x_i - x_j|`. Its gradient with
//! respect to `x_i` is written through the non-negative scalar
//!
//! ```text
//! F(r) = -(1/r) dW/dr,        gradW_ij = grad_i W(x_i - x_j) = F(r) * dx_ij,   dx_ij = x_j - x_i
//! ```
//!
//! which is the paper's `gradW_size` for the Gaussian. A kernel is described by a
//! [`KernelDef`]: `W = sigma_d / h^d w(q)`, `q = r / h`, with `w` piecewise a polynomial
//! times the exponential of a polynomial, in `q` or (for an even kernel) in `q^2`, and the
//! matching pieces of `F h^(d+2) / sigma_d = -w'(q)/q`. The descriptors are written by the
//! compiler from kernel items (`sph_kernel!`, or `kernel name { ... }` in a scheme block),
//! which derive `F` symbolically and check `int W dV = 1`; the library's are in the `sph`
//! crate's `kernels` module. `F` is finite at `r = 0` for every kernel (the compiler divides
//! by `q` on the coefficients), so coincident particles give a zero gradient, not NaN.
//!
//! Each descriptor carries the compiler's evaluation function ([`KernelDef::eval`]: the
//! pieces' polynomials unrolled by Horner's rule with their coefficients as literals), which
//! [`Kernel`] calls at a smoothing length, and the same code looped over a row of `r^2`
//! values ([`KernelDef::eval_row`], for the runtime's passes that evaluate a row at a time);
//! a scheme block emits the same code inline for its own kernel. [`evaluate_pieces`] interprets the descriptor's data instead, for tests that
//! the two agree to the last bit. A new kernel needs no runtime code.

/// A radial smoothing kernel with compact (or truncated) support.
pub trait SmoothingKernel: Send + Sync {
    /// Smoothing length `h`.
    fn h(&self) -> f64;
    /// Radius beyond which the kernel is zero.
    fn support(&self) -> f64;
    /// `W(r)` and `F(r) = -(1/r) dW/dr` from `r^2`; both are zero for `r >= support`.
    fn w_f(&self, r2: f64) -> (f64, f64);
    /// `W(r)` from `r^2`.
    fn w(&self, r2: f64) -> f64 {
        self.w_f(r2).0
    }
}

/// `(root - x)^power (c[0] + c[1] x + ...)`: a piece's polynomial with the kernel's root at
/// its support factored out (`power` 0 where there is none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Factored {
    pub root: f64,
    pub power: u32,
    pub c: &'static [f64],
}

impl Factored {
    /// The value at `x`: the power by [`pow_chain`], the rest by Horner's rule.
    #[inline(always)]
    pub fn eval(&self, x: f64) -> f64 {
        let r = horner(self.c, x);
        if self.power == 0 {
            r
        } else {
            pow_chain(self.root - x, self.power) * r
        }
    }
}

/// `t^m` by left-to-right binary exponentiation (`t^6 = ((t^2) t)^2`): the multiplication
/// order the compiled evaluations use, so the two agree to the last bit.
#[inline(always)]
pub fn pow_chain(t: f64, m: u32) -> f64 {
    if m == 0 {
        return 1.0;
    }
    let mut acc = t;
    for bit in (0..(31 - m.leading_zeros())).rev() {
        acc *= acc;
        if (m >> bit) & 1 == 1 {
            acc *= t;
        }
    }
    acc
}

/// One piece of a kernel, for `x` below [`Piece::end`] (and above the previous piece's end),
/// where `x = q` or, for an even kernel, `x = q^2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// The end of the piece in `x`; infinite for the last (the support ends it).
    pub end: f64,
    /// `w = w(x) exp(exp[0] + exp[1] x + ...)`.
    pub w: Factored,
    /// The exponent's polynomial; empty for a piece without an exponential.
    pub exp: &'static [f64],
    /// `F h^(d+2) / sigma_d = f(x) exp(...)`, divided by `q` when `f_over_q` (only on pieces
    /// that do not hold `q = 0`).
    pub f: Factored,
    pub f_over_q: bool,
}

/// The numbers a kernel's evaluation needs at a smoothing length `h` in `d` dimensions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scales {
    pub inv_h: f64,
    pub inv_h2: f64,
    /// `(support h)^2`.
    pub support2: f64,
    /// `sigma_d / h^d` and `sigma_d / h^(d+2)`.
    pub w_scale: f64,
    pub f_scale: f64,
}

/// `(W, F)` from the scales and `r^2`: a kernel's compiled evaluation.
pub type Eval = fn(&Scales, f64) -> (f64, f64);

/// `w[k], f[k] = W, F` of `r2[k]` for every `k` of a row: the same evaluation as [`Eval`]
/// looped over a row's neighbours, so a runtime pair pass makes one indirect call per row
/// rather than one per pair (a call per pair spills the registers the pass holds its sums in;
/// see [`crate::pair_pass::for_each_row_with_kernel`] for where that pays). The three slices
/// have one length.
pub type EvalRow = fn(&Scales, &[f64], &mut [f64], &mut [f64]);

/// A kernel, as the compiler writes it from a kernel item.
#[derive(Debug)]
pub struct KernelDef {
    /// The name scenes and blocks use (`wendland_c2`).
    pub name: &'static str,
    /// One line on what it is and where it comes from.
    pub summary: &'static str,
    /// The support in units of `h`; for a kernel with a support parameter, its default.
    pub support: f64,
    /// The parameter that sets the support (the Gaussian's `cutoff`), if any.
    pub support_param: Option<&'static str>,
    /// The support cuts a kernel that does not vanish there (normalised over all space).
    pub truncated: bool,
    /// `sigma_d` for `d` = 1, 2, 3; 0 where the kernel is not defined.
    pub sigma: [f64; 3],
    /// The pieces are polynomials in `q^2`: no square root is taken.
    pub even: bool,
    pub pieces: &'static [Piece],
    /// Flops of one evaluation reading `W`, `F`, both (a comparison, `sqrt` and `exp` count
    /// one each), for the cost estimate of `sph plan`.
    pub flops: [u32; 3],
    /// The kernel item as written.
    pub source: &'static str,
    /// The compiled evaluation of [`KernelDef::pieces`].
    pub eval: Eval,
    /// [`KernelDef::eval`] over a row of `r^2` values, bit for bit the same.
    pub eval_row: EvalRow,
}

impl PartialEq for KernelDef {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self, other)
    }
}

/// A kernel and its support: what a scene or scheme asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KernelChoice {
    pub def: &'static KernelDef,
    /// In units of `h`.
    pub support: f64,
}

impl KernelChoice {
    /// `def` at its own support.
    pub const fn of(def: &'static KernelDef) -> Self {
        KernelChoice {
            def,
            support: def.support,
        }
    }

    /// `def` with its support parameter set to `support` (in units of `h`).
    pub fn with_support(def: &'static KernelDef, support: f64) -> Result<Self, crate::Error> {
        if def.support_param.is_none() {
            return Err(crate::Error::FixedSupport {
                kernel: def.name,
                support: def.support,
            });
        }
        if !(support.is_finite() && support > 0.0) {
            return Err(crate::Error::BadSupport {
                kernel: def.name,
                support,
            });
        }
        Ok(KernelChoice { def, support })
    }

    /// The name with its parameter, as a block writes it: `gaussian(3)`, `wendland_c2`.
    pub fn label(&self) -> String {
        match self.def.support_param {
            Some(_) => format!("{}({})", self.def.name, self.support),
            None => self.def.name.to_string(),
        }
    }

    /// Flops of one evaluation reading `W`, `F` or both.
    pub fn flops(&self, w: bool, f: bool) -> u32 {
        match (w, f) {
            (false, false) => 0,
            (true, false) => self.def.flops[0],
            (false, true) => self.def.flops[1],
            (true, true) => self.def.flops[2],
        }
    }
}

/// A kernel at a smoothing length, in a dimension.
#[derive(Clone, Copy, Debug)]
pub struct Kernel {
    def: &'static KernelDef,
    h: f64,
    support: f64,
    scales: Scales,
}

impl PartialEq for Kernel {
    fn eq(&self, other: &Self) -> bool {
        self.def == other.def && self.h == other.h && self.support == other.support
    }
}

impl Kernel {
    /// The kernel `choice` with smoothing length `h` in `dim` dimensions.
    ///
    /// # Panics
    /// For `h <= 0` and for a dimension the kernel has no normalisation for (scenes check
    /// both before they build one).
    pub fn new(choice: KernelChoice, h: f64, dim: usize) -> Self {
        let def = choice.def;
        assert!(
            h > 0.0 && h.is_finite(),
            "smoothing length must be positive"
        );
        let sigma = match dim {
            1..=3 => def.sigma[dim - 1],
            _ => 0.0,
        };
        assert!(
            sigma > 0.0,
            "the kernel `{}` is not normalised for {dim} dimensions",
            def.name
        );
        let support = choice.support * h;
        let hd = h.powi(dim as i32);
        Kernel {
            def,
            h,
            support,
            scales: Scales {
                inv_h: 1.0 / h,
                inv_h2: 1.0 / (h * h),
                support2: support * support,
                w_scale: sigma / hd,
                f_scale: sigma / (hd * h * h),
            },
        }
    }

    /// The numbers the evaluation reads.
    #[inline(always)]
    pub fn scales(&self) -> &Scales {
        &self.scales
    }

    /// `w[k], f[k] = W, F` of `r2[k]` for every `k`: [`SmoothingKernel::w_f`] over a row of
    /// neighbours in one call, bit for bit the same values.
    ///
    /// # Panics
    /// When the three slices differ in length.
    #[inline]
    pub fn w_f_row(&self, r2: &[f64], w: &mut [f64], f: &mut [f64]) {
        assert!(
            w.len() == r2.len() && f.len() == r2.len(),
            "a row's r^2, W and F have one length"
        );
        (self.def.eval_row)(&self.scales, r2, w, f)
    }

    /// True when this is the kernel `def` (at any smoothing length).
    #[inline(always)]
    pub fn is(&self, def: &'static KernelDef) -> bool {
        std::ptr::eq(self.def, def)
    }

    /// The descriptor.
    pub fn def(&self) -> &'static KernelDef {
        self.def
    }

    /// What this kernel was built from.
    pub fn choice(&self) -> KernelChoice {
        KernelChoice {
            def: self.def,
            support: self.support * self.scales.inv_h,
        }
    }
}

/// `c[0] + c[1] x + ...` by Horner's rule, highest power first (the compiled evaluations
/// use the same order, so the two agree to the last bit).
#[inline(always)]
fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, c| acc * x + c)
}

/// `(W, F)` of `def` interpreted from its pieces' coefficients: what its compiled
/// [`KernelDef::eval`] computes, slower (a reference for tests).
pub fn evaluate_pieces(def: &KernelDef, s: &Scales, r2: f64) -> (f64, f64) {
    if r2 >= s.support2 {
        return (0.0, 0.0);
    }
    let x = if def.even {
        r2 * s.inv_h2
    } else {
        r2.sqrt() * s.inv_h
    };
    let piece = def
        .pieces
        .iter()
        .find(|p| x < p.end)
        .unwrap_or(&def.pieces[def.pieces.len() - 1]);
    let e = if piece.exp.is_empty() {
        1.0
    } else {
        horner(piece.exp, x).exp()
    };
    let w = piece.w.eval(x) * e;
    let mut f = piece.f.eval(x) * e;
    if piece.f_over_q {
        f /= x;
    }
    (s.w_scale * w, s.f_scale * f)
}

impl SmoothingKernel for Kernel {
    #[inline(always)]
    fn h(&self) -> f64 {
        self.h
    }
    #[inline(always)]
    fn support(&self) -> f64 {
        self.support
    }
    #[inline(always)]
    fn w_f(&self, r2: f64) -> (f64, f64) {
        (self.def.eval)(&self.scales, r2)
    }
}

/// A Wendland C2 descriptor written out by hand, for this crate's own tests (the library's,
/// compiled from its kernel item, lives in the `sph` crate).
#[cfg(test)]
pub(crate) mod test_kernel {
    use super::{Factored, KernelChoice, KernelDef, Piece};
    use std::f64::consts::PI;

    pub static WENDLAND_C2: KernelDef = KernelDef {
        name: "wendland_c2",
        summary: "test copy",
        support: 2.0,
        support_param: None,
        truncated: false,
        sigma: [0.0, 7.0 / (4.0 * PI), 21.0 / (16.0 * PI)],
        even: false,
        pieces: &[Piece {
            end: f64::INFINITY,
            // (1 - q/2)^4 (2q + 1) = (2 - q)^4 (2q + 1)/16 and 5 (1 - q/2)^3 = (2 - q)^3 5/8
            w: Factored {
                root: 2.0,
                power: 4,
                c: &[0.0625, 0.125],
            },
            exp: &[],
            f: Factored {
                root: 2.0,
                power: 3,
                c: &[0.625],
            },
            f_over_q: false,
        }],
        flops: [16, 12, 20],
        source: "",
        eval: |s, r2| super::evaluate_pieces(&WENDLAND_C2, s, r2),
        eval_row: |s, r2, w, f| {
            for ((r2, w), f) in r2.iter().zip(w).zip(f) {
                (*w, *f) = super::evaluate_pieces(&WENDLAND_C2, s, *r2);
            }
        },
    };

    pub fn wendland_c2() -> KernelChoice {
        KernelChoice::of(&WENDLAND_C2)
    }

    #[test]
    fn the_descriptor_evaluates_the_closed_form() {
        let h = 0.37;
        let k = super::Kernel::new(wendland_c2(), h, 2);
        let sigma = 7.0 / (4.0 * PI * h * h);
        for i in 0..=100 {
            let q = 2.0 * i as f64 / 100.0;
            let t = 1.0 - 0.5 * q;
            let (w, f) = super::SmoothingKernel::w_f(&k, (q * h).powi(2));
            let (w0, f0) = if q < 2.0 {
                (
                    sigma * t.powi(4) * (2.0 * q + 1.0),
                    5.0 * sigma * t.powi(3) / (h * h),
                )
            } else {
                (0.0, 0.0)
            };
            assert!((w - w0).abs() < 1e-14 * sigma, "W at q = {q}");
            assert!(
                (f - f0).abs() < 1e-14 * 5.0 * sigma / (h * h),
                "F at q = {q}"
            );
        }
    }
}
