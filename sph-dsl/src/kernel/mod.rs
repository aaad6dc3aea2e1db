//! Kernel items: a smoothing kernel written as `w(q)`, from which the compiler derives the
//! gradient, checks the normalisation and emits the runtime's descriptor.
//!
//! ```text
//! kernel_item := attr* vis "kernel" Ident ["(" Ident "=" number ")"] "{" entry* "}"
//! entry       := "support" ":" (number | the parameter) ";"
//!              | "truncated" ";"                   (the support cuts a kernel that does not vanish)
//!              | "sigma_1" | "sigma_2" | "sigma_3" ":" constant ";"      (normalisation per dimension)
//!              | "w" "(" "q" ")" "=" expr ";"
//! expr        := numbers, `q`, `pi`, + - * /, pow(e, n) with n = 0, 1, 2, ..., exp(e),
//!                select(q < c, piece, rest) at the top for a piecewise kernel
//! ```
//!
//! The kernel is `W(r, h) = sigma_d / h^d * w(r / h)` for `r` below the support (times `h`),
//! zero beyond. From `w` the compiler derives
//!
//! ```text
//! F(r) = -(1/r) dW/dr = -sigma_d / h^(d+2) * w'(q) / q,        gradW_ij = F(r) dx_ij
//! ```
//!
//! exactly, in the normal form of [`poly`]: each piece is a polynomial times the exponential
//! of a polynomial, in `q` or, when only even powers occur, in `q^2` (then no square root is
//! taken). The piece that holds `q = 0` must have `w'(0) = 0`, and the division by `q` is
//! done on the coefficients, so `F(0)` is finite and coincident particles give no NaN.
//!
//! Checked when the item is compiled, each failure an error on the item's tokens:
//! `int W dV = 1` to `1e-6` in every dimension a `sigma_d` is given for (over the whole
//! space for a `truncated` kernel: its truncation loss is a property of the cut, not of the
//! normalisation), `w` continuous across pieces and zero at the support (unless truncated),
//! `F` continuous across pieces, `w'(0) = 0`.
//!
//! A library kernel is one file of the `sph` crate (`src/kernels/`) holding one
//! `sph_kernel!` item; a block names it (`kernel: wendland_c4;`) or defines its own
//! (`kernel my_kernel { ... }` inside the block).

pub mod emit;
pub mod lower;
pub mod poly;

use crate::syntax::Expr;
use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::{braced, parenthesized, Attribute, Ident, LitFloat, LitInt, Token, Visibility};

/// A kernel item as written.
#[derive(Clone)]
pub struct KernelItem {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    /// `kernel gaussian(cutoff = 3) { support: cutoff; ... }`: a parameter that sets the
    /// support, with its default.
    pub param: Option<(Ident, f64)>,
    pub support: Option<SupportExpr>,
    pub truncated: bool,
    /// `sigma_d` for `d` = 1, 2, 3, as written.
    pub sigma: [Option<(Ident, Expr)>; 3],
    /// The `w` of `w(q) = ...` (for spans) and the expression.
    pub w: Option<(Ident, Expr)>,
    /// The item's text, for `sph explain`.
    pub text: String,
}

/// What `support:` says.
#[derive(Clone)]
pub enum SupportExpr {
    Number(f64, Span),
    Param(Ident),
}

/// A number literal, integer or float, with its span.
pub(crate) fn number(input: ParseStream) -> syn::Result<(f64, Span)> {
    if input.peek(LitFloat) {
        let l: LitFloat = input.parse()?;
        Ok((l.base10_parse()?, l.span()))
    } else {
        let l: LitInt = input.parse()?;
        Ok((l.base10_parse::<f64>()?, l.span()))
    }
}

impl KernelItem {
    /// The body after `kernel`: `Name [(param = value)] { entries }`.
    pub fn parse_after_keyword(
        input: ParseStream,
        attrs: Vec<Attribute>,
        vis: Visibility,
    ) -> syn::Result<KernelItem> {
        let name: Ident = input.parse()?;
        let param = if input.peek(syn::token::Paren) {
            let inner;
            parenthesized!(inner in input);
            let p: Ident = inner.parse()?;
            inner.parse::<Token![=]>()?;
            let (v, span) = number(&inner)?;
            if !(v.is_finite() && v > 0.0) {
                return Err(syn::Error::new(
                    span,
                    "a kernel parameter's default is a positive number",
                ));
            }
            Some((p, v))
        } else {
            None
        };
        let body;
        braced!(body in input);
        let text = body.cursor().token_stream().to_string();
        let mut item = KernelItem {
            attrs,
            vis,
            name,
            param,
            support: None,
            truncated: false,
            sigma: [None, None, None],
            w: None,
            text,
        };
        while !body.is_empty() {
            let key: Ident = body.parse()?;
            let k = key.to_string();
            match k.as_str() {
                "truncated" => item.truncated = true,
                "support" => {
                    body.parse::<Token![:]>()?;
                    item.support = Some(if body.peek(Ident) {
                        SupportExpr::Param(body.parse()?)
                    } else {
                        let (v, span) = number(&body)?;
                        SupportExpr::Number(v, span)
                    });
                }
                "sigma_1" | "sigma_2" | "sigma_3" => {
                    body.parse::<Token![:]>()?;
                    let d = (k.as_bytes()[6] - b'1') as usize;
                    if item.sigma[d].is_some() {
                        return Err(syn::Error::new(key.span(), format!("`{k}` is given twice")));
                    }
                    item.sigma[d] = Some((key, body.parse()?));
                }
                "w" => {
                    let arg;
                    parenthesized!(arg in body);
                    let q: Ident = arg.parse()?;
                    if q != "q" {
                        return Err(syn::Error::new(
                            q.span(),
                            "a kernel is written as `w(q) = ...`, with q = r/h",
                        ));
                    }
                    body.parse::<Token![=]>()?;
                    if item.w.is_some() {
                        return Err(syn::Error::new(key.span(), "`w(q)` is given twice"));
                    }
                    item.w = Some((key, body.parse()?));
                }
                _ => {
                    return Err(syn::Error::new(
                        key.span(),
                        format!(
                            "unknown entry `{k}` in a kernel: expected `support`, `truncated`, \
                             `sigma_1`, `sigma_2`, `sigma_3` or `w(q) = ...`"
                        ),
                    ))
                }
            }
            body.parse::<Token![;]>()?;
        }
        Ok(item)
    }
}

/// A whole `sph_kernel!` invocation: `attr* vis kernel Name ... { ... }`.
impl Parse for KernelItem {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        let kw: Ident = input.parse()?;
        if kw != "kernel" {
            return Err(syn::Error::new(kw.span(), "expected `kernel name { ... }`"));
        }
        let item = KernelItem::parse_after_keyword(input, attrs, vis)?;
        if !input.is_empty() {
            return Err(input.error("one kernel per `sph_kernel!`"));
        }
        Ok(item)
    }
}

/// The `sph_kernel!` macro's body: the descriptor, or the errors.
pub fn expand(input: proc_macro2::TokenStream) -> proc_macro2::TokenStream {
    let item: KernelItem = match syn::parse2(input) {
        Ok(i) => i,
        Err(e) => return e.to_compile_error(),
    };
    let mut diag = crate::diagnostics::Diagnostics::default();
    match lower::lower(&item, &mut diag) {
        Some(k) => emit::descriptor(&item, &k, emit::Placement::Item),
        None => diag.to_compile_errors(),
    }
}
