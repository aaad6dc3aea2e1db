//! Stage 1, syntax: the `sph_scheme!` block parsed into a spanned AST.
//!
//! ```text
//! block     := attr* vis "scheme" Ident ["extends" Ident] "{" item* "}"
//! item      := "kernel" ":" kernel ";"              | kernel_item  (see `crate::kernel`)
//!            | "param" decl ("," decl)* ";"     | "field" decl ("," decl)* ";"
//!            | "pair" Ident "=" expr ";"        | Ident "=" expr ";"            (particle equation)
//!            | ["effect" Ident ":"] "d" "(" Ident ")" "/" "dt" "+=" expr ";"    (rate term)
//!            | "d" "(" "x" ")" "/" "dt" "=" expr ";"                             (drift)
//!            | ["effect" Ident ":"] "after_step" "x" "+=" expr ";"  (position update after a step)
//!            | "always" ":" Ident ("," Ident)* ";"          (effects that cannot be switched off)
//!            | "exclusive" ":" Ident ("," Ident)+ ";"       (alternatives: at most one on)
//!            | "specialise" ":" set ("," set)* ";"          (effect sets to compile, see plan)
//!            | "remove" ":" Ident ("," Ident)* ";"          (with `extends`: what to leave out)
//!            | "conserves" ":" Ident ("," Ident)* ";"       (what the rates conserve: `momentum`)
//!            | "limit" Ident ":" expr ";"                   (a time-step limit: `limit viscous: nu;`)
//!            | "dimensions" ":" Int ("," Int)* ";"          (the dimensions the block is checked
//!                                                           and compiled for; default `2, 3`)
//!            | "reproduces" ":" Ident "(" Ident ")" "in" Ident ("," Ident)* ";"
//!                                       (consistency: `reproduces: constant(u) in continuity;`)
//! set       := "[" [Ident ("," Ident)*] "]"
//! kernel    := Ident ["(" number ")"]     (a library kernel or one the block defines; the
//!                                         number sets a support parameter: `gaussian(3)`)
//! decl      := Ident ":" ["vec"] unit
//! unit      := "1" | ["1" "/"] factor (("*" | "/") factor)*      factor := Ident ["^" ["-"] Int]
//! expr      := a Rust expression of numbers, names, + - * /, unary -, calls, comparisons
//! ```

use proc_macro2::Span;
use std::fmt;
use syn::parse::discouraged::Speculative;
use syn::parse::{Parse, ParseStream};
use syn::spanned::Spanned;
use syn::{braced, parenthesized, Attribute, Ident, LitInt, Token, Visibility};

/// A whole `sph_scheme!` block.
pub struct SchemeDef {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    /// `scheme B extends A { ... }`: the library scheme `A` the block builds on (see
    /// [`crate::extend`]); `None` once resolved, and for a block of its own.
    pub parent: Option<Ident>,
    /// After `extends` is resolved: the parent's name (as the block wrote it) and the
    /// parameters the block inherited without declaring them, for errors that concern them.
    pub inherited: Option<(Ident, Vec<String>)>,
    pub items: Vec<Item>,
    /// Items that did not parse, each with its error; the rest are checked all the same,
    /// so a syntax error does not hide the other items' errors.
    pub broken: Vec<BrokenItem>,
}

/// An item that did not parse: its error, its first word and every name in it, so that the
/// check can stay silent about what the item would have declared or defined.
#[derive(Clone)]
pub struct BrokenItem {
    pub error: syn::Error,
    /// `kernel`, `param`, `field`, `pair`, `d`, `effect`, ... or an equation's target.
    pub head: String,
    pub names: Vec<String>,
}

impl SchemeDef {
    /// True when an item that did not parse names `name`, with its first word in `heads`
    /// (any first word when `heads` is empty).
    pub fn broken_mentions(&self, name: &str, heads: &[&str]) -> bool {
        self.broken.iter().any(|b| {
            (heads.is_empty() || heads.contains(&b.head.as_str()))
                && b.names.iter().any(|n| n == name)
        })
    }

    /// True when an item with first word `head` did not parse.
    pub fn broken_head(&self, head: &str) -> bool {
        self.broken.iter().any(|b| b.head == head)
    }
}

