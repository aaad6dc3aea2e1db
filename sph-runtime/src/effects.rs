//! Effects: the named groups of terms a scheme is made of, and the set a run switches on.
//!
//! A scheme written with `sph_scheme!` tags each rate term with an effect
//! (`effect viscosity: d(u)/dt += ...`). It may declare some effects *always on*
//! (`always: continuity, pressure;`) and some groups *exclusive* — alternatives of which at
//! most one may be on (`exclusive: viscosity, viscosity_morris;`). A run picks its effects
//! by name with [`EffectTable::select`], which refuses unknown names (suggesting a near miss)
//! and contradicting pairs, and adds the always-on effects.
//!
//! An [`EffectSet`] is a bit set over the scheme's effects in declaration order. The compiled
//! scheme uses it to pick a pass specialised for the set, in which the pair terms, gathers and
//! passes of inactive effects do not exist.

pub use sph_names::suggest;
use std::fmt;

/// What a scheme says about one of its effects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EffectInfo {
    pub name: &'static str,
    /// Cannot be switched off.
    pub always: bool,
    /// Has pair sums (switching it changes the pair passes); otherwise it only adds a
    /// per-particle term, switched at run time at no cost per pair.
    pub pair_level: bool,
    /// Parameters its terms read.
    pub params: &'static [&'static str],
    /// Rates it adds to (`rho`, `u`).
    pub rates: &'static [&'static str],
    /// Reads the body force (gravity).
    pub body_force: bool,
}

/// A scheme's effects and the constraints between them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EffectTable {
    pub effects: &'static [EffectInfo],
    /// Groups of which at most one effect may be on.
    pub exclusive: &'static [&'static [&'static str]],
}

/// A set of effects of one scheme (bit `k` is `EffectTable::effects[k]`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct EffectSet(pub u64);

impl EffectSet {
    /// True when effect number `k` is in the set.
    pub fn contains(self, k: usize) -> bool {
        k < 64 && self.0 & (1 << k) != 0
    }

    /// The set with effect `k` added.
    pub fn with(self, k: usize) -> Self {
        Self(self.0 | (1 << k))
    }

    /// The names of the set's effects, in declaration order.
    pub fn names(self, table: &EffectTable) -> Vec<&'static str> {
        table
            .effects
            .iter()
            .enumerate()
            .filter(|(k, _)| self.contains(*k))
            .map(|(_, e)| e.name)
            .collect()
    }
}

/// Why a list of effect names cannot be switched on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EffectError {
    /// No effect of that name; `valid` lists the scheme's effects.
    Unknown {
        name: String,
        suggestion: Option<&'static str>,
        valid: Vec<&'static str>,
    },
    /// Two effects of one exclusive group.
    Contradiction {
        first: &'static str,
        second: &'static str,
    },
    /// Listed twice.
    Duplicate { name: &'static str },
}

impl fmt::Display for EffectError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EffectError::Unknown {
                name,
                suggestion,
                valid,
            } => {
                write!(f, "unknown effect `{name}`")?;
                if let Some(s) = suggestion {
                    write!(f, "; did you mean `{s}`?")?;
                }
                write!(f, " (this scheme's effects: {})", valid.join(", "))
            }
            EffectError::Contradiction { first, second } => write!(
                f,
                "effects `{first}` and `{second}` contradict each other: they are alternatives for the same term, switch on one of them"
            ),
            EffectError::Duplicate { name } => write!(f, "effect `{name}` is listed twice"),
        }
    }
}

impl std::error::Error for EffectError {}

