//! The run-time monitor: checks the state every `K` steps and stops the run (or warns) with a
//! report saying what went wrong, where and why.
//!
//! | check | file | what | why |
//! | --- | --- | --- | --- |
//! | non-finite values | [`finite`] | NaN/infinity in `x`, `u`, `p`, `rho` (owned particles) | nothing after it means anything: always stops, even when set to warn |
//! | density band | [`density`] | `|rho/rho0 - 1| <= density_band` (default 0.2) | WCSPH assumes small density variations |
//! | leaving the domain | [`domain_exit`] | fluid inside the box on its closed sides (walls included) | a particle outside has gone through a wall |
//! | pair distance | [`pair_distance`] | no pair closer than `min_pair_distance` × spacing (on by default at 0.01; the report follows the pairs within 5× the bound, [`approach`]) | clumping (tensile instability), wall penetration |
//! | energy growth | [`energy_growth`] | total mechanical energy at most `(1 + max_energy_growth)` × its reference (off by default) | dissipative schemes only lose energy |
//! | CFL | [`cfl`] | every step's `dt` within the stability limit of the state it started from | a fixed `dt` outgrows the limit when the flow speeds up |
//!
//! On a breach the [`MonitorReport`] names the step, time and check, the offending particles
//! (all of them counted, the worst [`MonitorConfig::max_listed`] listed) with their positions,
//! field and value, and for each the rate terms acting on it, largest first, from
//! [`crate::Scheme::contributions`] evaluated at the failing state (the state that broke the
//! bound: its largest term is the one that blew up). With [`Action::Stop`] the step returns
//! the report as its error; with [`Action::Warn`] the report is recorded
//! ([`Monitor::reports`]) once per episode (a check failing at consecutive checks warns once,
//! counting the repeats) and the run goes on.
//!
//! Cost per check: one pass over the particles per check switched on; for the pair
//! distance, a search of the rows whose closest neighbour (from the momentum pass's
//! reduction) is within the approach distance, or of the whole pair list for a scheme
//! without the reduction; the monitor also keeps a copy of the last state that passed
//! ([`crate::Simulation::last_good`]). With `every = K` the CFL check still sees every step
//! (the worst one since the last check is reported).

pub mod approach;
pub mod cfl;
pub mod density;
pub mod domain_exit;
pub mod energy_growth;
mod finding;
pub mod finite;
pub mod pair_distance;
pub mod report;
pub mod terms;

pub use cfl::{CflViolation, Limit, LimitInputs};
pub use report::{Check, MonitorReport, Offender, Term, Terms};

use crate::body_force::BodyForce;
use crate::energy::Potential;
use crate::force_field::ForceField;
use crate::particles::Particles;
use crate::scheme::{RateContext, Scheme};
use crate::vector::Vector;
use domain_exit::Bounds;
use energy_growth::EnergyReference;
use finding::Finding;

/// What a breach does.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Action {
    /// The step returns the report as its error.
    #[default]
    Stop,
    /// The report is recorded and the run goes on (non-finite values stop regardless).
    Warn,
}

/// Which box fluid particles must stay in.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum DomainCheck<const D: usize> {
    /// Not checked.
    Off,
    /// The simulation's [`crate::Domain`] on its closed axes.
    #[default]
    Domain,
    /// This box; an infinite bound leaves a side open (the top of a tank).
    Box { min: Vector<D>, max: Vector<D> },
}

/// The default bound of the closest-pair check, in particle spacings: the shipped scenes
/// stay above it (closest, the dam break's surge tongue: 0.020 dx; measured in the README),
/// clumps of the tensile instability fall below it (the free disc: 0.0002 dx).
pub const DEFAULT_MIN_PAIR_DISTANCE: f64 = 0.01;