/// The kernel a scheme names: `wendland_c2`, or `gaussian(3)` with its support parameter.
#[derive(Clone, Debug)]
pub struct KernelSpec {
    pub name: Ident,
    pub support: Option<(f64, Span)>,
}

/// A parameter or field declaration.
#[derive(Clone)]
pub struct Decl {
    pub name: Ident,
    pub vector: bool,
    /// `None` when no unit was written.
    pub unit: Option<UnitExpr>,
}

/// A unit as written, with its span.
#[derive(Clone)]
pub struct UnitExpr {
    pub factors: Vec<(Ident, i32)>,
    pub text: String,
    pub span: Span,
}

/// One statement of the block.
#[derive(Clone)]
pub enum Item {
    Kernel {
        spec: KernelSpec,
        span: Span,
    },
    /// `kernel name { ... }`: a kernel defined in the block.
    KernelItem(Box<crate::kernel::KernelItem>),
    Params(Vec<Decl>),
    Fields(Vec<Decl>),
    Pair {
        name: Ident,
        expr: Expr,
    },
    Equation {
        target: Ident,
        expr: Expr,
    },
    Rate {
        effect: Option<Ident>,
        field: Ident,
        expr: Expr,
    },
    Drift {
        field: Ident,
        expr: Expr,
    },
    /// `after_step x += expr;`: a correction applied to the fluid positions after each step
    /// (particle shifting).
    AfterStep {
        effect: Option<Ident>,
        field: Ident,
        expr: Expr,
    },
    /// `always: a, b;`
    Always(Vec<Ident>),
    /// `exclusive: a, b;`
    Exclusive(Vec<Ident>),
    /// `specialise: [a, b], [a];` with the span of each set's brackets.
    Specialise(Vec<(Vec<Ident>, Span)>),
    /// `remove: a, b;` in a block that `extends` another: effects, parameters, fields or pair
    /// values of the parent to leave out.
    Remove(Vec<Ident>),
    /// `conserves: momentum;`: quantities the block's rates conserve, which the generated
    /// checks then hold it to (`none` withdraws a parent's claim).
    Conserves(Vec<Ident>),
    /// `reproduces: linear(rho) in diffusion;`: the named effects are exact for any field
    /// `field` of that order (`constant` or `linear` in space), which the generated checks
    /// then hold them to.
    Reproduces {
        order: Ident,
        field: Ident,
        effects: Vec<Ident>,
    },
    /// `limit viscous: nu;`: the value a time-step limit reads (for `viscous`, the kinematic
    /// viscosity in m^2/s), a run constant.
    Limit {
        kind: Ident,
        expr: Expr,
    },
    /// `dimensions: 2, 3;`: the numbers of space dimensions the block is checked for (its
    /// units, its kernel's normalisation) and may be instantiated in, each with its span;
    /// `span` is the item's first token.
    Dimensions {
        dims: Vec<(u8, Span)>,
        span: Span,
    },
}

/// Binary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Lt,
    Le,
    Gt,
    Ge,
}

impl BinOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
        }
    }
    pub fn is_comparison(self) -> bool {
        matches!(self, BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge)
    }
}

/// The first and the last token of an expression (stable Rust cannot join two spans into
/// one, so errors that underline a whole expression carry both).
#[derive(Clone, Copy, Debug)]
pub struct SpanRange {
    pub first: Span,
    pub last: Span,
}

impl SpanRange {
    pub fn new(first: Span, last: Span) -> Self {
        SpanRange { first, last }
    }
    /// A one-token range.
    pub fn single(span: Span) -> Self {
        SpanRange::new(span, span)
    }
}

/// An expression; every node keeps the span of its source tokens (for compound nodes, from
/// the first token to the last, parentheses included).
#[derive(Clone)]
pub enum Expr {
    Num(f64, Span),
    Name(Ident),
    Neg(Box<Expr>, SpanRange),
    Bin(BinOp, Box<Expr>, Box<Expr>, SpanRange),
    Call(Ident, Vec<Expr>, SpanRange),
}

impl Expr {
    /// The span of the expression's first token.
    pub fn span(&self) -> Span {
        self.range().first
    }

