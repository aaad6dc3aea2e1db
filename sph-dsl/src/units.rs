//! Physical units as exponents of length, mass and time.
//!
//! A unit is written `kg/m^3`, `m^2/s`, `Pa`, `1` (dimensionless): factors separated by `*` or
//! `/`, each `/` dividing by the next factor only, each factor a symbol with an optional
//! integer power. Symbols: `m`, `kg`, `s`, and the derived `Pa = kg m^-1 s^-2`,
//! `N = kg m s^-2`, `J = kg m^2 s^-2`, `W = kg m^2 s^-3`. The units of the built-in values
//! depend on the number of space dimensions `d` the block is checked in (`crate::check`
//! runs once per dimension): a volume `V` is `m^d` and a kernel `W` is `m^-d`.
//!
//! An exponent is an `i8`. `*`, `/` and [`Unit::powi`] are for units known to stay in range
//! (the built-in ones); a unit a block writes or computes goes through [`Unit::checked_mul`],
//! [`Unit::checked_div`] and [`Unit::checked_powi`], which give `None` where an exponent would
//! leave `-128..=127` (the check reports `UNIT_OVERFLOW`).

use std::fmt;
use std::ops::{Div, Mul};

/// Exponents of (metre, kilogram, second).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Unit(pub [i8; 3]);

impl Unit {
    pub const ONE: Unit = Unit([0, 0, 0]);
    pub const LENGTH: Unit = Unit([1, 0, 0]);
    pub const MASS: Unit = Unit([0, 1, 0]);
    pub const TIME: Unit = Unit([0, 0, 1]);

    /// The unit of a base or derived symbol.
    pub fn symbol(s: &str) -> Option<Unit> {
        Some(match s {
            "m" => Unit([1, 0, 0]),
            "kg" => Unit([0, 1, 0]),
            "s" => Unit([0, 0, 1]),
            "Pa" => Unit([-1, 1, -2]),
            "N" => Unit([1, 1, -2]),
            "J" => Unit([2, 1, -2]),
            "W" => Unit([2, 1, -3]),
            _ => return None,
        })
    }

    /// This unit to an integer power.
    pub fn powi(self, n: i32) -> Unit {
        Unit(self.0.map(|e| (e as i32 * n) as i8))
    }

    /// The square root, if every exponent is even.
    pub fn sqrt(self) -> Option<Unit> {
        self.0
            .iter()
            .all(|e| e % 2 == 0)
            .then(|| Unit(self.0.map(|e| e / 2)))
    }

    /// True for a dimensionless unit.
    pub fn is_one(self) -> bool {
        self == Unit::ONE
    }

    /// `self * o`, `None` when an exponent overflows.
    pub fn checked_mul(self, o: Unit) -> Option<Unit> {
        Unit::from_exponents([0, 1, 2].map(|k| self.0[k] as i32 + o.0[k] as i32))
    }

    /// `self / o`, `None` when an exponent overflows.
    pub fn checked_div(self, o: Unit) -> Option<Unit> {
        Unit::from_exponents([0, 1, 2].map(|k| self.0[k] as i32 - o.0[k] as i32))
    }

    /// `self^n`, `None` when an exponent overflows.
    pub fn checked_powi(self, n: i32) -> Option<Unit> {
        Unit::from_exponents([0, 1, 2].map(|k| (self.0[k] as i32).saturating_mul(n)))
    }

    /// Exponents of (metre, kilogram, second) as computed, `None` when one leaves the range a
    /// [`Unit`] can hold.
    fn from_exponents(e: [i32; 3]) -> Option<Unit> {
        let mut out = [0i8; 3];
        for (o, v) in out.iter_mut().zip(e) {
            *o = i8::try_from(v).ok()?;
        }
        Some(Unit(out))
    }
}

/// The error for a unit that [`Unit::checked_mul`], [`Unit::checked_div`] or
/// [`Unit::checked_powi`] could not hold.
pub(crate) const UNIT_OVERFLOW: &str =
    "unit out of range: an exponent of `m`, `kg` or `s` exceeds 127";

/// The largest integer power `pow` computes by repeated multiplication (exact, any unit);
/// other exponents go through `powf` and need a dimensionless base.
pub const MAX_INTEGER_POWER: i32 = 16;

/// The exponent `v` as an integer power `pow` multiplies out, if it is one.
pub fn integer_power(v: f64) -> Option<i32> {
    (v.fract() == 0.0 && v.abs() <= MAX_INTEGER_POWER as f64).then_some(v as i32)
}

impl Mul for Unit {
    type Output = Unit;
    fn mul(self, o: Unit) -> Unit {
        Unit([self.0[0] + o.0[0], self.0[1] + o.0[1], self.0[2] + o.0[2]])
    }
}

impl Div for Unit {
    type Output = Unit;
    fn div(self, o: Unit) -> Unit {
        Unit([self.0[0] - o.0[0], self.0[1] - o.0[1], self.0[2] - o.0[2]])
    }
}

impl fmt::Display for Unit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_one() {
            return write!(f, "1");
        }
        let mut parts = Vec::new();
        for (sym, e) in [("kg", self.0[1]), ("m", self.0[0]), ("s", self.0[2])] {
            match e {
                0 => {}
                1 => parts.push(sym.to_string()),
                e => parts.push(format!("{sym}^{e}")),
            }
        }
        write!(f, "{}", parts.join(" "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_units_compose() {
        let kg = Unit::MASS;
        let m = Unit::LENGTH;
        let s = Unit::TIME;
        assert_eq!(Unit::symbol("Pa").unwrap(), kg / m / s.powi(2));
        assert_eq!((kg / m.powi(3)).to_string(), "kg m^-3");
        assert_eq!((m.powi(2) / s).sqrt(), None);
        assert_eq!((m.powi(2) / s.powi(2)).sqrt(), Some(m / s));
        assert_eq!(Unit::ONE.to_string(), "1");
    }

    #[test]
    fn checked_arithmetic_refuses_overflow() {
        let m = Unit::LENGTH;
        assert_eq!(m.checked_powi(127), Some(Unit([127, 0, 0])));
        assert_eq!(m.checked_powi(128), None);
        assert_eq!(m.checked_powi(i32::MAX), None);
        assert_eq!(Unit([127, 0, 0]).checked_mul(m), None);
        assert_eq!(Unit([-128, 0, 0]).checked_div(m), None);
        assert_eq!(m.checked_div(Unit::TIME), Some(m / Unit::TIME));
    }
}
