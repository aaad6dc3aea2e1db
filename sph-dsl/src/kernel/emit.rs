//! A lowered kernel as the runtime's `KernelDef` static.

use super::lower::Lowered;
use super::poly::Factored;
use super::KernelItem;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// Where the descriptor goes.
pub enum Placement {
    /// A `sph_kernel!` item: `vis static NAME` as the item says.
    Item,
    /// A kernel defined inside a scheme block: a hidden public static beside the scheme.
    InBlock,
}

/// The static's name: the kernel's name in capitals (`wendland_c2` -> `WENDLAND_C2`).
pub fn static_name(name: &str) -> syn::Ident {
    format_ident!("{}", name.to_uppercase())
}

fn floats(c: &[f64]) -> TokenStream {
    let c = c.iter().map(|v| Literal::f64_suffixed(*v));
    quote!(&[#(#c),*])
}

/// Flops of one evaluation reading `W`, `F`, both: the support test, `q` (a square root and
/// a product, or `r^2 / h^2` for an even kernel), the piece tests, Horner's rule (two per
/// coefficient past the first), the exponential and the scaling; the most costly piece.
pub fn flops(k: &Lowered) -> [u32; 3] {
    let horner = |n: usize| 2 * n.saturating_sub(1) as u32;
    let head = 1 + if k.even { 1 } else { 2 } + (k.pieces.len() as u32 - 1);
    let mut out = [0u32; 3];
    for p in &k.pieces {
        let e = if p.w.e.is_zero() {
            0
        } else {
            horner(p.w.e.0.len()) + 1
        };
        let factored = |f: &Factored| {
            let m = f.power;
            let chain = if m == 0 {
                0
            } else {
                1 + 2 * (31 - m.leading_zeros()) + 1
            };
            horner(f.rest.0.len()) + chain
        };
        let w = factored(&p.w_factored) + 1 + u32::from(e > 0);
        let f = factored(&p.f_factored) + 1 + u32::from(e > 0) + u32::from(p.f_over_q);
        let c = [head + e + w, head + e + f, head + e + w + f];
        for i in 0..3 {
            out[i] = out[i].max(c[i]);
        }
    }
    out
}

/// `c[n]`, then `acc * x + c[k]` down to `c[0]`: the runtime's Horner order, unrolled.
fn horner(c: &[f64], x: &TokenStream) -> TokenStream {
    let mut it = c.iter().rev();
    let Some(top) = it.next() else {
        return quote!(0.0f64);
    };
    let top = Literal::f64_suffixed(*top);
    let mut acc = quote!(#top);
    for c in it {
        let c = Literal::f64_suffixed(*c);
        acc = quote!((#acc * #x + #c));
    }
    acc
}

/// `(root - x)^m R(x)` with the power by the runtime's `pow_chain` order.
fn factored(f: &Factored, x: &TokenStream) -> TokenStream {
    let r = horner(&f.rest.0, x);
    let m = f.power;
    if m == 0 {
        return r;
    }
    let root = Literal::f64_suffixed(f.root);
    let mut steps = vec![quote!(let __p = __t;)];
    for bit in (0..(31 - m.leading_zeros())).rev() {
        steps.push(quote!(let __p = __p * __p;));
        if (m >> bit) & 1 == 1 {
            steps.push(quote!(let __p = __p * __t;));
        }
    }
    quote!({
        let __t = #root - #x;
        #(#steps)*
        __p * #r
    })
}

/// The evaluation of `k`: an expression of type `(f64, f64)` giving `(W, F)` from `scales`
/// (an expression of type `&Scales`) and `r2`, with the coefficients as literals. The
/// descriptor's `eval` and a block's inline pair loop both use it.
pub fn evaluation(k: &Lowered, scales: TokenStream, r2: TokenStream) -> TokenStream {
    let x = quote!(__x);
    let q = if k.even {
        quote!(__r2 * __s.inv_h2)
    } else {
        quote!(__r2.sqrt() * __s.inv_h)
    };
    let piece = |p: &super::lower::Piece| {
        let w = factored(&p.w_factored, &x);
        let f = factored(&p.f_factored, &x);
        let over_q = if p.f_over_q { quote!(/ #x) } else { quote!() };
        if p.w.e.is_zero() {
            quote!((__s.w_scale * #w, __s.f_scale * (#f #over_q)))
        } else {
            let e = horner(&p.w.e.0, &x);
            quote!({
                let __e = #e.exp();
                (__s.w_scale * (#w * __e), __s.f_scale * (#f * __e #over_q))
            })
        }
    };
    let n = k.pieces.len();
    let mut chain = piece(&k.pieces[n - 1]);
    for p in k.pieces[..n - 1].iter().rev() {
        let end = Literal::f64_suffixed(p.end);
        let this = piece(p);
        chain = quote!(if #x < #end { #this } else { #chain });
    }
    quote!({
        let __s = #scales;
        let __r2: f64 = #r2;
        if __r2 >= __s.support2 {
            (0.0f64, 0.0f64)
        } else {
            let #x = #q;
            #chain
        }
    })
}

/// The `KernelDef` static for `k`.
pub fn descriptor(item: &KernelItem, k: &Lowered, placement: Placement) -> TokenStream {
    let rt = quote!(::sph::__private::runtime);
    let name = &k.name;
    let ident = static_name(name);
    let support = Literal::f64_suffixed(k.support);
    let support_param = match &k.support_param {
        Some(p) => quote!(::core::option::Option::Some(#p)),
        None => quote!(::core::option::Option::None),
    };
    let truncated = k.truncated;
    let sigma = k.sigma.iter().map(|s| Literal::f64_suffixed(*s));
    let even = k.even;
    let pieces = k.pieces.iter().map(|p| {
        let end = if p.end.is_infinite() {
            quote!(f64::INFINITY)
        } else {
            let e = Literal::f64_suffixed(p.end);
            quote!(#e)
        };
        let runtime_factored = |f: &Factored| {
            let (root, m, c) = (Literal::f64_suffixed(f.root), f.power, floats(&f.rest.0));
            quote!(#rt::kernel::Factored { root: #root, power: #m, c: #c })
        };
        let w = runtime_factored(&p.w_factored);
        let e = floats(&p.w.e.0);
        let f = runtime_factored(&p.f_factored);
        let over_q = p.f_over_q;
        quote!(#rt::kernel::Piece { end: #end, w: #w, exp: #e, f: #f, f_over_q: #over_q })
    });
    let [fw, ff, fb] = flops(k);
    let summary = item
        .attrs
        .iter()
        .find_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) if nv.path.is_ident("doc") => match &nv.value {
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(s.value().trim().to_string()),
                _ => None,
            },
            _ => None,
        })
        .unwrap_or_default();
    let source = format!("kernel {} {{ {} }}", item.name, item.text);
    let eval = evaluation(k, quote!(scales), quote!(r2));
    let eval_one = evaluation(k, quote!(scales), quote!(*r2));
    let attrs = &item.attrs;
    let head = match placement {
        Placement::Item => {
            let vis = &item.vis;
            quote!(#(#attrs)* #vis static #ident)
        }
        Placement::InBlock => quote!(#[doc(hidden)] pub static #ident),
    };
    quote! {
        // The coefficients are the compiler's: written in full, as computed.
        #[allow(clippy::approx_constant, clippy::neg_multiply, clippy::excessive_precision)]
        #head: #rt::kernel::KernelDef = #rt::kernel::KernelDef {
            name: #name,
            summary: #summary,
            support: #support,
            support_param: #support_param,
            truncated: #truncated,
            sigma: [#(#sigma),*],
            even: #even,
            pieces: &[#(#pieces),*],
            flops: [#fw, #ff, #fb],
            source: #source,
            eval: {
                #[inline(always)]
                fn eval(scales: &#rt::kernel::Scales, r2: f64) -> (f64, f64) {
                    #eval
                }
                eval
            },
            eval_row: {
                fn eval_row(scales: &#rt::kernel::Scales, r2: &[f64], w: &mut [f64], f: &mut [f64]) {
                    for ((r2, w), f) in r2.iter().zip(w).zip(f) {
                        (*w, *f) = #eval_one;
                    }
                }
                eval_row
            },
        };
    }
}