    /// The expression's first and last tokens.
    pub fn range(&self) -> SpanRange {
        match self {
            Expr::Num(_, s) => SpanRange::single(*s),
            Expr::Name(i) => SpanRange::single(i.span()),
            Expr::Neg(_, r) | Expr::Bin(_, _, _, r) | Expr::Call(_, _, r) => *r,
        }
    }

    /// Calls `f` on every name the expression reads (not on function names), in source order.
    pub fn for_each_name(&self, f: &mut impl FnMut(&Ident)) {
        match self {
            Expr::Num(..) => {}
            Expr::Name(i) => f(i),
            Expr::Neg(a, _) => a.for_each_name(f),
            Expr::Bin(_, a, b, _) => {
                a.for_each_name(f);
                b.for_each_name(f);
            }
            Expr::Call(_, args, _) => args.iter().for_each(|a| a.for_each_name(f)),
        }
    }

    /// Widens a compound expression's range to the parentheses written around it.
    fn parenthesized(mut self, open: Span, close: Span) -> Expr {
        if let Expr::Neg(_, r) | Expr::Bin(_, _, _, r) | Expr::Call(_, _, r) = &mut self {
            *r = SpanRange::new(open, close);
        }
        self
    }

    /// Converts a `syn` expression, refusing constructs the language does not have.
    pub(crate) fn from_syn(e: &syn::Expr) -> syn::Result<Expr> {
        use syn::Expr as E;
        Ok(match e {
            E::Lit(l) => {
                let (v, span) = match &l.lit {
                    syn::Lit::Int(i) => (i.base10_parse::<f64>()?, i.span()),
                    syn::Lit::Float(f) => (f.base10_parse::<f64>()?, f.span()),
                    other => return Err(syn::Error::new(other.span(), "expected a number")),
                };
                finite(v, span)?;
                Expr::Num(v, span)
            }
            E::Path(p) => match p.path.get_ident() {
                Some(i) if p.qself.is_none() => Expr::Name(i.clone()),
                _ => {
                    return Err(syn::Error::new(
                        p.span(),
                        "expected a single name such as `rho_i`",
                    ))
                }
            },
            E::Paren(p) => {
                let span = p.paren_token.span;
                Expr::from_syn(&p.expr)?.parenthesized(span.open(), span.close())
            }
            E::Group(g) => Expr::from_syn(&g.expr)?,
            E::Unary(u) => match u.op {
                syn::UnOp::Neg(minus) => {
                    let inner = Expr::from_syn(&u.expr)?;
                    let range = SpanRange::new(minus.span, inner.range().last);
                    Expr::Neg(Box::new(inner), range)
                }
                _ => {
                    return Err(syn::Error::new(
                        u.op.span(),
                        "only unary minus is supported",
                    ))
                }
            },
            E::Binary(b) => {
                let op = match b.op {
                    syn::BinOp::Add(_) => BinOp::Add,
                    syn::BinOp::Sub(_) => BinOp::Sub,
                    syn::BinOp::Mul(_) => BinOp::Mul,
                    syn::BinOp::Div(_) => BinOp::Div,
                    syn::BinOp::Lt(_) => BinOp::Lt,
                    syn::BinOp::Le(_) => BinOp::Le,
                    syn::BinOp::Gt(_) => BinOp::Gt,
                    syn::BinOp::Ge(_) => BinOp::Ge,
                    other => {
                        return Err(syn::Error::new(
                            other.span(),
                            "unsupported operator: use + - * / and comparisons inside `select`",
                        ))
                    }
                };
                let (left, right) = (Expr::from_syn(&b.left)?, Expr::from_syn(&b.right)?);
                let range = SpanRange::new(left.range().first, right.range().last);
                Expr::Bin(op, Box::new(left), Box::new(right), range)
            }
            E::Call(c) => {
                let name = match &*c.func {
                    E::Path(p) if p.path.get_ident().is_some() => {
                        p.path.get_ident().unwrap().clone()
                    }
                    other => return Err(syn::Error::new(other.span(), "expected a function name")),
                };
                let args = c
                    .args
                    .iter()
                    .map(Expr::from_syn)
                    .collect::<syn::Result<_>>()?;
                let range = SpanRange::new(name.span(), c.paren_token.span.close());
                Expr::Call(name, args, range)
            }
            other => {
                return Err(syn::Error::new(
                    other.span(),
                    "unsupported expression in a scheme",
                ))
            }
        })
    }
}

