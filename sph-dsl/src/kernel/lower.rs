//! A kernel item lowered into pieces of normal form, its gradient derived and its
//! normalisation, continuity and flat top checked (the maths is in [`super`]).

use super::poly::{Factored, Form, Poly};
use super::{KernelItem, SupportExpr};
use crate::diagnostics::Diagnostics;
use crate::syntax::{BinOp, Expr, SpanRange};
use std::f64::consts::PI;

/// One piece, `start <= q < end`: `w = P(x) exp(E(x))`, `F h^(d+2) / sigma_d = G(x) exp(E(x))`
/// (divided by `q` when `f_over_q`), with `x = q` or `x = q^2` ([`Lowered::even`]).
#[derive(Clone, Debug)]
pub struct Piece {
    /// Where the piece ends, in `x` (so `q^2` for an even kernel); infinite for the last.
    pub end: f64,
    pub w: Form,
    pub f: Poly,
    pub f_over_q: bool,
    /// `P` and `G` as `(c - x)^m R(x)` with `c` the support (`m = 0` for an even kernel, or
    /// where the support is no root): what is emitted.
    pub w_factored: Factored,
    pub f_factored: Factored,
}

/// A kernel ready to emit.
#[derive(Clone, Debug)]
pub struct Lowered {
    pub name: String,
    /// The support in units of `h` (the parameter's default for a parameterised support).
    pub support: f64,
    pub support_param: Option<String>,
    pub truncated: bool,
    /// `sigma_d`, 0 where the item gives none.
    pub sigma: [f64; 3],
    pub even: bool,
    pub pieces: Vec<Piece>,
    /// `int W dV` per dimension (0 where no sigma), as checked.
    pub integrals: [f64; 3],
}

impl Lowered {
    /// `w(q)` (no normalisation).
    pub fn w(&self, q: f64) -> f64 {
        let x = if self.even { q * q } else { q };
        self.piece(x).w.eval(x)
    }

    /// `F h^(d+2) / sigma_d = -w'(q) / q`.
    pub fn f(&self, q: f64) -> f64 {
        let x = if self.even { q * q } else { q };
        let p = self.piece(x);
        let v = p.f.eval(x) * p.w.exp_factor(x);
        if p.f_over_q {
            v / q
        } else {
            v
        }
    }

    fn piece(&self, x: f64) -> &Piece {
        self.pieces
            .iter()
            .find(|p| x < p.end)
            .unwrap_or_else(|| self.pieces.last().unwrap())
    }
}

/// How closely `int W dV` must equal 1.
pub const NORMALISATION_TOLERANCE: f64 = 1e-6;

