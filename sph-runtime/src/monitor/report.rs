//! What the monitor reports: the step, time and check, the offending particles (worst first,
//! capped), their positions, field and value, and which rate term drove each of them.
//!
//! A [`MonitorReport`] prints as a few lines of text ([`fmt::Display`]) and serialises (serde)
//! to the same content as structured fields, for `report.json`, and reads back from it (a
//! checkpoint holds the reports). Non-finite numbers, which JSON has no literal for, are
//! written as the strings `"NaN"`, `"inf"` and `"-inf"`.

use crate::particles::Kind;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::borrow::Cow;
use std::fmt;

/// Which check found the breach.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Check {
    /// A position, velocity, density or pressure is NaN or infinite.
    NonFinite,
    /// `|rho / rho0 - 1|` exceeds the density band.
    DensityBand,
    /// A fluid particle is outside the domain's box on a closed side.
    LeftDomain,
    /// Two particles are closer than the allowed fraction of the particle spacing.
    PairDistance,
    /// The total mechanical energy rose above its initial value by more than allowed.
    EnergyGrowth,
    /// The time step taken exceeded the stability limit of the state it started from.
    Cfl,
}

impl Check {
    /// Every check, in a fixed order ([`Self::index`] is the position in it).
    pub const ALL: [Check; 6] = [
        Check::NonFinite,
        Check::DensityBand,
        Check::LeftDomain,
        Check::PairDistance,
        Check::EnergyGrowth,
        Check::Cfl,
    ];

    /// The check's position in [`Self::ALL`] (what ranks send each other).
    pub fn index(self) -> u32 {
        Check::ALL.iter().position(|&c| c == self).unwrap_or(0) as u32
    }

    /// A short name (as in `report.json`).
    pub fn name(self) -> &'static str {
        match self {
            Check::NonFinite => "non_finite",
            Check::DensityBand => "density_band",
            Check::LeftDomain => "left_domain",
            Check::PairDistance => "pair_distance",
            Check::EnergyGrowth => "energy_growth",
            Check::Cfl => "cfl",
        }
    }

    /// A phrase for the report's first line.
    pub fn describe(self) -> &'static str {
        match self {
            Check::NonFinite => "non-finite value",
            Check::DensityBand => "density out of band",
            Check::LeftDomain => "fluid left the domain",
            Check::PairDistance => "particles too close",
            Check::EnergyGrowth => "energy growth",
            Check::Cfl => "time step above the stable limit",
        }
    }
}

