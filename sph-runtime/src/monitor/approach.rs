//! How a pair that the closest-pair check stops on got there: the rate terms that pulled the
//! two particles together when they first came within a wider *approach* distance.
//!
//! The pair-distance check breaks at `r < b dx` (default `b = 0.01`). By then the pair's
//! own state no longer shows the cause: two particles pulled together by negative pressure
//! (the tensile instability) compress each other once they are that close, their pressures
//! turn positive, and at the failing state pressure pushes them apart while the viscosity,
//! braking their approach, reads as the term that "closes" them (the free disc:
//! pressure −0.126, viscosity +0.135 at 0.0096 dx). A step earlier on the way in the
//! ranking is the cause's: at 0.3, 0.2, 0.1 and 0.05 dx the same run ranks pressure first
//! (closing accelerations 4.34, 1.23, 2.04 and 1.15 against viscosity's −3.26, −0.99, −1.71
//! and −0.50, `sph run scenes/rotating_free_disc.toml` with `monitor.min_pair_distance` at
//! each of those).
//!
//! So at every check the monitor also looks for pairs closer than the approach distance
//! `a = min(APPROACH_FACTOR b, APPROACH_CAP) dx` and records, for each pair the first time
//! it is found there, the step, the time, its distance and closing speed, and the pair's
//! closing-acceleration breakdown ([`Terms::Closing`]) at that state. A record lives while
//! its pair stays within `a` (it is dropped at the first check that finds the two farther
//! apart, or either particle renumbered), so a pair that brushed past once and collapses
//! later reports its second approach. At most [`MAX_RECORDS`] pairs are followed, the
//! closest kept. When the check stops a run (or warns), each offending pair's record is
//! attached to its offender ([`super::Offender::approach`]).
//!
//! Cost: the rows to search come from the momentum pass's closest-neighbour reduction (the
//! rows whose closest neighbour is within `a`), so a check without such a row costs the
//! O(N) scan the pair-distance check already makes; a recorded pair costs one evaluation
//! of the two particles' rate terms, once.

use super::report::{number, read_number, Terms};
use super::terms::{closing_speed, pair_breakdown};
use crate::domain::Domain;
use crate::neighbours::PairList;
use crate::particles::{Kind, Particles};
use crate::scheme::{RateContext, Scheme};
use serde::{Deserialize, Serialize};

/// The approach distance as a multiple of the pair-distance bound.
pub const APPROACH_FACTOR: f64 = 5.0;
/// ... and at most this many particle spacings.
pub const APPROACH_CAP: f64 = 0.5;
/// How many approaching pairs are followed at once (the closest are kept).
pub const MAX_RECORDS: usize = 64;

/// A pair's first check within the approach distance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Approach {
    /// The approach distance `a` (a length, not in spacings).
    pub within: f64,
    /// The particle spacing `dx` (the report gives distances in spacings too).
    pub spacing: f64,
    /// The check that first found the pair within `a`: after this step, at this time.
    pub step: u64,
    #[serde(serialize_with = "number", deserialize_with = "read_number")]
    pub time: f64,
    /// The pair's distance then.
    #[serde(serialize_with = "number", deserialize_with = "read_number")]
    pub distance: f64,
    /// How fast the two approached then, `-(u_j - u_i) . e_ij`.
    #[serde(serialize_with = "number", deserialize_with = "read_number")]
    pub closing_speed: f64,
    /// The closing-acceleration breakdown then ([`Terms::Closing`]).
    pub terms: Terms,
}

/// One followed pair: its particles (storage index and id, the lower id first) and its
/// record.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Followed {
    index: (usize, usize),
    id: (u64, u64),
    record: Approach,
}

/// The pairs followed over a run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Approaches {
    followed: Vec<Followed>,
}

/// What a check knows of the state, for [`Approaches::update`].
pub(crate) struct ApproachInput<'a, const D: usize> {
    pub ctx: &'a RateContext<'a, D>,
    pub scheme: &'a dyn Scheme<D>,
    pub step: u64,
    pub time: f64,
    /// The approach distance `a`.
    pub within: f64,
    pub spacing: f64,
    /// Each pair `(i, j, r)` with `r < a`, `i` the fluid particle (see
    /// [`pairs_within`]).
    pub close: &'a [(usize, usize, f64)],
}