/// What the monitor checks and how often.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MonitorConfig<const D: usize> {
    /// Check after every `every`-th step (at least 1).
    pub every: u64,
    pub action: Action,
    /// Largest allowed `|rho/rho0 - 1|`.
    pub density_band: f64,
    /// Where fluid must stay.
    pub domain: DomainCheck<D>,
    /// Smallest allowed pair distance, as a fraction of the particle spacing (e.g. 0.2).
    pub min_pair_distance: Option<f64>,
    /// Largest allowed relative rise of the total mechanical energy (e.g. 0.01).
    pub max_energy_growth: Option<f64>,
    /// Check each step's `dt` against the stability limit.
    pub cfl: bool,
    /// How many offenders a report lists (all are counted).
    pub max_listed: usize,
}

impl<const D: usize> Default for MonitorConfig<D> {
    /// Every step, stop; density band 0.2, the domain, the closest pair (0.01 dx, from the
    /// momentum pass's reduction) and the CFL limit checked; energy not checked; 10
    /// offenders listed.
    fn default() -> Self {
        Self {
            every: 1,
            action: Action::Stop,
            density_band: 0.2,
            domain: DomainCheck::Domain,
            min_pair_distance: Some(DEFAULT_MIN_PAIR_DISTANCE),
            max_energy_growth: None,
            cfl: true,
            max_listed: 10,
        }
    }
}

impl<const D: usize> MonitorConfig<D> {
    /// True when the check is due after step `step`.
    #[allow(clippy::manual_is_multiple_of)] // `is_multiple_of` is newer than the MSRV (1.83)
    pub fn due(&self, step: u64) -> bool {
        step % self.every.max(1) == 0
    }
}

/// What a check looks at: the state (as the scheme sees it, for the per-term breakdown) and
/// what the bounds depend on.
pub struct CheckInput<'a, const D: usize> {
    pub ctx: RateContext<'a, D>,
    pub scheme: &'a dyn Scheme<D>,
    pub body_force: &'a BodyForce<D>,
    /// The position-dependent force, if any (its potential enters the energy check).
    pub force_field: Option<&'a dyn ForceField<D>>,
    /// Initial particle spacing.
    pub spacing: f64,
    pub step: u64,
    pub time: f64,
    /// The step of the last state that passed.
    pub last_good_step: u64,
    /// Per row, the squared distance to the closest neighbour as the last momentum pass
    /// found it ([`crate::scheme::Rates::min_r2`]); `None` when the scheme does not give it.
    pub closest_r2: Option<&'a [f64]>,
    /// Over several ranks: the particles this rank owns (the others are halo copies).
    pub owned: Option<&'a [bool]>,
    /// Over several ranks, with the energy check on: the fluid's mechanical energy summed
    /// over the ranks (see [`energy_growth`]).
    pub energy: Option<crate::energy::Energy>,
}

/// The monitor's state over a run: the energy reference, the episodes in progress, the
/// recorded reports and the worst time step since the last check.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct Monitor<const D: usize> {
    energy: Option<EnergyReference>,
    /// Index of the recorded warning of each check's current episode.
    open: [Option<usize>; 6],
    reports: Vec<MonitorReport>,
    cfl: Option<CflViolation>,
    /// The pairs within the approach distance, and how they got there ([`approach`]).
    #[serde(default)]
    approaches: approach::Approaches,
}

fn slot(check: Check) -> usize {
    match check {
        Check::NonFinite => 0,
        Check::DensityBand => 1,
        Check::LeftDomain => 2,
        Check::PairDistance => 3,
        Check::EnergyGrowth => 4,
        Check::Cfl => 5,
    }
}

impl<const D: usize> Monitor<D> {
    /// A monitor with nothing recorded.
    pub fn new() -> Self {
        Self::default()
    }

    /// Every report so far: the warnings, and the report that stopped the run, in order.
    pub fn reports(&self) -> &[MonitorReport] {
        &self.reports
    }

    /// The warnings so far (reports that did not stop the run).
    pub fn warnings(&self) -> impl Iterator<Item = &MonitorReport> {
        self.reports.iter().filter(|r| !r.stopped)
    }