impl fmt::Display for Check {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One rate term's contribution to an offender's rate, as the report lists it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Term {
    /// The effect the term belongs to.
    pub effect: String,
    /// The field whose rate it adds to (`rho`, `u`, ...).
    pub field: Cow<'static, str>,
    /// Its value (one component for a scalar rate, `D` for a vector).
    #[serde(serialize_with = "numbers", deserialize_with = "read_numbers")]
    pub value: Vec<f64>,
    /// `|value|` (Euclidean norm for a vector).
    #[serde(serialize_with = "number", deserialize_with = "read_number")]
    pub magnitude: f64,
}

/// Which terms drove an offender, from [`crate::Scheme::contributions`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", content = "terms", rename_all = "snake_case")]
pub enum Terms {
    /// The scheme gives no per-term breakdown (a hand-written scheme, which keeps the
    /// trait's default).
    HandWritten,
    /// A compiled scheme listed no term for this particle (e.g. a wall particle, which has
    /// no rates of its own).
    NoneActive,
    /// The terms, sorted by magnitude within each field, the offender's field first.
    Listed(Vec<Term>),
    /// For a pair found too close: each `d(u)/dt` term's share of the pair's relative
    /// acceleration, `value = a_j - a_i` (the term's rate at the partner minus at the
    /// offender) and `magnitude = -(a_j - a_i) . e_ij` with `e_ij` the unit vector from the
    /// offender to its partner: how hard the term pulls the two together (negative: it
    /// pushes them apart). Sorted by that, the strongest pull first.
    Closing(Vec<Term>),
}

/// One offending particle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Offender {
    /// Storage index.
    pub index: usize,
    /// Global id.
    pub id: u64,
    /// Fluid or wall.
    #[serde(serialize_with = "kind_name", deserialize_with = "read_kind")]
    pub kind: Kind,
    /// Position (at the failing state).
    #[serde(serialize_with = "numbers", deserialize_with = "read_numbers")]
    pub position: Vec<f64>,
    /// The field the check found wrong (`x`, `u`, `rho`, `p`, `energy`).
    pub field: Cow<'static, str>,
    /// Its value: the non-finite component, the density, the distance outside the box, the
    /// pair distance, the energy gained since the reference, or the speed or acceleration
    /// that set the violated limit.
    #[serde(serialize_with = "number", deserialize_with = "read_number")]
    pub value: f64,
    /// For a pair: the id of the other particle.
    pub partner: Option<u64>,
    /// For a pair: how fast the two approach along the line between them,
    /// `-(u_j - u_i) . e_ij` (negative: they are moving apart, so they were closest before
    /// the check and the terms that pull them together now did not bring them there alone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closing_speed: Option<f64>,
    /// The rate terms acting on this particle, at the state named by
    /// [`MonitorReport::terms_at`].
    pub terms: Terms,
    /// For a pair found too close: the first check that found it within the approach
    /// distance, and the terms that pulled it together then ([`super::approach`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub approach: Option<super::approach::Approach>,
}

impl Offender {
    /// The largest term of the rates that move the offender's field ([`rate_fields`]),
    /// falling back to the largest listed, if terms are listed.
    pub fn largest_term(&self) -> Option<&Term> {
        let terms = match &self.terms {
            Terms::Listed(terms) => terms,
            Terms::Closing(terms) => return terms.first(),
            _ => return None,
        };
        // Listed in the order of `rate_fields`, largest first within a field.
        terms
            .iter()
            .find(|t| rate_fields(&self.field).contains(&t.field.as_ref()))
            .or_else(|| terms.first())
    }
}

/// The rates that move a checked field, most direct first: `d(rho)/dt` (then an evolved
/// `d(p)/dt`) for a density, the other way round for a pressure, `d(u)/dt` otherwise
/// (positions, energy and time-step limits change through the velocity).
pub fn rate_fields(field: &str) -> &'static [&'static str] {
    match field {
        "rho" => &["rho", "p"],
        "p" => &["p", "rho"],
        _ => &["u"],
    }
}

/// A breach found by the monitor.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MonitorReport {
    /// The step after which the breach was found.
    pub step: u64,
    /// Simulated time after that step.
    #[serde(serialize_with = "number", deserialize_with = "read_number")]
    pub time: f64,
    /// Which check failed.
    pub check: Check,
    /// True when the run was stopped, false for a warning.
    pub stopped: bool,
    /// The field the check is about (that of the worst offender; `dt` for the CFL check,
    /// `energy` for the energy check).
    pub field: Cow<'static, str>,
    /// The worst value found (the energy's relative growth, the time step, ...).
    #[serde(serialize_with = "number", deserialize_with = "read_number")]
    pub value: f64,
    /// The bound that was broken, in words.
    pub reason: String,
    /// Offending particles, worst first, at most [`super::MonitorConfig::max_listed`].
    pub offenders: Vec<Offender>,
    /// How many particles (or pairs) offended in all.
    pub offending: usize,
    /// Where the per-term breakdown was evaluated.
    pub terms_at: String,
    /// The step of the last state that passed every check ([`crate::Simulation::last_good`]).
    pub last_good_step: u64,
    /// For a warning: how many later checks found the same breach before it cleared (the
    /// warning is recorded once per episode).
    pub repeated: u64,
}