/// Refuses a literal that does not fit an `f64` (`1e400`): generated code could not spell it.
fn finite(v: f64, span: Span) -> syn::Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(syn::Error::new(
            span,
            "number out of range: a literal must fit an `f64` (at most about 1.8e308)",
        ))
    }
}

impl Parse for Expr {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let e: syn::Expr = input.parse()?;
        Expr::from_syn(&e)
    }
}

fn parse_unit(input: ParseStream) -> syn::Result<UnitExpr> {
    let start = input.span();
    let mut factors = Vec::new();
    let mut text = String::new();
    if input.peek(LitInt) {
        let one: LitInt = input.parse()?;
        if one.base10_digits() != "1" {
            return Err(syn::Error::new(
                one.span(),
                "a unit is `1` or a product of symbols such as `kg/m^3`",
            ));
        }
        if !input.peek(Token![/]) {
            return Ok(UnitExpr {
                factors,
                text: "1".into(),
                span: one.span(),
            });
        }
        // The reciprocal form: `1/s` is `s^-1`, `1/s^2` is `s^-2`.
        input.parse::<Token![/]>()?;
        text.push_str("1/");
    }
    let mut sign = if text.is_empty() { 1 } else { -1 };
    loop {
        let sym: Ident = input.parse()?;
        let mut power = 1i32;
        text.push_str(&sym.to_string());
        if input.peek(Token![^]) {
            input.parse::<Token![^]>()?;
            let neg = input.peek(Token![-]);
            if neg {
                input.parse::<Token![-]>()?;
            }
            let p: LitInt = input.parse()?;
            power = p.base10_parse::<i32>()? * if neg { -1 } else { 1 };
            text.push_str(&format!("^{power}"));
        }
        factors.push((sym, sign * power));
        if input.peek(Token![*]) {
            input.parse::<Token![*]>()?;
            text.push('*');
            sign = 1;
        } else if input.peek(Token![/]) {
            input.parse::<Token![/]>()?;
            text.push('/');
            sign = -1;
        } else {
            break;
        }
    }
    let span = start.join(input.span()).unwrap_or(start);
    Ok(UnitExpr {
        factors,
        text,
        span,
    })
}

fn parse_decls(input: ParseStream) -> syn::Result<Vec<Decl>> {
    let mut decls = Vec::new();
    loop {
        let name: Ident = input.parse()?;
        let mut vector = false;
        let mut unit = None;
        if input.peek(Token![:]) {
            input.parse::<Token![:]>()?;
            if input.peek(Ident) && input.fork().parse::<Ident>()? == "vec" {
                input.parse::<Ident>()?;
                vector = true;
            }
            if !input.peek(Token![,]) && !input.peek(Token![;]) {
                unit = Some(parse_unit(input)?);
            }
        }
        decls.push(Decl { name, vector, unit });
        if input.peek(Token![,]) {
            input.parse::<Token![,]>()?;
        } else {
            break;
        }
    }
    if !input.peek(Token![;]) {
        return Err(input.error(
            "expected `,` before the next declaration or `;` after the last (`param c0: m/s, rho0: kg/m^3;`)",
        ));
    }
    input.parse::<Token![;]>()?;
    Ok(decls)
}

/// `d(F)/dt` followed by `+=` (a rate term) or `=` (the drift of `x`).
fn parse_derivative(input: ParseStream, effect: Option<Ident>) -> syn::Result<Item> {
    input.parse::<Ident>()?; // d
    let inner;
    parenthesized!(inner in input);
    let field: Ident = inner.parse()?;
    input.parse::<Token![/]>()?;
    let dt: Ident = input.parse()?;
    if dt != "dt" {
        return Err(syn::Error::new(dt.span(), "expected `dt` in `d(field)/dt`"));
    }
    if input.peek(Token![+=]) {
        input.parse::<Token![+=]>()?;
        let expr: Expr = input.parse()?;
        input.parse::<Token![;]>()?;
        Ok(Item::Rate {
            effect,
            field,
            expr,
        })
    } else {
        let eq: Token![=] = input.parse()?;
        if let Some(e) = effect {
            return Err(syn::Error::new(e.span(), "an effect adds a term with `+=`"));
        }
        let expr: Expr = input.parse()?;
        input.parse::<Token![;]>()?;
        if field != "x" {
            return Err(syn::Error::new(
                eq.span,
                "rates are added term by term: write `d(field)/dt += ...`",
            ));
        }
        Ok(Item::Drift { field, expr })
    }
}

