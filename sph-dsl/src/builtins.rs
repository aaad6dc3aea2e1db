//! The names the language knows before a scheme declares any: per-particle fields with
//! runtime storage, pair terms (a registry with dependencies), constants and functions.

use crate::units::Unit;

/// Shape of a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    Scalar,
    Vector,
    /// A `D x D` matrix (`outer(a, b)`, sums of them, `inverse(M)`).
    Matrix,
}

impl Shape {
    pub fn name(self) -> &'static str {
        match self {
            Shape::Scalar => "a scalar",
            Shape::Vector => "a vector",
            Shape::Matrix => "a matrix",
        }
    }
}

/// Which particle a value belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Locality {
    /// Literals, parameters, `h`.
    Const,
    /// Particle `i` (the row).
    I,
    /// Neighbour `j` (the column).
    J,
    /// The pair `ij`.
    Pair,
}

impl Locality {
    /// The locality of a value computed from values of localities `self` and `o`.
    pub fn join(self, o: Locality) -> Locality {
        use Locality::*;
        match (self, o) {
            (Const, l) | (l, Const) => l,
            (I, I) => I,
            (J, J) => J,
            _ => Pair,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Locality::Const => "const",
            Locality::I => "i",
            Locality::J => "j",
            Locality::Pair => "ij",
        }
    }
}

/// Per-particle storage the runtime provides.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Storage {
    /// Density `rho` (declared by the scheme).
    Rho,
    /// Pressure `p` (declared by the scheme).
    P,
    /// Velocity `u` (declared by the scheme).
    U,
    /// Position `x` (built in).
    X,
    /// Volume `V = m / rho` (built in).
    V,
    /// Mass `m` (built in).
    M,
    /// Velocity shown to viscous terms: `u` for fluid, the wall model's ghost velocity for walls.
    Ug,
    /// 1 for fluid particles, 0 for walls.
    Fluid,
    /// The free-surface class the runtime detects after a step (`sph_runtime::free_surface`):
    /// 0 interior, 1 near the surface, 2 on it. Read only by `after_step` updates.
    Surface,
    /// The outward unit normal of the free surface (zero where there is no direction), from
    /// the same detection. Read only by `after_step` updates.
    SurfaceNormal,
    /// A field the scheme declares beyond `rho`, `p`, `u`, defined by an equation with sums
    /// (a renormalised gradient) and stored per particle in the runtime's auxiliary columns.
    Aux(AuxName),
}

/// The name of an auxiliary field, held inline so that [`Storage`] stays `Copy` without
/// leaking or interning strings (an editor expands a block on every keystroke).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct AuxName {
    len: u8,
    bytes: [u8; AuxName::MAX],
}

impl AuxName {
    /// The longest name an auxiliary field may have, in bytes.
    pub const MAX: usize = 47;

    /// `name` held inline; `None` when it is longer than [`AuxName::MAX`].
    pub fn new(name: &str) -> Option<AuxName> {
        let mut bytes = [0u8; AuxName::MAX];
        bytes
            .get_mut(..name.len())?
            .copy_from_slice(name.as_bytes());
        Some(AuxName {
            len: name.len() as u8,
            bytes,
        })
    }

    pub fn as_str(&self) -> &str {
        std::str::from_utf8(&self.bytes[..self.len as usize]).expect("built from a str")
    }
}

impl std::fmt::Debug for AuxName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:?}", self.as_str())
    }
}

impl std::fmt::Display for AuxName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Storage {
    /// Fields a scheme may declare (the runtime stores them), with their shapes.
    pub const DECLARABLE: [(&'static str, Storage, Shape); 3] = [
        ("rho", Storage::Rho, Shape::Scalar),
        ("p", Storage::P, Shape::Scalar),
        ("u", Storage::U, Shape::Vector),
    ];

    /// Built-in fields: name, storage, shape, unit in `dim` space dimensions. A volume is
    /// `m^dim` and a mass `kg m^(dim - 3)` (in 2D, per metre of depth), so that a density is
    /// `kg/m^3` in every dimension.
    pub fn builtin(dim: u8) -> [(&'static str, Storage, Shape, Unit); 7] {
        let (l, m, t) = (Unit::LENGTH, Unit::MASS, Unit::TIME);
        let d = dim as i32;
        [
            ("x", Storage::X, Shape::Vector, l),
            ("V", Storage::V, Shape::Scalar, l.powi(d)),
            ("m", Storage::M, Shape::Scalar, m * l.powi(d - 3)),
            ("ug", Storage::Ug, Shape::Vector, l / t),
            ("fluid", Storage::Fluid, Shape::Scalar, Unit::ONE),
            ("surface", Storage::Surface, Shape::Scalar, Unit::ONE),
            ("normal", Storage::SurfaceNormal, Shape::Vector, Unit::ONE),
        ]
    }

    /// True for the fields the runtime computes after a step only (the free surface).
    pub fn after_step_only(&self) -> bool {
        matches!(self, Storage::Surface | Storage::SurfaceNormal)
    }

    pub fn name(&self) -> &str {
        match self {
            Storage::Rho => "rho",
            Storage::P => "p",
            Storage::U => "u",
            Storage::X => "x",
            Storage::V => "V",
            Storage::M => "m",
            Storage::Ug => "ug",
            Storage::Fluid => "fluid",
            Storage::Surface => "surface",
            Storage::SurfaceNormal => "normal",
            Storage::Aux(name) => name.as_str(),
        }
    }
}

/// Values of the whole step, known only after it, and the run's constants: what an
/// `after_step` update may read (all four) and a rate term may read (`dp` and `W_dp`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Global {
    /// The step just taken, `dt`.
    Dt,
    /// The largest fluid speed after the step, `u_max`.
    UMax,
    /// The initial particle spacing, `dp`.
    Dp,
    /// The kernel at the particle spacing, `W_dp = W(dp)`.
    WDp,
}

impl Global {
    /// Name, value, unit in `dim` space dimensions (`W_dp` is `m^-dim`).
    pub fn registry(dim: u8) -> [(&'static str, Global, Unit); 4] {
        let (l, t) = (Unit::LENGTH, Unit::TIME);
        [
            ("dt", Global::Dt, t),
            ("u_max", Global::UMax, l / t),
            ("dp", Global::Dp, l),
            ("W_dp", Global::WDp, l.powi(-(dim as i32))),
        ]
    }

    pub fn name(self) -> &'static str {
        Self::registry(2)
            .iter()
            .find(|g| g.1 == self)
            .map(|g| g.0)
            .unwrap_or("?")
    }
}

/// Built-in pair terms (`_ij`), each declared once with the terms it is computed from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum PairTerm {
    /// `dx_ij = x_j - x_i` (minimum image).
    Dx,
    /// `r2_ij = |dx_ij|^2`.
    R2,
    /// `r_ij = |dx_ij|`.
    R,
    /// `W_ij = W(r_ij)`.
    W,
    /// `F_ij = -(1/r) dW/dr` (internal: `gradW_ij = F_ij dx_ij`).
    F,
    /// `gradW_ij = grad_i W(x_i - x_j)`.
    GradW,
}

