//! Expressions in scene files: initial fields such as `pressure = "rho0 * g * (H - y)"`.
//!
//! An expression is arithmetic (`+ - * / ^`, unary minus, parentheses) over numbers, the
//! variables a field allows (`x`, `y`, and `t` where time makes sense), the scene's
//! constants, `pi`, and the functions `sin cos tan asin acos atan atan2 sinh cosh tanh exp ln
//! log10 sqrt abs floor ceil min max pow`. Every number is a float: `1/2` is `0.5`.
//!
//! The `evalexpr` crate parses; its tree is then compiled once into a small tree of `f64`
//! operations with the constants folded in, which evaluates in tens of nanoseconds (a moving
//! wall's velocity is evaluated at every wall particle several times a step).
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

use evalexpr::{DefaultNumericTypes, Node, Operator, Value};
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

type Unary = fn(f64) -> f64;
type Binary = fn(f64, f64) -> f64;

/// One-argument functions by name.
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

/// Two-argument functions by name (and the binary operators).
const BINARY: [(&str, Binary); 4] = [
    ("atan2", f64::atan2),
    ("min", f64::min),
    ("max", f64::max),
    ("pow", f64::powf),
];

/// The compiled expression.
#[derive(Clone, Debug)]
enum Op {
    Const(f64),
    Var(usize),
    Neg(Box<Op>),
    Unary(Unary, Box<Op>),
    Binary(Binary, Box<Op>, Box<Op>),
}

impl Op {
    fn eval(&self, v: &[f64]) -> f64 {
        match self {
            Op::Const(c) => *c,
            Op::Var(k) => v.get(*k).copied().unwrap_or(f64::NAN),
            Op::Neg(a) => -a.eval(v),
            Op::Unary(f, a) => f(a.eval(v)),
            Op::Binary(f, a, b) => f(a.eval(v), b.eval(v)),
        }
    }
}

/// A parsed, checked expression of the variables it was parsed with.
#[derive(Clone, Debug)]
pub struct Expr {
    source: String,
    op: Op,
    reads: Vec<bool>,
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

/// Compiles evalexpr's tree, resolving names (variables by index, constants by value).
struct Compiler<'a> {
    text: &'a str,
    variables: &'a [&'a str],
    constants: &'a BTreeMap<String, f64>,
    reads: Vec<bool>,
}