/// `after_step x += expr;`
fn parse_after_step(input: ParseStream, effect: Option<Ident>) -> syn::Result<Item> {
    input.parse::<Ident>()?; // after_step
    let field: Ident = input.parse()?;
    if !input.peek(Token![+=]) {
        return Err(input.error("an update after the step adds to a field: `after_step x += ...;`"));
    }
    input.parse::<Token![+=]>()?;
    let expr: Expr = input.parse()?;
    input.parse::<Token![;]>()?;
    Ok(Item::AfterStep {
        effect,
        field,
        expr,
    })
}

fn parse_kernel(input: ParseStream) -> syn::Result<KernelSpec> {
    let name: Ident = input.parse()?;
    let support = if input.peek(syn::token::Paren) {
        let inner;
        parenthesized!(inner in input);
        let (c, span) = crate::kernel::number(&inner)?;
        if !(c.is_finite() && c > 0.0) {
            return Err(syn::Error::new(
                span,
                format!("a kernel's support is a positive multiple of `h`, such as `{name}(3.0)`; found `{c}`"),
            ));
        }
        Some((c, span))
    } else {
        None
    };
    Ok(KernelSpec { name, support })
}

/// `a, b, c` up to (not including) the end of `input`, at least `min` names.
fn parse_names(input: ParseStream, min: usize, what: &str) -> syn::Result<Vec<Ident>> {
    let names = syn::punctuated::Punctuated::<Ident, Token![,]>::parse_terminated(input)?;
    if names.len() < min {
        return Err(input.error(format!("{what} needs at least {min} effect names")));
    }
    Ok(names.into_iter().collect())
}

/// The rest of an item up to its `;`, as a stream for [`parse_names`].
fn until_semicolon(input: ParseStream) -> syn::Result<proc_macro2::TokenStream> {
    let mut tokens = proc_macro2::TokenStream::new();
    while !input.peek(Token![;]) {
        if input.is_empty() {
            return Err(input.error("expected `;`"));
        }
        tokens.extend([input.parse::<proc_macro2::TokenTree>()?]);
    }
    input.parse::<Token![;]>()?;
    Ok(tokens)
}

fn parse_effect_item(input: ParseStream, head: &str) -> syn::Result<Item> {
    input.parse::<Ident>()?;
    input.parse::<Token![:]>()?;
    let rest = until_semicolon(input)?;
    match head {
        "always" => Ok(Item::Always(syn::parse::Parser::parse2(
            |s: ParseStream| parse_names(s, 1, "`always`"),
            rest,
        )?)),
        "exclusive" => Ok(Item::Exclusive(syn::parse::Parser::parse2(
            |s: ParseStream| parse_names(s, 2, "`exclusive`"),
            rest,
        )?)),
        "conserves" => Ok(Item::Conserves(syn::parse::Parser::parse2(
            |s: ParseStream| {
                let names = syn::punctuated::Punctuated::<Ident, Token![,]>::parse_terminated(s)?;
                if names.is_empty() {
                    return Err(
                        s.error("`conserves` needs a quantity, such as `momentum` (or `none`)")
                    );
                }
                Ok(names.into_iter().collect())
            },
            rest,
        )?)),
        "reproduces" => syn::parse::Parser::parse2(
            |s: ParseStream| {
                let order: Ident = s.parse().map_err(|e| {
                    syn::Error::new(
                        e.span(),
                        "`reproduces` needs an order and a field, such as `constant(u) in continuity`",
                    )
                })?;
                let inner;
                parenthesized!(inner in s);
                let field: Ident = inner.parse()?;
                if !inner.is_empty() {
                    return Err(inner.error("one field: `constant(u)`"));
                }
                s.parse::<Token![in]>().map_err(|e| {
                    syn::Error::new(e.span(), "expected `in` and the effects that reproduce it")
                })?;
                let effects = parse_names(s, 1, "`reproduces`")?;
                Ok(Item::Reproduces {
                    order,
                    field,
                    effects,
                })
            },
            rest,
        ),
        "remove" => Ok(Item::Remove(syn::parse::Parser::parse2(
            |s: ParseStream| {
                let names = syn::punctuated::Punctuated::<Ident, Token![,]>::parse_terminated(s)?;
                if names.is_empty() {
                    return Err(s.error("`remove` needs at least one name"));
                }
                Ok(names.into_iter().collect())
            },
            rest,
        )?)),
        _ => {
            let sets = syn::parse::Parser::parse2(
                |s: ParseStream| {
                    let mut sets = Vec::new();
                    while !s.is_empty() {
                        let inner;
                        let b = syn::bracketed!(inner in s);
                        sets.push((parse_names(&inner, 0, "a set")?, b.span.join()));
                        if s.is_empty() {
                            break;
                        }
                        s.parse::<Token![,]>()?;
                    }
                    if sets.is_empty() {
                        return Err(
                            s.error("`specialise` needs at least one set, such as `[viscosity]`")
                        );
                    }
                    Ok(sets)
                },
                rest,
            )?;
            Ok(Item::Specialise(sets))
        }
    }
}