/// Lowers and checks `item`; every problem is an error in `diag` on its tokens.
pub fn lower(item: &KernelItem, diag: &mut Diagnostics) -> Option<Lowered> {
    let before = diag.messages().len();
    let name = item.name.to_string();
    let support = match &item.support {
        None => {
            diag.error(
                item.name.span(),
                format!("kernel `{name}` has no `support: ...;` (its radius in units of h)"),
            );
            None
        }
        Some(SupportExpr::Number(v, span)) => {
            if *v > 0.0 && v.is_finite() {
                Some((*v, None))
            } else {
                diag.error(*span, "the support is a positive multiple of h");
                None
            }
        }
        Some(SupportExpr::Param(p)) => match &item.param {
            Some((name, default)) if name == p => Some((*default, Some(p.to_string()))),
            _ => {
                diag.error(
                    p.span(),
                    format!(
                        "unknown name `{p}`: the support is a number or the kernel's parameter, \
                         as in `kernel gaussian(cutoff = 3) {{ support: cutoff; ... }}`"
                    ),
                );
                None
            }
        },
    };
    if let (Some((p, _)), Some((_, None))) = (&item.param, &support) {
        diag.error(
            p.span(),
            format!("the parameter `{p}` is not used: only `support:` may name it"),
        );
    }
    let mut sigma = [0.0; 3];
    for (d, s) in item.sigma.iter().enumerate() {
        if let Some((key, e)) = s {
            match constant(e, diag) {
                Some(v) if v > 0.0 && v.is_finite() => sigma[d] = v,
                Some(v) => diag.error(key.span(), format!("`{key}` is {v}; it must be positive")),
                None => {}
            }
        }
    }
    if item.sigma.iter().all(Option::is_none) {
        diag.error(
            item.name.span(),
            format!("kernel `{name}` has no normalisation: give `sigma_2: ...;` (and `sigma_1`, `sigma_3` for the dimensions it is used in)"),
        );
    }
    let Some((w_key, w_expr)) = &item.w else {
        diag.error(
            item.name.span(),
            format!("kernel `{name}` has no `w(q) = ...;`"),
        );
        return None;
    };
    let written = pieces(w_expr, diag)?;
    let (support, support_param) = support?;
    if diag.messages().len() > before {
        return None;
    }
    // In q^2 when every piece is even in q.
    let even = written
        .iter()
        .all(|(_, f, _)| f.p.in_square().is_some() && f.e.in_square().is_some());
    let mut out = Vec::new();
    let mut start = 0.0;
    for (i, (end, form, span)) in written.iter().enumerate() {
        let last = i + 1 == written.len();
        if last && end.is_finite() && (end - support).abs() > 1e-12 * support {
            diag.error_range(
                span.first,
                span.last,
                format!("the last piece ends at q = {end}, but the support is {support}: they must agree"),
            );
            return None;
        }
        let end = if end.is_infinite() { &support } else { end };
        if *end <= start || *end > support {
            diag.error_range(
                span.first,
                span.last,
                format!("pieces end in increasing order between 0 and the support ({support}); this one ends at {end}"),
            );
            return None;
        }
        let end_x = if last {
            f64::INFINITY
        } else if even {
            end * end
        } else {
            *end
        };
        let (w, f, f_over_q) = if even {
            let w = Form {
                p: form.p.in_square().unwrap(),
                e: form.e.in_square().unwrap(),
            };
            // F h^(d+2)/sigma = -w'(q)/q = -2 dw/ds
            let f = w.derivative().p.scale(-2.0);
            (w, f, false)
        } else {
            let d = form.derivative();
            let g = d.p.scale(-1.0);
            if start == 0.0 {
                if g.coefficient(0).abs() > 1e-12 * g.magnitude().max(1e-300) {
                    diag.error_range(
                        w_expr.range().first,
                        w_expr.range().last,
                        format!(
                            "w'(0) = {}, not 0: the gradient F = -(1/r) dW/dr would be infinite at r = 0; a kernel needs a flat top",
                            -g.coefficient(0)
                        ),
                    );
                    return None;
                }
                (form.clone(), g.over_x(), false)
            } else {
                (form.clone(), g, true)
            }
        };
        // An even kernel (in q^2) has no root at the support in its variable to factor out.
        let factor = |p: &Poly| {
            if even {
                Factored {
                    root: support,
                    power: 0,
                    rest: p.clone(),
                }
            } else {
                p.factored(support)
            }
        };
        let (w_factored, f_factored) = (factor(&w.p), factor(&f));
        out.push(Piece {
            end: end_x,
            w,
            f,
            f_over_q,
            w_factored,
            f_factored,
        });
        start = *end;
    }
    let mut k = Lowered {
        name,
        support,
        support_param,
        truncated: item.truncated,
        sigma,
        even,
        pieces: out,
        integrals: [0.0; 3],
    };
    // Continuity across pieces, and at the support.
    let w_scale = k.w(0.0).abs().max(1e-300);
    let f_scale = k.f(0.0).abs().max(w_scale);
    for (i, (end, _, span)) in written.iter().enumerate() {
        let at_support = i + 1 == written.len();
        if at_support {
            break;
        }
        let below = end * (1.0 - 1e-12);
        let above = end * (1.0 + 1e-12);
        let jump_w = (k.w(below) - k.w(above)).abs();
        let jump_f = (k.f(below) - k.f(above)).abs();
        if jump_w > 1e-9 * w_scale {
            diag.error_range(
                span.first,
                span.last,
                format!("w jumps by {jump_w:.3e} at q = {end}: a kernel is continuous"),
            );
        } else if jump_f > 1e-7 * f_scale {
            diag.error_range(span.first, span.last, format!("the gradient jumps by {jump_f:.3e} (F h^(d+2) / sigma) at q = {end}: w' must be continuous"));
        }
    }
    let at_support = k.w(support * (1.0 - 1e-12));
    if !k.truncated && at_support.abs() > 1e-9 * w_scale {
        diag.error(
            w_key.span(),
            format!("w({support}) = {at_support:.6}, not 0: a compact kernel vanishes at its support (or say `truncated;`)"),
        );
    }
    if k.truncated {
        let last = &k.pieces.last().unwrap().w.e;
        if last.0.last().is_none_or(|c| *c >= 0.0) {
            diag.error(
                w_key.span(),
                "a `truncated` kernel is normalised over the whole space, so its last piece must decay (the exponential of a polynomial with a negative leading coefficient)",
            );
            return None;
        }
    }
    // Normalisation in each dimension given.
    let upper = if k.truncated {
        support.max(k.decay_radius())
    } else {
        support
    };
    for d in 0..3 {
        let Some((key, _)) = &item.sigma[d] else {
            continue;
        };
        if k.sigma[d] == 0.0 {
            continue;
        }
        let moment = k.moment(d + 1, upper);
        let integral = k.sigma[d] * moment;
        k.integrals[d] = integral;
        if (integral - 1.0).abs() > NORMALISATION_TOLERANCE {
            diag.error(
                key.span(),
                format!(
                    "int W dV = {integral:.9} in {}D, not 1 (to {NORMALISATION_TOLERANCE:e}): for this w(q), {key} = {:.15}",
                    d + 1,
                    1.0 / moment
                ),
            );
        }
    }
    if diag.messages().len() > before {
        return None;
    }
    Some(k)
}