impl Compiler<'_> {
    fn error(&self, at: usize, message: String) -> ExprError {
        ExprError {
            offset: at,
            message,
        }
    }

    fn known(&self) -> String {
        let mut names: Vec<&str> = self.variables.to_vec();
        names.extend(self.constants.keys().map(String::as_str));
        names.push("pi");
        names.join(", ")
    }

    fn children<const N: usize>(&mut self, node: &Node) -> Result<[Box<Op>; N], ExprError> {
        let c = node.children();
        if c.len() != N {
            return Err(self.error(
                0,
                format!(
                    "`{}`: an operator has the wrong number of operands",
                    self.text
                ),
            ));
        }
        let mut out: Vec<Box<Op>> = Vec::with_capacity(N);
        for child in c {
            out.push(Box::new(self.compile(child)?));
        }
        Ok(out.try_into().unwrap_or_else(|_| unreachable!()))
    }

    fn compile(&mut self, node: &Node) -> Result<Op, ExprError> {
        let binary = |f: Binary| f;
        let op = match node.operator() {
            Operator::RootNode => {
                let [a] = self.children::<1>(node)?;
                *a
            }
            Operator::Add => self.binary(node, binary(|a, b| a + b))?,
            Operator::Sub => self.binary(node, binary(|a, b| a - b))?,
            Operator::Mul => self.binary(node, binary(|a, b| a * b))?,
            Operator::Div => self.binary(node, binary(|a, b| a / b))?,
            Operator::Mod => self.binary(node, binary(|a, b| a % b))?,
            Operator::Exp => self.binary(node, f64::powf)?,
            Operator::Neg => {
                let [a] = self.children::<1>(node)?;
                Op::Neg(a)
            }
            Operator::Const { value } => match value {
                Value::Float(f) => Op::Const(*f),
                Value::Int(i) => Op::Const(*i as f64),
                other => {
                    return Err(self.error(0, format!("`{}`: `{other}` is not a number", self.text)))
                }
            },
            Operator::VariableIdentifierRead { identifier } => {
                let name = identifier.as_str();
                if let Some(k) = self.variables.iter().position(|v| *v == name) {
                    self.reads[k] = true;
                    Op::Var(k)
                } else if let Some(c) = self.constants.get(name) {
                    Op::Const(*c)
                } else if name == "pi" {
                    Op::Const(std::f64::consts::PI)
                } else {
                    return Err(self.error(
                        word_offset(self.text, name),
                        format!(
                            "unknown name `{name}` in `{}` (known here: {}; constants go in the scene's `constants`)",
                            self.text,
                            self.known()
                        ),
                    ));
                }
            }
            Operator::FunctionIdentifier { identifier } => {
                let name = identifier.as_str();
                // The argument list is a parenthesised node: one expression, or a tuple.
                let mut arg = node;
                while arg.children().len() == 1
                    && matches!(arg.children()[0].operator(), Operator::RootNode)
                {
                    arg = &arg.children()[0];
                }
                let args = arg.children();
                let tuple = args.len() == 1 && matches!(args[0].operator(), Operator::Tuple);
                let unary = UNARY.iter().find(|f| f.0 == name).map(|f| f.1);
                let two = BINARY.iter().find(|f| f.0 == name).map(|f| f.1);
                match (unary, two, tuple) {
                    (Some(f), _, false) => {
                        let [a] = self.children::<1>(node)?;
                        Op::Unary(f, a)
                    }
                    (_, Some(f), true) => {
                        let [a, b] = self.children::<2>(&args[0])?;
                        Op::Binary(f, a, b)
                    }
                    (None, None, _) => {
                        let names: Vec<&str> = UNARY
                            .iter()
                            .map(|f| f.0)
                            .chain(BINARY.iter().map(|f| f.0))
                            .collect();
                        return Err(self.error(
                            word_offset(self.text, name),
                            format!(
                                "unknown function `{name}` in `{}` (functions: {})",
                                self.text,
                                names.join(" ")
                            ),
                        ));
                    }
                    _ => {
                        return Err(self.error(
                            word_offset(self.text, name),
                            format!(
                                "`{name}` takes {} in `{}`",
                                if unary.is_some() {
                                    "one argument"
                                } else {
                                    "two arguments"
                                },
                                self.text
                            ),
                        ))
                    }
                }
            }
            other => {
                return Err(self.error(
                    0,
                    format!(
                        "`{}`: `{other}` has no place in an expression of numbers",
                        self.text
                    ),
                ))
            }
        };
        Ok(op)
    }

    fn binary(&mut self, node: &Node, f: Binary) -> Result<Op, ExprError> {
        let [a, b] = self.children::<2>(node)?;
        Ok(Op::Binary(f, a, b))
    }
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
        let tree =
            evalexpr::build_operator_tree::<DefaultNumericTypes>(text).map_err(|e| ExprError {
                offset: 0,
                message: format!("`{text}` is not an expression: {e}"),
            })?;
        let mut compiler = Compiler {
            text,
            variables,
            constants,
            reads: vec![false; variables.len()],
        };
        let op = compiler.compile(&tree)?;
        Ok(Expr {
            source: text.to_owned(),
            op,
            reads: compiler.reads,
        })
    }

    /// The expression's text as written.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// True when the expression reads the variable number `k` (in the order given to
    /// [`Expr::parse`]).
    pub fn reads(&self, k: usize) -> bool {
        self.reads.get(k).copied().unwrap_or(false)
    }

    /// The value at `values` of the variables (in the order given to [`Expr::parse`]).
    pub fn eval(&self, values: &[f64]) -> f64 {
        self.op.eval(values)
    }
}