impl MonitorReport {
    /// The report of a rank whose own particles passed when rank `rank` stopped the run of
    /// all ranks by a breach of `check` (that rank's report lists the particles).
    pub fn on_another_rank(
        check: Check,
        rank: usize,
        step: u64,
        time: f64,
        last_good_step: u64,
    ) -> Self {
        Self {
            step,
            time,
            check,
            stopped: true,
            field: Cow::Borrowed("rank"),
            value: rank as f64,
            reason: format!(
                "rank {rank} found a breach of the {} check in its particles (its report lists them); this rank's passed",
                check.name()
            ),
            offenders: Vec::new(),
            offending: 0,
            terms_at: String::new(),
            last_good_step,
            repeated: 0,
        }
    }

    /// Gives each offender its index by its global id (`index_of`, id to storage index): a report of one rank of several, read against
    /// the one-process order. An offender not in `ids` keeps its index.
    pub fn renumber(&mut self, index_of: &std::collections::HashMap<u64, usize>) {
        for o in &mut self.offenders {
            if let Some(&i) = index_of.get(&o.id) {
                o.index = i;
            }
        }
    }

    /// Ids of the listed offenders (and their pair partners).
    pub fn flagged_ids(&self) -> Vec<u64> {
        let mut ids: Vec<u64> = self
            .offenders
            .iter()
            .flat_map(|o| std::iter::once(o.id).chain(o.partner))
            .collect();
        ids.sort_unstable();
        ids.dedup();
        ids
    }
}

impl std::error::Error for MonitorReport {}

/// `v` with `sig` significant digits: plain in `[1e-3, 1e5)`, in exponent form outside.
/// `v` with at least `sig` significant digits, and more where needed so that it never
/// reads the same as `bound` (a value that broke a bound is never shown equal to it).
///
/// ```
/// use sph_runtime::monitor::report::sig_apart;
/// assert_eq!(sig_apart(0.09996, 0.1, 3), "0.09996");
/// assert_eq!(sig_apart(0.05, 0.1, 3), "0.05");
/// ```
pub fn sig_apart(v: f64, bound: f64, digits: usize) -> String {
    let mut d = digits.max(1);
    loop {
        let s = sig(v, d);
        if v == bound || d >= 17 || s != sig(bound, d) {
            return s;
        }
        d += 1;
    }
}

pub fn sig(v: f64, sig: usize) -> String {
    let sig = sig.max(1);
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if (1e-3..1e5).contains(&v.abs()) {
        let digits = (sig as i32 - 1 - v.abs().log10().floor() as i32).max(0) as usize;
        let s = format!("{v:.digits$}");
        return if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s
        };
    }
    format!("{v:.prec$e}", prec = sig - 1)
}

/// A number in a report line: seven significant digits.
fn num(v: f64) -> String {
    sig(v, 7)
}

/// `(a, b)` with short numbers.
fn vector(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|&c| num(c)).collect();
    format!("({})", parts.join(", "))
}

fn kind_word(k: Kind) -> &'static str {
    match k {
        Kind::Fluid => "fluid",
        Kind::Wall => "wall",
    }
}