impl PairTerm {
    /// The registry: name, term, shape, unit in `dim` space dimensions (`W` is `m^-dim`),
    /// inputs.
    pub fn registry(dim: u8) -> [(&'static str, PairTerm, Shape, Unit, &'static [PairTerm]); 5] {
        let l = Unit::LENGTH;
        let d = dim as i32;
        [
            ("dx_ij", PairTerm::Dx, Shape::Vector, l, &[]),
            (
                "r2_ij",
                PairTerm::R2,
                Shape::Scalar,
                l.powi(2),
                &[PairTerm::Dx],
            ),
            ("r_ij", PairTerm::R, Shape::Scalar, l, &[PairTerm::R2]),
            (
                "W_ij",
                PairTerm::W,
                Shape::Scalar,
                l.powi(-d),
                &[PairTerm::R2],
            ),
            (
                "gradW_ij",
                PairTerm::GradW,
                Shape::Vector,
                l.powi(-d - 1),
                &[PairTerm::Dx, PairTerm::F],
            ),
        ]
    }

    /// The terms this one is computed from (`F` needs `r2`).
    pub fn inputs(self) -> &'static [PairTerm] {
        match self {
            PairTerm::F => &[PairTerm::R2],
            // Names and inputs are the same in every dimension; only the units differ.
            t => Self::registry(2)
                .iter()
                .find(|e| e.1 == t)
                .map(|e| e.4)
                .unwrap_or(&[]),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            PairTerm::F => "F_ij",
            t => Self::registry(2)
                .iter()
                .find(|e| e.1 == t)
                .map(|e| e.0)
                .unwrap_or("?"),
        }
    }
}

/// Built-in functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Func {
    Dot,
    Norm,
    Sqrt,
    Exp,
    /// Natural logarithm.
    Ln,
    Tanh,
    /// `sign(x)`: 1, -1, or 0 at 0 (unlike `f64::signum`).
    Sign,
    /// `clamp(x, lo, hi)` = `min(max(x, lo), hi)`.
    Clamp,
    Abs,
    Min,
    Max,
    /// `pow(x, n)`: an integer literal `n` in -16..=16 is exact repeated multiplication
    /// (`Node::Pow`); any other exponent is `powf`, a `Call(Pow, [x, n])` node.
    Pow,
    Select,
    SumJ,
    Outer,
    Inverse,
}

impl Func {
    pub const ALL: [(&'static str, Func, usize); 16] = [
        ("dot", Func::Dot, 2),
        ("norm", Func::Norm, 1),
        ("sqrt", Func::Sqrt, 1),
        ("exp", Func::Exp, 1),
        ("ln", Func::Ln, 1),
        ("tanh", Func::Tanh, 1),
        ("sign", Func::Sign, 1),
        ("clamp", Func::Clamp, 3),
        ("abs", Func::Abs, 1),
        ("min", Func::Min, 2),
        ("max", Func::Max, 2),
        ("pow", Func::Pow, 2),
        ("select", Func::Select, 3),
        ("sum_j", Func::SumJ, 1),
        ("outer", Func::Outer, 2),
        ("inverse", Func::Inverse, 1),
    ];

    pub fn lookup(name: &str) -> Option<(Func, usize)> {
        Self::ALL.iter().find(|f| f.0 == name).map(|f| (f.1, f.2))
    }

    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|f| f.1 == self)
            .map(|f| f.0)
            .unwrap_or("?")
    }
}