impl EffectTable {
    /// The index of the effect called `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.effects.iter().position(|e| e.name == name)
    }

    /// The always-on effects.
    pub fn always(&self) -> EffectSet {
        self.effects
            .iter()
            .enumerate()
            .filter(|(_, e)| e.always)
            .fold(EffectSet::default(), |s, (k, _)| s.with(k))
    }

    /// Every effect except the second and later members of each exclusive group: what a
    /// scheme built without naming effects runs.
    pub fn default_set(&self) -> EffectSet {
        let mut set = EffectSet::default();
        for (k, e) in self.effects.iter().enumerate() {
            let later_in_group = self
                .exclusive
                .iter()
                .any(|g| g.iter().skip(1).any(|n| *n == e.name));
            if !later_in_group {
                set = set.with(k);
            }
        }
        set
    }

    /// The set of the named effects plus the always-on ones, or the first problem found.
    pub fn select<S: AsRef<str>>(&self, names: &[S]) -> Result<EffectSet, EffectError> {
        let mut set = EffectSet::default();
        for name in names {
            let name = name.as_ref();
            let Some(k) = self.index(name) else {
                let valid: Vec<&'static str> = self.effects.iter().map(|e| e.name).collect();
                return Err(EffectError::Unknown {
                    name: name.to_owned(),
                    suggestion: suggest(name, valid.iter().copied()),
                    valid,
                });
            };
            if set.contains(k) {
                return Err(EffectError::Duplicate {
                    name: self.effects[k].name,
                });
            }
            set = set.with(k);
        }
        let set = EffectSet(set.0 | self.always().0);
        self.check(set)?;
        Ok(set)
    }

    /// Refuses a set holding two effects of one exclusive group.
    pub fn check(&self, set: EffectSet) -> Result<(), EffectError> {
        for group in self.exclusive {
            let on: Vec<&'static str> = group
                .iter()
                .copied()
                .filter(|n| self.index(n).is_some_and(|k| set.contains(k)))
                .collect();
            if let [first, second, ..] = on[..] {
                return Err(EffectError::Contradiction { first, second });
            }
        }
        Ok(())
    }

    /// True when some effect of `set` reads parameter `param`.
    pub fn param_used(&self, set: EffectSet, param: &str) -> bool {
        self.effects
            .iter()
            .enumerate()
            .any(|(k, e)| set.contains(k) && e.params.contains(&param))
    }

    /// True when one effect of `set` reads every parameter of `params` (any effect, when
    /// `params` is empty): a block's time-step limit (`limit viscous: nu;`) is in force then.
    pub fn params_used_together(&self, set: EffectSet, params: &[&str]) -> bool {
        self.effects
            .iter()
            .enumerate()
            .any(|(k, e)| set.contains(k) && params.iter().all(|p| e.params.contains(p)))
    }

    /// The effects (of any set) that read parameter `param`.
    pub fn users_of(&self, param: &str) -> Vec<&'static str> {
        self.effects
            .iter()
            .filter(|e| e.params.contains(&param))
            .map(|e| e.name)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: EffectTable = EffectTable {
        effects: &[
            EffectInfo {
                name: "pressure",
                always: true,
                pair_level: true,
                params: &["c0"],
                rates: &["u"],
                body_force: false,
            },
            EffectInfo {
                name: "viscosity",
                always: false,
                pair_level: true,
                params: &["nu"],
                rates: &["u"],
                body_force: false,
            },
            EffectInfo {
                name: "viscosity_morris",
                always: false,
                pair_level: true,
                params: &["nu"],
                rates: &["u"],
                body_force: false,
            },
            EffectInfo {
                name: "gravity",
                always: false,
                pair_level: false,
                params: &[],
                rates: &["u"],
                body_force: true,
            },
        ],
        exclusive: &[&["viscosity", "viscosity_morris"]],
    };

    #[test]
    fn select_adds_the_always_on_effects() {
        let s = TABLE.select(&["gravity"]).unwrap();
        assert_eq!(s.names(&TABLE), ["pressure", "gravity"]);
    }

    #[test]
    fn a_near_miss_gets_a_suggestion_and_the_list() {
        let e = TABLE.select(&["viscosty"]).unwrap_err();
        let text = e.to_string();
        assert!(text.contains("did you mean `viscosity`?"), "{text}");
        assert!(
            text.contains("pressure, viscosity, viscosity_morris, gravity"),
            "{text}"
        );
        let e = TABLE.select(&["surface_tension"]).unwrap_err();
        assert!(!e.to_string().contains("did you mean"), "{e}");
    }

    #[test]
    fn alternatives_contradict() {
        let e = TABLE
            .select(&["viscosity", "viscosity_morris"])
            .unwrap_err();
        assert_eq!(
            e,
            EffectError::Contradiction {
                first: "viscosity",
                second: "viscosity_morris"
            }
        );
        assert!(matches!(
            TABLE.select(&["gravity", "gravity"]),
            Err(EffectError::Duplicate { name: "gravity" })
        ));
    }

    #[test]
    fn the_default_set_takes_the_first_of_each_group() {
        assert_eq!(
            TABLE.default_set().names(&TABLE),
            ["pressure", "viscosity", "gravity"]
        );
        assert!(TABLE.param_used(TABLE.default_set(), "nu"));
        assert!(!TABLE.param_used(TABLE.select(&["gravity"]).unwrap(), "nu"));
        assert_eq!(TABLE.users_of("nu"), ["viscosity", "viscosity_morris"]);
    }

    #[test]
    fn a_limit_is_in_force_when_one_effect_reads_all_its_parameters() {
        let on = TABLE.default_set();
        assert!(TABLE.params_used_together(on, &["nu"]));
        // `c0` and `nu` are each read, but by different effects.
        assert!(!TABLE.params_used_together(on, &["c0", "nu"]));
        assert!(TABLE.params_used_together(on, &[]));
        let off = TABLE.select(&["gravity"]).unwrap();
        assert!(!TABLE.params_used_together(off, &["nu"]));
    }
}
