//! What the check hands on: a [`Checked`] scheme, whose parameters, fields, pair
//! definitions, equations, rate terms, effects, conservation claims and time-step limits all
//! have consistent names, shapes, localities and units. Its `Display` is the `checked`
//! stage's listing (`sph explain SCHEME --stage checked`): a line for each parameter, field,
//! pair definition, equation, rate term and limit, each expression with its shape, locality
//! and unit, and the quantities the block conserves.

use super::kernel;
use super::typed::{describe, Typed};
use crate::builtins::{Shape, Storage};
use crate::units::Unit;
use std::fmt;
use syn::{Attribute, Ident, Visibility};

/// A declared parameter.
#[derive(Clone, Debug)]
pub struct ParamInfo {
    pub name: Ident,
    pub shape: Shape,
    pub unit: Option<Unit>,
}

/// A declared field.
#[derive(Clone, Debug)]
pub struct FieldInfo {
    pub name: Ident,
    pub storage: Storage,
    pub shape: Shape,
    pub unit: Option<Unit>,
}

/// `F = expr`, a particle equation.
#[derive(Clone, Debug)]
pub struct Equation {
    pub target: Storage,
    pub expr: Typed,
}

/// One term of `d(F)/dt`.
#[derive(Clone, Debug)]
pub struct RateTerm {
    pub effect: Option<String>,
    pub field: Storage,
    pub expr: Typed,
}

/// True when some term evolves the pressure (`d(p)/dt += ...`, EDAC) instead of an equation
/// of state giving it.
pub fn evolves_pressure(rates: &[RateTerm]) -> bool {
    rates.iter().any(|r| r.field == Storage::P)
}

/// One named effect: the rate terms tagged `effect NAME:`.
#[derive(Clone, Debug)]
pub struct EffectDecl {
    pub name: String,
    /// Declared with `always:`.
    pub always: bool,
}

/// A scheme's effects, in order of first appearance, and the constraints between them.
#[derive(Clone, Debug, Default)]
pub struct Effects {
    pub decls: Vec<EffectDecl>,
    /// Groups (indices into `decls`) of which at most one effect may be on.
    pub exclusive: Vec<Vec<usize>>,
    /// The sets `specialise:` names, if the block has that item.
    pub specialise: Option<Vec<Vec<usize>>>,
}

impl Effects {
    /// The index of effect `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.decls.iter().position(|d| d.name == name)
    }

    /// True when `set` (a bit mask over `decls`) holds two effects of one exclusive group.
    pub fn contradicts(&self, set: u64) -> bool {
        self.exclusive
            .iter()
            .any(|g| g.iter().filter(|&&k| set & (1 << k) != 0).count() > 1)
    }

    /// Every valid effect set made of `fixed` (a bit mask) and any choice of the effects
    /// `free`; `None` for more than 20 free effects (a million sets and more).
    pub fn combinations(&self, fixed: u64, free: &[usize]) -> Option<Vec<u64>> {
        (free.len() <= 20).then(|| {
            (0u64..1 << free.len())
                .map(|bits| {
                    free.iter()
                        .enumerate()
                        .filter(|(b, _)| bits & (1 << b) != 0)
                        .fold(fixed, |m, (_, &k)| m | (1 << k))
                })
                .filter(|&m| !self.contradicts(m))
                .collect()
        })
    }
}

/// A scheme whose names, shapes, localities and units are all consistent.
pub struct Checked {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    pub kernel: kernel::CheckedKernel,
    pub params: Vec<ParamInfo>,
    pub fields: Vec<FieldInfo>,
    pub pairs: Vec<(Ident, Typed)>,
    pub equations: Vec<Equation>,
    pub rates: Vec<RateTerm>,
    /// `after_step x += ...` terms (field `X`), in order.
    pub after_step: Vec<RateTerm>,
    pub effects: Effects,
    /// What the block says its rates conserve (`conserves: momentum;`), which the generated
    /// checks hold it to.
    pub conserves: Vec<Conserved>,
    /// The consistency it claims for some effects (`reproduces: constant(u) in continuity;`).
    pub reproduces: Vec<super::Reproduces>,
    /// The time-step limits the block sets (`limit viscous: nu;`).
    pub limits: Vec<Limit>,
    /// The numbers of space dimensions the block was checked for, in increasing order: the
    /// only ones the emitted scheme can be instantiated in. The units above are the first's.
    pub dimensions: Vec<u8>,
}