impl Lowered {
    /// Where the last piece's exponential has fallen below `1e-40` of its value at the
    /// support, bounding the integral of a truncated kernel.
    fn decay_radius(&self) -> f64 {
        let mut q = self.support.max(1.0);
        let at = |q: f64| self.w(q).abs() * q.powi(3);
        let reference = at(self.support.max(1e-3)).max(self.w(0.0).abs());
        while q < 1e3 && at(q) > 1e-40 * reference {
            q *= 1.25;
        }
        q
    }

    /// `S_d int_0^upper w(q) q^(d-1) dq` with `S_1 = 2`, `S_2 = 2 pi`, `S_3 = 4 pi`:
    /// composite Simpson's rule on every piece, each split into 4000 intervals.
    pub fn moment(&self, d: usize, upper: f64) -> f64 {
        let surface = [2.0, 2.0 * PI, 4.0 * PI][d - 1];
        let mut bounds = vec![0.0];
        for p in &self.pieces {
            let end_q = if self.even { p.end.sqrt() } else { p.end };
            bounds.push(end_q.min(upper));
        }
        let mut total = 0.0;
        for pair in bounds.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            if b <= a {
                continue;
            }
            let n = 4000;
            let step = (b - a) / n as f64;
            // Evaluated just inside the piece, so a jump at its ends does not leak in.
            let g = |q: f64| {
                let q = q.clamp(a + 1e-13 * (b - a), b - 1e-13 * (b - a));
                self.w(q) * q.powi(d as i32 - 1)
            };
            let mut s = g(a) + g(b);
            for i in 1..n {
                s += g(a + i as f64 * step) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            total += s * step / 3.0;
        }
        surface * total
    }
}