impl Approaches {
    /// Brings the followed pairs up to date at a check: drops those no longer within the
    /// approach distance (or whose particles moved in storage), records each new pair of
    /// `input.close`, and keeps the [`MAX_RECORDS`] closest.
    pub(crate) fn update<const D: usize>(&mut self, input: &ApproachInput<'_, D>) {
        let p = input.ctx.particles;
        let key = |i: usize, j: usize| {
            let (a, b) = (p.id[i], p.id[j]);
            if a <= b {
                ((i, j), (a, b))
            } else {
                ((j, i), (b, a))
            }
        };
        // The closest first; ties by the ids, so the choice never depends on the order
        // the rows were searched in. Only the kept pairs get a record.
        let mut close = input.close.to_vec();
        close.sort_by(|a, b| {
            a.2.total_cmp(&b.2)
                .then(key(a.0, a.1).1.cmp(&key(b.0, b.1).1))
        });
        close.truncate(MAX_RECORDS);
        let mut now = Vec::with_capacity(close.len());
        for (i, j, r) in close {
            let (index, id) = key(i, j);
            let kept = self
                .followed
                .iter()
                .find(|f| f.id == id && f.index == index)
                .map(|f| f.record.clone());
            let record = kept.unwrap_or_else(|| Approach {
                within: input.within,
                spacing: input.spacing,
                step: input.step,
                time: input.time,
                distance: r,
                closing_speed: closing_speed(p, input.ctx.domain, i, j).unwrap_or(0.0),
                terms: pair_breakdown(input.scheme, input.ctx, i, j, "x"),
            });
            now.push(Followed { index, id, record });
        }
        self.followed = now;
    }

    /// Follows the particles to their new storage indices after a renumbering (`index_of`:
    /// index by id); a pair whose particle is gone is dropped.
    pub fn renumber(&mut self, index_of: &std::collections::HashMap<u64, usize>) {
        self.followed
            .retain_mut(|f| match (index_of.get(&f.id.0), index_of.get(&f.id.1)) {
                (Some(&a), Some(&b)) => {
                    f.index = (a, b);
                    true
                }
                _ => false,
            });
    }

    /// The record of the pair of ids `a` and `b`, if it is followed.
    pub fn of(&self, a: u64, b: u64) -> Option<&Approach> {
        let id = (a.min(b), a.max(b));
        self.followed.iter().find(|f| f.id == id).map(|f| &f.record)
    }

    /// Number of pairs followed.
    pub fn len(&self) -> usize {
        self.followed.len()
    }

    /// True when no pair is followed.
    pub fn is_empty(&self) -> bool {
        self.followed.is_empty()
    }
}

/// The approach distance for a pair-distance bound of `fraction` spacings.
pub(crate) fn approach_distance(fraction: f64, spacing: f64) -> f64 {
    (APPROACH_FACTOR * fraction).min(APPROACH_CAP).max(fraction) * spacing
}

/// The pairs `(i, j, r)` with `r = |x_j - x_i| < radius` among the rows `rows`, each once:
/// `i < j`, `i` fluid, `j` owned (a halo copy's pair is its owner's to find); in row order,
/// then column order.
pub(crate) fn pairs_within<const D: usize>(
    p: &Particles<D>,
    pairs: &PairList,
    domain: &Domain<D>,
    radius: f64,
    rows: impl Iterator<Item = usize>,
) -> Vec<(usize, usize, f64)> {
    let owned = p.owned().end;
    let r2 = radius * radius;
    let mut out = Vec::new();
    for i in rows.filter(|&i| p.kind(i) == Kind::Fluid) {
        for &j in pairs.row(i) {
            let j = j as usize;
            if i < j && j < owned {
                let d2 = domain.delta(&p.x[i], &p.x[j]).norm_squared();
                if d2 < r2 {
                    out.push((i, j, d2.sqrt()));
                }
            }
        }
    }
    out
}