/// A quantity a block can say it conserves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Conserved {
    /// Linear momentum: every effect's `d(u)/dt` terms sum to zero over the particles (a
    /// pairwise antisymmetric form), on a periodic set without body force.
    Momentum,
}

impl Conserved {
    pub const ALL: [(&'static str, Conserved); 1] = [("momentum", Conserved::Momentum)];

    /// The name a block writes (from [`Conserved::ALL`]).
    pub fn name(self) -> &'static str {
        Conserved::ALL
            .iter()
            .find(|q| q.1 == self)
            .map_or("", |q| q.0)
    }
}

/// A time-step limit the block sets, and the value it reads.
#[derive(Clone, Debug)]
pub struct Limit {
    pub kind: LimitKind,
    /// A run constant (parameters, `h`, `d`, numbers) in the kind's unit.
    pub expr: Typed,
    /// The parameters it reads: the limit is in force while one active effect reads them all.
    pub params: Vec<String>,
}

/// The time-step limits a block can set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitKind {
    /// The kinematic viscosity of the viscous limit `dt <= C h^2 / nu`, in m^2/s.
    Viscous,
}

impl LimitKind {
    pub const ALL: [(&'static str, LimitKind); 1] = [("viscous", LimitKind::Viscous)];

    /// The unit of the value the limit reads.
    pub fn unit(self) -> Unit {
        match self {
            LimitKind::Viscous => Unit::LENGTH.powi(2) / Unit::TIME,
        }
    }

    /// The name a block writes (from [`LimitKind::ALL`]).
    pub fn name(self) -> &'static str {
        LimitKind::ALL
            .iter()
            .find(|l| l.1 == self)
            .map_or("", |l| l.0)
    }

    /// What the value the limit reads is, for errors.
    pub(super) fn what(self) -> &'static str {
        match self {
            LimitKind::Viscous => "the kinematic viscosity",
        }
    }
}

impl fmt::Display for Checked {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let dims: Vec<String> = self.dimensions.iter().map(|d| format!("{d}D")).collect();
        writeln!(
            f,
            "scheme {} (kernel {}; checked in {}, units shown for {})",
            self.name,
            self.kernel.label(),
            dims.join(", "),
            dims.first().map(String::as_str).unwrap_or("?")
        )?;
        for (k, p) in self.params.iter().enumerate() {
            let unit = p.unit.map(|u| u.to_string()).unwrap_or_else(|| "?".into());
            writeln!(f, "  param#{k} {}: {:?} [{unit}]", p.name, p.shape)?;
        }
        for fi in &self.fields {
            let unit = fi.unit.map(|u| u.to_string()).unwrap_or_else(|| "?".into());
            writeln!(f, "  field {}: {:?} [{unit}]", fi.name, fi.shape)?;
        }
        for (k, (name, t)) in self.pairs.iter().enumerate() {
            writeln!(f, "  pair#{k} {name} = {t}   : {}", describe(t))?;
        }
        for e in &self.equations {
            writeln!(
                f,
                "  {} = {}   : {}",
                e.target.name(),
                e.expr,
                describe(&e.expr)
            )?;
        }
        for r in &self.rates {
            let effect = r.effect.as_deref().unwrap_or("-");
            writeln!(
                f,
                "  [{effect}] d({})/dt += {}   : {}",
                r.field.name(),
                r.expr,
                describe(&r.expr)
            )?;
        }
        for l in &self.limits {
            writeln!(
                f,
                "  limit {} = {}   : {}",
                l.kind.name(),
                l.expr,
                describe(&l.expr)
            )?;
        }
        if !self.conserves.is_empty() {
            let names: Vec<&str> = self.conserves.iter().map(|q| q.name()).collect();
            writeln!(f, "  conserves {}", names.join(", "))?;
        }
        for c in &self.reproduces {
            writeln!(
                f,
                "  reproduces {}({}) in {}",
                c.order.name(),
                c.field,
                c.effects.join(", ")
            )?;
        }
        Ok(())
    }
}