/// `select(q < c, piece, rest)` chains into `(end, form, span of the condition)`; the final
/// `rest` runs to the support (its end is infinite), and a final `0` is dropped.
fn pieces(e: &Expr, diag: &mut Diagnostics) -> Option<Vec<(f64, Form, SpanRange)>> {
    // Every piece is lowered, so that each one's errors are reported.
    let mut out = Vec::new();
    let mut ok = true;
    let mut rest = e;
    while let Expr::Call(f, args, _) = rest {
        if !(f == "select" && args.len() == 3) {
            break;
        }
        let end = match &args[0] {
            Expr::Bin(BinOp::Lt | BinOp::Le, a, b, _) if matches!(&**a, Expr::Name(q) if q == "q") => {
                constant(b, diag)
            }
            other => {
                let r = other.range();
                diag.error_range(
                    r.first,
                    r.last,
                    "a kernel's pieces are chosen by `q < number`, as in `select(q < 1, inner, outer)`",
                );
                None
            }
        };
        match (end, form(&args[1], diag)) {
            (Some(end), Some(f)) => out.push((end, f, args[0].range())),
            _ => ok = false,
        }
        rest = &args[2];
    }
    let last = form(rest, diag);
    let last = last.filter(|_| ok)?;
    if !last.p.is_zero() || out.is_empty() {
        out.push((f64::INFINITY, last, rest.range()));
    }
    Some(out)
}

/// The value of an expression of numbers, `pi`, `+ - * /`, `sqrt`, `pow`, `exp`, `ln`.
pub fn constant(e: &Expr, diag: &mut Diagnostics) -> Option<f64> {
    let f = form(e, diag)?;
    match (f.p.as_constant(), f.e.as_constant()) {
        (Some(p), Some(c)) => Some(p * c.exp()),
        _ => {
            let r = e.range();
            diag.error_range(
                r.first,
                r.last,
                "expected a constant, not an expression of q",
            );
            None
        }
    }
}

