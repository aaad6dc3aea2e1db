//! Expressions in scene files: initial fields such as `pressure = "rho0 * g * (H - y)"`.
//!
//! An expression is arithmetic (`+ - * / ^`, unary minus, parentheses) over numbers, the
//! variables a field allows (`x`, `y`, and `t` where time makes sense), the scene's
//! constants, `pi`, and the functions `sin cos tan asin acos atan atan2 sinh cosh tanh exp ln
//! log10 sqrt abs floor ceil min max pow`. Every number is a float: `1/2` is `0.5` (the
//! `evalexpr` crate, which parses and evaluates, would otherwise divide integers).
//!
//! Checked when parsed, before anything runs: a syntax error, or a name that is not a
//! variable, constant or function, is an [`ExprError`] with the byte offset of the problem
//! inside the expression, which the scene loader turns into `file:line:col`.
//!
//! ```
//! use sph::expr::Expr;
//! use std::collections::BTreeMap;
//! let constants = BTreeMap::from([("H".to_string(), 2.0)]);
//! let e = Expr::parse("1/2 * (H - y)", &["x", "y"], &constants).unwrap();
//! assert_eq!(e.eval(&[0.0, 1.0]), 0.5);
//! let err = Expr::parse("H - z", &["x", "y"], &constants).unwrap_err();
//! assert_eq!(err.offset, 4);
//! ```

use evalexpr::{
    ContextWithMutableFunctions, ContextWithMutableVariables, DefaultNumericTypes, Function,
    HashMapContext, Node, Value,
};
use std::collections::BTreeMap;
use std::fmt;

/// A problem in an expression: what, and the byte offset in the expression's text.
#[derive(Clone, Debug, PartialEq)]
pub struct ExprError {
    pub offset: usize,
    pub message: String,
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message)
    }
}

/// One-argument functions by name.
type Unary = fn(f64) -> f64;
type Binary = fn(f64, f64) -> f64;

const UNARY: [(&str, Unary); 16] = [
    ("sin", f64::sin),
    ("cos", f64::cos),
    ("tan", f64::tan),
    ("asin", f64::asin),
    ("acos", f64::acos),
    ("atan", f64::atan),
    ("sinh", f64::sinh),
    ("cosh", f64::cosh),
    ("tanh", f64::tanh),
    ("exp", f64::exp),
    ("ln", f64::ln),
    ("log10", f64::log10),
    ("sqrt", f64::sqrt),
    ("abs", f64::abs),
    ("floor", f64::floor),
    ("ceil", f64::ceil),
];

/// Two-argument functions by name.
const BINARY: [(&str, Binary); 4] = [
    ("atan2", f64::atan2),
    ("min", f64::min),
    ("max", f64::max),
    ("pow", f64::powf),
];

/// A parsed, checked expression of the variables it was parsed with.
#[derive(Clone, Debug)]
pub struct Expr {
    source: String,
    tree: Node<DefaultNumericTypes>,
    variables: Vec<String>,
    constants: BTreeMap<String, f64>,
}

fn float_of(v: &Value) -> Result<f64, evalexpr::EvalexprError> {
    v.as_number()
}

fn context_with_functions() -> HashMapContext {
    let mut c = HashMapContext::new();
    for (name, f) in UNARY {
        let _ = c.set_function(
            name.into(),
            Function::new(move |a| Ok(Value::Float(f(float_of(a)?)))),
        );
    }
    for (name, f) in BINARY {
        let _ = c.set_function(
            name.into(),
            Function::new(move |a| {
                let t = a.as_fixed_len_tuple(2)?;
                Ok(Value::Float(f(float_of(&t[0])?, float_of(&t[1])?)))
            }),
        );
    }
    c
}

/// `text` with every integer literal written as a float (`2` -> `2.0`), so that `/` never
/// divides integers. Digits that are part of a name (`A0`) or already of a float are kept.
fn floats_only(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len() + 8);
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i] as char;
        let after_name = i > 0 && {
            let p = bytes[i - 1] as char;
            p.is_alphanumeric() || p == '_' || p == '.'
        };
        if c.is_ascii_digit() && !after_name {
            let start = i;
            while i < bytes.len() && bytes[i].is_ascii_digit() {
                i += 1;
            }
            out.push_str(&text[start..i]);
            let next = bytes.get(i).map(|&b| b as char);
            if !matches!(next, Some('.' | 'e' | 'E')) {
                out.push_str(".0");
            }
            continue;
        }
        out.push(c);
        i += 1;
    }
    out
}

/// Byte offset of the first whole-word occurrence of `name` in `text`.
fn word_offset(text: &str, name: &str) -> usize {
    let is_word = |c: char| c.is_alphanumeric() || c == '_';
    text.match_indices(name)
        .find(|(i, _)| {
            let before = text[..*i].chars().next_back();
            let after = text[i + name.len()..].chars().next();
            !before.is_some_and(is_word) && !after.is_some_and(is_word)
        })
        .map_or(0, |(i, _)| i)
}