/// `dimensions: 2, 3;`: at least one of 1, 2, 3 (whether one is repeated is the check's).
fn parse_dimensions(input: ParseStream) -> syn::Result<Item> {
    let span = input.parse::<Ident>()?.span();
    input.parse::<Token![:]>()?;
    let rest = until_semicolon(input)?;
    let dims = syn::parse::Parser::parse2(
        |s: ParseStream| {
            let mut dims = Vec::new();
            for lit in syn::punctuated::Punctuated::<LitInt, Token![,]>::parse_terminated(s)
                .map_err(|e| {
                    syn::Error::new(e.span(), "`dimensions` lists numbers of space dimensions, such as `dimensions: 2, 3;`")
                })?
            {
                match lit.base10_parse::<u8>() {
                    Ok(d @ 1..=3) if lit.suffix().is_empty() => dims.push((d, lit.span())),
                    _ => {
                        return Err(syn::Error::new(
                            lit.span(),
                            format!("a number of space dimensions is 1, 2 or 3, not `{lit}`"),
                        ))
                    }
                }
            }
            if dims.is_empty() {
                return Err(
                    s.error("`dimensions` needs at least one number, such as `dimensions: 2;`")
                );
            }
            Ok(dims)
        },
        rest,
    )?;
    Ok(Item::Dimensions { dims, span })
}