/// The normal form of an expression of `q` (no `select`).
fn form(e: &Expr, diag: &mut Diagnostics) -> Option<Form> {
    let err = |diag: &mut Diagnostics, r: SpanRange, m: String| {
        diag.error_range(r.first, r.last, m);
        None
    };
    Some(match e {
        Expr::Num(v, _) => Form::polynomial(Poly::constant(*v)),
        Expr::Name(n) if n == "q" => Form::polynomial(Poly::x()),
        Expr::Name(n) if n == "pi" => Form::polynomial(Poly::constant(PI)),
        Expr::Name(n) => {
            return err(
                diag,
                e.range(),
                format!("unknown name `{n}` in a kernel: `w(q)` reads `q`, numbers and `pi`"),
            )
        }
        Expr::Neg(a, _) => {
            let a = form(a, diag)?;
            Form {
                p: a.p.scale(-1.0),
                e: a.e,
            }
        }
        Expr::Bin(op, a, b, r) => {
            let (fa, fb) = (form(a, diag), form(b, diag));
            let (fa, fb) = (fa?, fb?);
            match op {
                BinOp::Add | BinOp::Sub => {
                    let sign = if *op == BinOp::Add { 1.0 } else { -1.0 };
                    if fa.p.is_zero() {
                        Form {
                            p: fb.p.scale(sign),
                            e: fb.e,
                        }
                    } else if fb.p.is_zero() || fa.e == fb.e {
                        Form {
                            p: fa.p.add(&fb.p.scale(sign)),
                            e: fa.e,
                        }
                    } else {
                        return err(
                            diag,
                            *r,
                            "a kernel piece is a polynomial times one exponential; this adds two different exponentials".into(),
                        );
                    }
                }
                BinOp::Mul => Form {
                    p: fa.p.mul(&fb.p),
                    e: fa.e.add(&fb.e),
                },
                BinOp::Div => match (fb.p.as_constant(), fb.e.as_constant()) {
                    (Some(c), Some(ec)) if c != 0.0 => Form {
                        p: fa.p.scale(1.0 / (c * ec.exp())),
                        e: fa.e,
                    },
                    (Some(_), Some(_)) => {
                        return err(diag, b.range(), "division by zero".into())
                    }
                    _ => {
                        return err(
                            diag,
                            b.range(),
                            "a kernel divides only by constants: `w(q)` is a polynomial (or one times an exponential) on each piece".into(),
                        )
                    }
                },
                _ => {
                    return err(
                        diag,
                        *r,
                        "a comparison belongs in `select(q < c, ...)` at the top of `w(q)`".into(),
                    )
                }
            }
        }
        Expr::Call(f, args, r) => {
            let name = f.to_string();
            let forms: Vec<Option<Form>> = args.iter().map(|a| form(a, diag)).collect();
            let forms: Vec<Form> = forms.into_iter().collect::<Option<_>>()?;
            let consts: Option<Vec<f64>> = forms
                .iter()
                .map(|f| match (f.p.as_constant(), f.e.as_constant()) {
                    (Some(p), Some(e)) => Some(p * e.exp()),
                    _ => None,
                })
                .collect();
            match (name.as_str(), forms.len()) {
                ("pow", 2) => {
                    let Some(n) = consts.as_ref().map(|c| c[1]).or_else(|| {
                        forms[1].p.as_constant().filter(|_| forms[1].e.is_zero())
                    }) else {
                        return err(diag, args[1].range(), "the power of a kernel's `pow` is a number".into());
                    };
                    if let Some(c) = &consts {
                        return Some(Form::polynomial(Poly::constant(c[0].powf(c[1]))));
                    }
                    if n < 0.0 || n.fract() != 0.0 || n > 32.0 {
                        return err(
                            diag,
                            args[1].range(),
                            format!("`pow` of an expression of q takes a whole power from 0 to 32 (a kernel piece is a polynomial); found {n}"),
                        );
                    }
                    let a = &forms[0];
                    Form {
                        p: a.p.pow(n as u32),
                        e: a.e.scale(n),
                    }
                }
                ("exp", 1) => {
                    if let Some(c) = &consts {
                        return Some(Form::polynomial(Poly::constant(c[0].exp())));
                    }
                    let a = &forms[0];
                    if !a.e.is_zero() {
                        return err(diag, *r, "`exp` of an exponential: a kernel piece is a polynomial times exp(polynomial)".into());
                    }
                    Form {
                        p: Poly::constant(1.0),
                        e: a.p.clone(),
                    }
                }
                ("sqrt" | "ln", 1) | ("select", 3) => {
                    let Some(c) = &consts else {
                        let m = if name == "select" {
                            "`select` chooses a kernel's pieces at the top of `w(q)`: `select(q < 1, inner, select(q < 2, outer, 0))`".to_string()
                        } else {
                            format!("`{name}` of an expression of q: a kernel piece is a polynomial (or one times an exponential)")
                        };
                        return err(diag, *r, m);
                    };
                    if name == "select" {
                        return err(diag, *r, "`select` of constants".into());
                    }
                    let v = if name == "sqrt" { c[0].sqrt() } else { c[0].ln() };
                    if !v.is_finite() {
                        return err(diag, *r, format!("`{name}({})` is not a number", c[0]));
                    }
                    Form::polynomial(Poly::constant(v))
                }
                _ => {
                    return err(
                        diag,
                        SpanRange::single(f.span()),
                        format!("`{name}` with {} argument(s) is not a kernel function: use numbers, `q`, `pi`, + - * /, `pow(e, n)`, `exp`, `sqrt` and `ln` of constants, `select(q < c, ...)`", args.len()),
                    )
                }
            }
        }
    })
}