    /// The monitors of the ranks of one run as one: every rank's reports, by step (rank order
    /// within a step), each check's episode open where it is open on any rank (at its latest
    /// report), the energy reference of every rank's particles, the first rank's CFL note (the
    /// time step and its limits
    /// are global, so they are the same on every rank). An offender's `index` stays the index
    /// on its rank until [`Self::renumber`].
    pub fn merge<'a>(monitors: impl IntoIterator<Item = &'a Monitor<D>>) -> Monitor<D> {
        let monitors: Vec<&Monitor<D>> = monitors.into_iter().collect();
        // (step, rank, index on its rank) for each report.
        let mut order: Vec<(u64, usize, usize)> = (monitors.iter().enumerate())
            .flat_map(|(k, m)| {
                m.reports
                    .iter()
                    .enumerate()
                    .map(move |(i, r)| (r.step, k, i))
            })
            .collect();
        order.sort_unstable();
        let mut merged = Monitor::<D> {
            energy: EnergyReference::merge(monitors.iter().filter_map(|m| m.energy.as_ref())),
            cfl: monitors.first().and_then(|m| m.cfl),
            ..Monitor::default()
        };
        for (at, &(_, k, i)) in order.iter().enumerate() {
            merged.reports.push(monitors[k].reports[i].clone());
            for slot in 0..merged.open.len() {
                if monitors[k].open[slot] == Some(i) {
                    merged.open[slot] = Some(at);
                }
            }
        }
        merged
    }

    /// Gives the offenders of every report their index by global id (`index_of`, id to
    /// storage index): after [`Self::merge`], the indices of the one-process order.
    pub fn renumber(&mut self, index_of: &std::collections::HashMap<u64, usize>) {
        for r in &mut self.reports {
            r.renumber(index_of);
        }
        self.approaches.renumber(index_of);
    }

    /// Notes a step whose `dt` exceeded its limit; the worst since the last check is kept.
    pub fn note_cfl(&mut self, v: CflViolation) {
        if self.cfl.as_ref().is_none_or(|w| v.ratio() > w.ratio()) {
            self.cfl = Some(v);
        }
    }

    /// Takes the energy reference at this state if it is due (energy checked, none yet, the
    /// body force fully ramped in).
    #[allow(clippy::too_many_arguments)]
    pub fn maybe_set_energy_reference(
        &mut self,
        config: &MonitorConfig<D>,
        p: &Particles<D>,
        scheme: &dyn Scheme<D>,
        body_force: &BodyForce<D>,
        potential: &Potential<'_, D>,
        step: u64,
        owned: Option<&[bool]>,
        total: Option<crate::energy::Energy>,
    ) {
        if config.max_energy_growth.is_some()
            && self.energy.is_none()
            && body_force.factor(potential.t) == 1.0
        {
            self.energy = Some(EnergyReference::new(
                p, scheme, potential, step, owned, total,
            ));
        }
    }

    /// Runs every check switched on. `Err` is the report that stops the run; warnings are
    /// recorded.
    pub fn check(
        &mut self,
        config: &MonitorConfig<D>,
        input: &CheckInput<'_, D>,
    ) -> Result<(), Box<MonitorReport>> {
        let findings = self.findings(config, input);
        let mut failed = [false; 6];
        let mut stop = None;
        for f in findings {
            let k = slot(f.check);
            failed[k] = true;
            let stops = config.action == Action::Stop || f.check == Check::NonFinite;
            if !stops {
                if let Some(r) = self.open[k] {
                    self.reports[r].repeated += 1;
                    continue;
                }
            }
            let report = self.report(input, f, stops);
            if stops && stop.is_none() {
                stop = Some(report.clone());
            }
            self.open[k] = (!stops).then_some(self.reports.len());
            self.reports.push(report);
        }
        for (k, failed) in failed.iter().enumerate() {
            if !failed {
                self.open[k] = None;
            }
        }
        match stop {
            Some(r) => Err(Box::new(r)),
            None => Ok(()),
        }
    }

    fn findings(&mut self, config: &MonitorConfig<D>, input: &CheckInput<'_, D>) -> Vec<Finding> {
        let p = input.ctx.particles;
        let cap = config.max_listed;
        let mut out = Vec::new();
        let exec = input.ctx.exec;
        let finite = finite::find(p, cap, exec);
        let all_finite = finite.is_none();
        out.extend(finite);
        out.extend(density::find(
            p,
            input.scheme.rho0(),
            config.density_band,
            cap,
            exec,
        ));
        let bounds = match config.domain {
            DomainCheck::Off => None,
            DomainCheck::Domain => Some(Bounds::of_domain(input.ctx.domain)),
            DomainCheck::Box { min, max } => Some(Bounds { min, max }),
        };
        if let Some(b) = bounds {
            out.extend(domain_exit::find(p, &b, cap, exec));
        }
        if let Some(fraction) = config.min_pair_distance {
            // The pass's reduction names the rows with a neighbour within the approach
            // distance without a pass of its own; only those rows (all of them, for a
            // scheme without the reduction) are searched for the pairs, which both the
            // approach records and the check take.
            let within = approach::approach_distance(fraction, input.spacing);
            let nf = p.n_fluid();
            let rows: Vec<usize> = match input.closest_r2 {
                Some(r2) if r2.len() >= nf => {
                    (0..nf).filter(|&i| r2[i] < within * within).collect()
                }
                _ => (0..nf).collect(),
            };
            let close = approach::pairs_within(
                p,
                input.ctx.pairs,
                input.ctx.domain,
                within,
                rows.into_iter(),
            );
            self.approaches.update(&approach::ApproachInput {
                ctx: &input.ctx,
                scheme: input.scheme,
                step: input.step,
                time: input.time,
                within,
                spacing: input.spacing,
                close: &close,
            });
            out.extend(pair_distance::find(&close, fraction, input.spacing, cap));
        }
        if let Some(max_growth) = config.max_energy_growth {
            let potential = Potential {
                g: input.body_force.g,
                field: input.force_field,
                t: input.time,
            };
            self.maybe_set_energy_reference(
                config,
                p,
                input.scheme,
                input.body_force,
                &potential,
                input.step,
                input.owned,
                input.energy,
            );
            // A non-finite state has no meaningful energy; that check already reported it.
            if let (Some(reference), true) = (&self.energy, all_finite) {
                if reference.step != input.step {
                    out.extend(energy_growth::find(
                        p,
                        input.scheme,
                        &potential,
                        reference,
                        max_growth,
                        cap,
                        input.owned,
                        input.energy,
                    ));
                }
            }
        }
        if let Some(v) = self.cfl.take() {
            if config.cfl {
                out.push(v.finding());
            }
        }
        out
    }

    fn report(&self, input: &CheckInput<'_, D>, f: Finding, stopped: bool) -> MonitorReport {
        let p = input.ctx.particles;
        let offenders = f
            .candidates
            .iter()
            .filter(|c| c.index < p.len())
            .map(|c| {
                let partner = c.partner.filter(|&j| j < p.len());
                Offender {
                    index: c.index,
                    id: p.id[c.index],
                    kind: p.kind(c.index),
                    position: p.x[c.index].iter().copied().collect(),
                    field: c.field.into(),
                    value: c.value,
                    partner: partner.map(|j| p.id[j]),
                    closing_speed: partner
                        .filter(|_| f.check == Check::PairDistance)
                        .and_then(|j| terms::closing_speed(p, input.ctx.domain, c.index, j)),
                    approach: partner
                        .filter(|_| f.check == Check::PairDistance)
                        .and_then(|j| self.approaches.of(p.id[c.index], p.id[j]).cloned()),
                    terms: match partner {
                        Some(j) if f.check == Check::PairDistance => {
                            terms::pair_breakdown(input.scheme, &input.ctx, c.index, j, c.field)
                        }
                        _ => terms::breakdown(input.scheme, &input.ctx, c.index, c.field),
                    },
                }
            })
            .collect();
        MonitorReport {
            step: input.step,
            time: input.time,
            check: f.check,
            stopped,
            field: f.field.into(),
            value: f.value,
            reason: f.reason,
            offenders,
            offending: f.offending,
            terms_at: format!(
                "the failing state (after step {}, t = {})",
                input.step,
                report::sig(input.time, 7)
            ),
            last_good_step: input.last_good_step,
            repeated: 0,
        }
    }
}