fn parse_item(input: ParseStream) -> syn::Result<Item> {
    let head: Ident = input.fork().parse()?;
    let is_derivative = |s: ParseStream| {
        let f = s.fork();
        f.parse::<Ident>().map(|i| i == "d").unwrap_or(false) && f.peek(syn::token::Paren)
    };
    if is_derivative(input) {
        return parse_derivative(input, None);
    }
    match head.to_string().as_str() {
        "after_step" if !input.peek2(Token![=]) => parse_after_step(input, None),
        "kernel" if input.peek2(Token![:]) => {
            input.parse::<Ident>()?;
            input.parse::<Token![:]>()?;
            let span = input.span();
            let spec = parse_kernel(input)?;
            input.parse::<Token![;]>()?;
            Ok(Item::Kernel { spec, span })
        }
        "kernel" if input.peek2(Ident) => {
            input.parse::<Ident>()?;
            Ok(Item::KernelItem(Box::new(
                crate::kernel::KernelItem::parse_after_keyword(
                    input,
                    Vec::new(),
                    Visibility::Inherited,
                )?,
            )))
        }
        "param" if !input.peek2(Token![=]) => {
            input.parse::<Ident>()?;
            Ok(Item::Params(parse_decls(input)?))
        }
        "field" if !input.peek2(Token![=]) => {
            input.parse::<Ident>()?;
            Ok(Item::Fields(parse_decls(input)?))
        }
        "pair" if !input.peek2(Token![=]) => {
            input.parse::<Ident>()?;
            let name: Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            let expr: Expr = input.parse()?;
            input.parse::<Token![;]>()?;
            Ok(Item::Pair { name, expr })
        }
        "always" | "exclusive" | "specialise" | "remove" | "conserves" | "reproduces"
            if input.peek2(Token![:]) =>
        {
            parse_effect_item(input, head.to_string().as_str())
        }
        "dimensions" if input.peek2(Token![:]) => parse_dimensions(input),
        "limit" if input.peek2(Ident) => {
            input.parse::<Ident>()?;
            let kind: Ident = input.parse()?;
            input.parse::<Token![:]>()?;
            let expr: Expr = input.parse()?;
            input.parse::<Token![;]>()?;
            Ok(Item::Limit { kind, expr })
        }
        "effect" if !input.peek2(Token![=]) => {
            input.parse::<Ident>()?;
            let name: Ident = input.parse()?;
            input.parse::<Token![:]>()?;
            let after_step = input
                .fork()
                .parse::<Ident>()
                .is_ok_and(|i| i == "after_step");
            if after_step {
                return parse_after_step(input, Some(name));
            }
            if !is_derivative(input) {
                return Err(input.error(
                    "expected a rate term `d(field)/dt += ...` or `after_step x += ...` after the effect's name",
                ));
            }
            parse_derivative(input, Some(name))
        }
        _ => {
            let target: Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            let expr: Expr = input.parse()?;
            input.parse::<Token![;]>()?;
            Ok(Item::Equation { target, expr })
        }
    }
}

impl Parse for SchemeDef {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        let kw: Ident = input.parse()?;
        if kw != "scheme" {
            return Err(syn::Error::new(kw.span(), "expected `scheme Name { ... }`"));
        }
        let name: Ident = input.parse()?;
        let parent = if input.peek(Ident) {
            let kw: Ident = input.parse()?;
            if kw != "extends" {
                return Err(syn::Error::new(
                    kw.span(),
                    "expected `{` or `extends LIBRARY_SCHEME {` after the scheme's name",
                ));
            }
            Some(input.parse::<Ident>()?)
        } else {
            None
        };
        let body;
        braced!(body in input);
        let mut items = Vec::new();
        // A bad item is recorded and skipped up to its `;`, so that every item's syntax
        // error is reported at once and the other items are still checked.
        let mut broken = Vec::new();
        while !body.is_empty() {
            // Parsed on a fork, so that a failed item is skipped from its first token (it may
            // have consumed its `;` before failing).
            let fork = body.fork();
            match parse_item(&fork) {
                Ok(item) => {
                    body.advance_to(&fork);
                    items.push(item);
                }
                Err(error) => {
                    let mut names = Vec::new();
                    // A kernel item `kernel name { ... }` ends at its braces, not at a `;`.
                    let kernel_item = {
                        let f = body.fork();
                        f.parse::<Ident>().is_ok_and(|i| i == "kernel") && f.peek(Ident)
                    };
                    collect_names(&mut names, &body, |body| {
                        if kernel_item && body.peek(syn::token::Brace) {
                            body.parse::<proc_macro2::TokenTree>()?;
                            return Ok(true);
                        }
                        if body.peek(Token![;]) {
                            body.parse::<Token![;]>()?;
                            return Ok(true);
                        }
                        Ok(false)
                    })?;
                    let head = names.first().cloned().unwrap_or_default();
                    broken.push(BrokenItem { error, head, names });
                }
            }
        }
        if !input.is_empty() {
            return Err(input.error("one scheme per `sph_scheme!` block"));
        }
        Ok(SchemeDef {
            attrs,
            vis,
            name,
            parent,
            inherited: None,
            items,
            broken,
        })
    }
}