impl fmt::Display for MonitorReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let verb = if self.stopped { "stopped" } else { "warning" };
        writeln!(
            f,
            "monitor {verb} at step {} (t = {}): {} [{}]",
            self.step,
            num(self.time),
            self.check.describe(),
            self.check
        )?;
        writeln!(f, "  {} = {}: {}", self.field, num(self.value), self.reason)?;
        if self.repeated > 0 {
            writeln!(
                f,
                "  found again at {} later checks before it cleared",
                self.repeated
            )?;
        }
        let hand_written = !self.offenders.is_empty()
            && self.offenders.iter().all(|o| o.terms == Terms::HandWritten);
        if self.offenders.is_empty() {
            writeln!(f, "  no particle to name")?;
        } else if hand_written {
            writeln!(
                f,
                "  {} offending, worst first ({} shown); no per-term breakdown (hand-written scheme):",
                self.offending,
                self.offenders.len(),
            )?;
        } else {
            writeln!(
                f,
                "  {} offending, worst first ({} shown); rate terms at {}:",
                self.offending,
                self.offenders.len(),
                self.terms_at
            )?;
        }
        for o in &self.offenders {
            write!(
                f,
                "    {} particle {} (id {}) at {}: {} = {}",
                kind_word(o.kind),
                o.index,
                o.id,
                vector(&o.position),
                o.field,
                num(o.value)
            )?;
            if let Some(p) = o.partner {
                write!(f, " (with particle id {p})")?;
            }
            writeln!(f)?;
            match o.closing_speed {
                Some(v) if v < 0.0 => writeln!(
                    f,
                    "      the pair is moving apart at {} (it was closer before this check)",
                    num(-v)
                )?,
                Some(v) => writeln!(f, "      the pair is approaching at {}", num(v))?,
                None => {}
            }
            match &o.terms {
                Terms::HandWritten if hand_written => {}
                Terms::HandWritten => {
                    writeln!(f, "      no per-term breakdown (hand-written scheme)")?
                }
                Terms::NoneActive => writeln!(
                    f,
                    "      no per-term breakdown (no active term acts on this particle)"
                )?,
                Terms::Listed(terms) => {
                    if let Some(t) = o.largest_term() {
                        let value = match t.value.as_slice() {
                            [v] => num(*v),
                            v => format!("{} (magnitude {})", vector(v), num(t.magnitude)),
                        };
                        writeln!(
                            f,
                            "      largest term: {} on d({})/dt = {value}",
                            t.effect, t.field
                        )?;
                    }
                    let list: Vec<String> = terms
                        .iter()
                        .map(|t| format!("{} d({})/dt {}", t.effect, t.field, sig(t.magnitude, 4)))
                        .collect();
                    writeln!(f, "      all terms by magnitude: {}", list.join(", "))?;
                }
                Terms::Closing(terms) => {
                    if let Some(t) = terms.first() {
                        writeln!(
                            f,
                            "      {}, relative d(u)/dt = {})",
                            closing_lead(t, "pulling the pair together most"),
                            vector(&t.value)
                        )?;
                    }
                    let list: Vec<String> = terms
                        .iter()
                        .map(|t| format!("{} {}", t.effect, sig(t.magnitude, 4)))
                        .collect();
                    writeln!(
                        f,
                        "      all d(u)/dt terms by closing acceleration (negative: apart): {}",
                        list.join(", ")
                    )?;
                }
            }
            if let Some(a) = &o.approach {
                write_approach(f, a)?;
            }
        }
        write!(f, "  last good state: after step {}", self.last_good_step)
    }
}

/// The lines of a pair's approach record: when it first came within the approach distance
/// and what pulled it together then.
fn write_approach(f: &mut fmt::Formatter<'_>, a: &super::approach::Approach) -> fmt::Result {
    writeln!(
        f,
        "      on its way in: first within {} dx (after step {}, t = {}), at {} dx, approaching at {}",
        sig(a.within / a.spacing, 4),
        a.step,
        num(a.time),
        sig(a.distance / a.spacing, 3),
        num(a.closing_speed)
    )?;
    if let Terms::Closing(terms) = &a.terms {
        if let Some(t) = terms.first() {
            writeln!(
                f,
                "        {})",
                closing_lead(t, "pulling the pair together most then")
            )?;
        }
        let list: Vec<String> = terms
            .iter()
            .map(|t| format!("{} {}", t.effect, sig(t.magnitude, 4)))
            .collect();
        writeln!(f, "        all d(u)/dt terms then: {}", list.join(", "))?;
    }
    Ok(())
}