impl Expr {
    /// Parses `text`, whose free names must be among `variables` (given values at
    /// [`Expr::eval`], in this order), the keys of `constants`, `pi`, and the functions.
    pub fn parse(
        text: &str,
        variables: &[&str],
        constants: &BTreeMap<String, f64>,
    ) -> Result<Expr, ExprError> {
        if text.trim().is_empty() {
            return Err(ExprError {
                offset: 0,
                message: "the expression is empty".into(),
            });
        }
        let tree = evalexpr::build_operator_tree::<DefaultNumericTypes>(&floats_only(text))
            .map_err(|e| ExprError {
                offset: 0,
                message: format!("`{text}` is not an expression: {e}"),
            })?;
        let known = |n: &str| variables.contains(&n) || constants.contains_key(n) || n == "pi";
        let listing = || {
            let mut names: Vec<&str> = variables.to_vec();
            names.extend(constants.keys().map(String::as_str));
            names.push("pi");
            names.join(", ")
        };
        if let Some(name) = tree.iter_variable_identifiers().find(|n| !known(n)) {
            return Err(ExprError {
                offset: word_offset(text, name),
                message: format!(
                    "unknown name `{name}` in `{text}` (known here: {}; constants go in the scene's `constants`)",
                    listing()
                ),
            });
        }
        let functions: Vec<&str> = UNARY
            .iter()
            .map(|f| f.0)
            .chain(BINARY.iter().map(|f| f.0))
            .collect();
        if let Some(name) = tree
            .iter_function_identifiers()
            .find(|n| !functions.contains(n))
        {
            return Err(ExprError {
                offset: word_offset(text, name),
                message: format!(
                    "unknown function `{name}` in `{text}` (functions: {})",
                    functions.join(" ")
                ),
            });
        }
        let expr = Expr {
            source: text.to_owned(),
            tree,
            variables: variables.iter().map(|v| v.to_string()).collect(),
            constants: constants.clone(),
        };
        // Evaluate once at zero so a wrong number of function arguments, or a comparison
        // where a number belongs, is found now rather than when the field is filled.
        expr.try_eval(&vec![0.0; variables.len()])
            .map_err(|message| ExprError { offset: 0, message })?;
        Ok(expr)
    }

    /// The expression's text as written.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The value at `values` of the variables (in the order given to [`Expr::parse`]).
    pub fn eval(&self, values: &[f64]) -> f64 {
        self.try_eval(values).unwrap_or(f64::NAN)
    }

    /// An evaluator that reuses one context for many evaluations (filling a body's field).
    pub fn evaluator(&self) -> Evaluator<'_> {
        let mut context = context_with_functions();
        for (k, v) in &self.constants {
            let _ = context.set_value(k.clone(), Value::Float(*v));
        }
        let _ = context.set_value("pi".into(), Value::Float(std::f64::consts::PI));
        Evaluator {
            expr: self,
            context,
        }
    }

    fn try_eval(&self, values: &[f64]) -> Result<f64, String> {
        self.evaluator().try_eval(values)
    }
}

/// Evaluates one [`Expr`] at many points.
pub struct Evaluator<'e> {
    expr: &'e Expr,
    context: HashMapContext,
}

impl Evaluator<'_> {
    /// The value at `values` of the variables.
    pub fn eval(&mut self, values: &[f64]) -> f64 {
        self.try_eval(values).unwrap_or(f64::NAN)
    }

    fn try_eval(&mut self, values: &[f64]) -> Result<f64, String> {
        for (name, v) in self.expr.variables.iter().zip(values) {
            let _ = self.context.set_value(name.clone(), Value::Float(*v));
        }
        self.expr
            .tree
            .eval_number_with_context(&self.context)
            .map_err(|e| format!("cannot evaluate `{}`: {e}", self.expr.source))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn none() -> BTreeMap<String, f64> {
        BTreeMap::new()
    }

    #[test]
    fn integers_are_floats_but_names_keep_their_digits() {
        assert_eq!(
            floats_only("1/2 + A0*3 - 2.5e3 + x2"),
            "1.0/2.0 + A0*3.0 - 2.5e3 + x2"
        );
        let c = BTreeMap::from([("A0".to_string(), 4.0)]);
        let e = Expr::parse("1/2 * A0 + 2^3", &["x"], &c).unwrap();
        assert_eq!(e.eval(&[0.0]), 10.0);
    }

    #[test]
    fn functions_and_pi() {
        let e = Expr::parse("sin(pi/2) + atan2(1, 1)*4/pi + sqrt(x)", &["x"], &none()).unwrap();
        assert!((e.eval(&[9.0]) - 5.0).abs() < 1e-12);
        let mut ev = e.evaluator();
        assert!((ev.eval(&[16.0]) - 6.0).abs() < 1e-12);
    }

    #[test]
    fn unknown_names_and_syntax_errors_are_located() {
        let err = Expr::parse("2*x + rho", &["x", "y"], &none()).unwrap_err();
        assert_eq!(err.offset, 6);
        assert!(
            err.message.contains("unknown name `rho`"),
            "{}",
            err.message
        );
        let err = Expr::parse("x + sine(y)", &["x", "y"], &none()).unwrap_err();
        assert_eq!(err.offset, 4);
        assert!(err.message.contains("unknown function `sine`"));
        let err = Expr::parse("(x + ", &["x"], &none()).unwrap_err();
        assert!(
            err.message.contains("is not an expression"),
            "{}",
            err.message
        );
        assert!(Expr::parse("  ", &["x"], &none()).is_err());
        assert!(Expr::parse("atan2(x)", &["x"], &none()).is_err());
    }
}