/// Consumes tokens of `input` until `stop` says so (or the end), recording every identifier,
/// those inside groups included.
fn collect_names(
    names: &mut Vec<String>,
    input: ParseStream,
    mut stop: impl FnMut(ParseStream) -> syn::Result<bool>,
) -> syn::Result<()> {
    fn walk(names: &mut Vec<String>, tokens: proc_macro2::TokenStream) {
        for t in tokens {
            match t {
                proc_macro2::TokenTree::Ident(i) => names.push(i.to_string()),
                proc_macro2::TokenTree::Group(g) => walk(names, g.stream()),
                _ => {}
            }
        }
    }
    while !input.is_empty() {
        if stop(input)? {
            break;
        }
        let t: proc_macro2::TokenTree = input.parse()?;
        walk(names, t.into());
    }
    Ok(())
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Expr::Num(v, _) => write!(f, "{v}"),
            Expr::Name(i) => write!(f, "{i}"),
            Expr::Neg(e, _) => write!(f, "-({e})"),
            Expr::Bin(op, a, b, _) => write!(f, "({a} {} {b})", op.symbol()),
            Expr::Call(n, args, _) => {
                write!(f, "{n}(")?;
                for (k, a) in args.iter().enumerate() {
                    if k > 0 {
                        write!(f, ", ")?;
                    }
                    write!(f, "{a}")?;
                }
                write!(f, ")")
            }
        }
    }
}

fn join(names: &[Ident]) -> String {
    names
        .iter()
        .map(|n| n.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

impl fmt::Display for SchemeDef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let decl = |d: &Decl| {
            let v = if d.vector { "vec " } else { "" };
            match &d.unit {
                Some(u) => format!("{}: {v}{}", d.name, u.text),
                None => format!("{}{}", d.name, if d.vector { ": vec" } else { "" }),
            }
        };
        match &self.parent {
            Some(parent) => writeln!(f, "scheme {} extends {parent} {{", self.name)?,
            None => writeln!(f, "scheme {} {{", self.name)?,
        }
        for item in &self.items {
            match item {
                Item::Kernel { spec, .. } => match spec.support {
                    Some((s, _)) => writeln!(f, "    kernel: {}({s});", spec.name)?,
                    None => writeln!(f, "    kernel: {};", spec.name)?,
                },
                Item::KernelItem(k) => writeln!(f, "    kernel {} {{ {} }}", k.name, k.text)?,
                Item::Params(ds) => writeln!(
                    f,
                    "    param {};",
                    ds.iter().map(decl).collect::<Vec<_>>().join(", ")
                )?,
                Item::Fields(ds) => writeln!(
                    f,
                    "    field {};",
                    ds.iter().map(decl).collect::<Vec<_>>().join(", ")
                )?,
                Item::Pair { name, expr } => writeln!(f, "    pair {name} = {expr};")?,
                Item::Equation { target, expr } => writeln!(f, "    {target} = {expr};")?,
                Item::Rate {
                    effect,
                    field,
                    expr,
                } => match effect {
                    Some(e) => writeln!(f, "    effect {e}: d({field})/dt += {expr};")?,
                    None => writeln!(f, "    d({field})/dt += {expr};")?,
                },
                Item::Drift { field, expr } => writeln!(f, "    d({field})/dt = {expr};")?,
                Item::AfterStep {
                    effect,
                    field,
                    expr,
                } => match effect {
                    Some(e) => writeln!(f, "    effect {e}: after_step {field} += {expr};")?,
                    None => writeln!(f, "    after_step {field} += {expr};")?,
                },
                Item::Always(names) => writeln!(f, "    always: {};", join(names))?,
                Item::Remove(names) => writeln!(f, "    remove: {};", join(names))?,
                Item::Conserves(names) => writeln!(f, "    conserves: {};", join(names))?,
                Item::Limit { kind, expr } => writeln!(f, "    limit {kind}: {expr};")?,
                Item::Dimensions { dims, .. } => writeln!(
                    f,
                    "    dimensions: {};",
                    dims.iter()
                        .map(|d| d.0.to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )?,
                Item::Reproduces {
                    order,
                    field,
                    effects,
                } => writeln!(f, "    reproduces: {order}({field}) in {};", join(effects))?,
                Item::Exclusive(names) => writeln!(f, "    exclusive: {};", join(names))?,
                Item::Specialise(sets) => writeln!(
                    f,
                    "    specialise: {};",
                    sets.iter()
                        .map(|(s, _)| format!("[{}]", join(s)))
                        .collect::<Vec<_>>()
                        .join(", ")
                )?,
            }
        }
        write!(f, "}}")
    }
}