/// The head of a closing-acceleration line, without its closing parenthesis: the term that
/// pulls the pair together most, or, when no term has a positive closing acceleration, that
/// none does (the pair closes on the speed it already had, against every term).
fn closing_lead(t: &Term, lead: &str) -> String {
    if t.magnitude > 0.0 {
        format!(
            "{lead}: {} (closing acceleration {}",
            t.effect,
            num(t.magnitude)
        )
    } else {
        format!(
            "no term pulls the pair together: it closes on its own momentum (the least opposed: {}, closing acceleration {}",
            t.effect,
            num(t.magnitude)
        )
    }
}

/// A number for JSON: finite as a number, otherwise `"NaN"`, `"inf"` or `"-inf"`.
pub(crate) fn number<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
    if v.is_finite() {
        s.serialize_f64(*v)
    } else if v.is_nan() {
        s.serialize_str("NaN")
    } else if *v > 0.0 {
        s.serialize_str("inf")
    } else {
        s.serialize_str("-inf")
    }
}

fn numbers<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut seq = s.serialize_seq(Some(v.len()))?;
    for x in v {
        seq.serialize_element(&Num(*x))?;
    }
    seq.end()
}

struct Num(f64);

impl Serialize for Num {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        number(&self.0, s)
    }
}

fn kind_name<S: Serializer>(k: &Kind, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(kind_word(*k))
}

/// A number as [`number`] writes it: a float, or one of the strings for the non-finite.
#[derive(Deserialize)]
#[serde(untagged)]
enum Written {
    Float(f64),
    Word(String),
}

impl Written {
    fn value<E: serde::de::Error>(self) -> Result<f64, E> {
        match self {
            Written::Float(v) => Ok(v),
            Written::Word(w) => match w.as_str() {
                "NaN" => Ok(f64::NAN),
                "inf" => Ok(f64::INFINITY),
                "-inf" => Ok(f64::NEG_INFINITY),
                _ => Err(E::custom(format!("`{w}` is not a number"))),
            },
        }
    }
}

pub(crate) fn read_number<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Written::deserialize(d)?.value()
}

fn read_numbers<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    Vec::<Written>::deserialize(d)?
        .into_iter()
        .map(Written::value)
        .collect()
}

fn read_kind<'de, D: Deserializer<'de>>(d: D) -> Result<Kind, D::Error> {
    let word = String::deserialize(d)?;
    match word.as_str() {
        "fluid" => Ok(Kind::Fluid),
        "wall" => Ok(Kind::Wall),
        _ => Err(serde::de::Error::custom(format!(
            "`{word}` is not a particle kind"
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair_report(magnitudes: [f64; 2]) -> String {
        let term = |effect: &str, magnitude: f64| Term {
            effect: effect.into(),
            field: Cow::Borrowed("u"),
            value: vec![magnitude, 0.0],
            magnitude,
        };
        let mut report = MonitorReport::on_another_rank(Check::PairDistance, 0, 7, 0.5, 6);
        report.offenders.push(Offender {
            index: 3,
            id: 3,
            kind: Kind::Fluid,
            position: vec![0.0, 0.0],
            field: Cow::Borrowed("x"),
            value: 1e-5,
            partner: Some(4),
            closing_speed: Some(0.1),
            terms: Terms::Closing(vec![
                term("pressure", magnitudes[0]),
                term("viscosity", magnitudes[1]),
            ]),
            approach: None,
        });
        report.to_string()
    }

    #[test]
    fn a_pair_report_names_the_term_that_pulls_or_says_none_does() {
        let pulled = pair_report([2.0, -1.0]);
        assert!(
            pulled.contains("pulling the pair together most: pressure (closing acceleration 2"),
            "{pulled}"
        );
        // Every term pushes apart: naming the least opposed as "pulling" would mislead.
        let coasting = pair_report([-0.5, -1.0]);
        assert!(
            !coasting.contains("pulling the pair together most"),
            "{coasting}"
        );
        assert!(
            coasting.contains("no term pulls the pair together: it closes on its own momentum (the least opposed: pressure, closing acceleration -0.5"),
            "{coasting}"
        );
    }
}
