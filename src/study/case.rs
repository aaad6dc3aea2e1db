//! The cases a study measures: scenes with a known answer, each with the errors it records
//! ([`METRICS`]) and the one that ranks its configurations (its headline error).
//!
//! | case | scene | end | headline error | other errors |
//! | --- | --- | --- | --- | --- |
//! | `taylor_green` | Taylor–Green vortex, Re = 100 | `t U/L = 2` | `speed_l1`: relative L1 of `|u|` against `U e^{bt}` field | `u_l2`, `u_linf`, `decay_rate_error` |
//! | `poiseuille` | Poiseuille channel from rest | `t nu/L² = 1` (steady) | `u_l2` against the series solution at each particle | `u_linf`, `speed_l1`, `profile_l2` |
//! | `hydrostatic_tank` | tank at rest, gravity ramped in | `t sqrt(g/H) = 20` | `pressure_rms`: centre-line pressure against `rho g (H - y)`, relative to `rho g H` | `u_linf` = `max |u| / sqrt(g H)` |
//! | `dam_break` | square column collapse | `t sqrt(g/a) = 2.6` | `front_mean`: mean `|x_front - x_MM| / x_MM` over Martin & Moyce's points in `T` ∈ [0.5, 2.5] | `front_max`, `front_bias` (signed mean) |
//!
//! The decay-rate error fits `ln K(t) = c + 2 b' t` to the kinetic energy sampled every step
//! from `t = 0.1 t_end` on (the acoustic transient of the initial pressure field is over by
//! then) and reports `b'/b - 1`, with `b = -8 pi^2 nu / L^2` the exact rate.

use super::metric::Errors;
use crate::scenes::centre_line_pressure::CentreLinePressure;
use crate::scenes::error_norms::velocity_errors;
use crate::scenes::measures::MeasureSpec;
use crate::scenes::poiseuille_profile::PoiseuilleSeries;
use crate::scenes::spec::SceneSpec;
use crate::scenes::surge_front::{front_errors, SurgeFront};
use crate::scenes::taylor_green::TaylorGreen;
use crate::scenes::Scene;
use sph_runtime::{Simulation, Vector2};

/// What a case measures during a run: [`Observer::sample`] after every step, then
/// [`Observer::finish`] at the end time.
pub trait Observer {
    fn sample(&mut self, sim: &Simulation<2>);
    fn finish(&self, sim: &Simulation<2>) -> Errors;
}

/// A case with a known answer.
pub struct Case {
    /// Its name (`--cases`, the `case` column).
    pub name: &'static str,
    /// The built-in scene it starts from (the study's baseline configuration).
    pub scene: &'static str,
    /// What is compared with what, for the README and plots.
    pub about: &'static str,
    /// The error that ranks configurations (Pareto front, `recommend`).
    pub headline: &'static str,
    /// The end time in the case's time unit (see [`Case::time_unit`]).
    pub end: f64,
    /// The case's unit of time in the scene's units (`L/U`, `L²/nu`, `sqrt(H/g)`, ...).
    pub time_unit: fn(&SceneSpec) -> f64,
    /// How the unit of time is written (`t U/L`).
    pub time_label: &'static str,
    /// The observer of one run.
    pub observer: fn(&Scene) -> Box<dyn Observer>,
}

/// Every case, in the order a study runs them.
pub const CASES: &[Case] = &[
    Case {
        name: "taylor_green",
        scene: "taylor_green",
        about: "Taylor–Green vortex at Re = 100 against the analytic decaying field",
        headline: "speed_l1",
        end: 2.0,
        time_unit: |s| match s.measures.first() {
            Some(MeasureSpec::TaylorGreen { length, u0 }) => length / u0,
            _ => 1.0,
        },
        time_label: "t U/L",
        observer: |scene| {
            let tg = *scene
                .measure_as::<TaylorGreen>()
                .expect("the Taylor–Green scene measures a TaylorGreen");
            Box::new(TaylorGreenObserver {
                tg,
                energy: Vec::new(),
            })
        },
    },
    Case {
        name: "poiseuille",
        scene: "poiseuille",
        about: "Poiseuille flow from rest against the series solution of Morris et al. (1997)",
        headline: "u_l2",
        end: 1.0,
        time_unit: |s| match s.measures.first() {
            // L² / nu, with the scene's nu
            Some(MeasureSpec::PoiseuilleProfile { width }) => {
                width * width / s.scheme.params.get("nu").copied().unwrap_or(1e-6)
            }
            _ => 1.0,
        },
        time_label: "t nu/L²",
        observer: |scene| {
            let series = *scene
                .measure_as::<PoiseuilleSeries>()
                .expect("the Poiseuille scene measures a PoiseuilleSeries");
            Box::new(PoiseuilleObserver { series })
        },
    },
    Case {
        name: "hydrostatic_tank",
        scene: "hydrostatic_tank",
        about: "water at rest in a tank against rho g (H - y)",
        headline: "pressure_rms",
        end: 20.0,
        time_unit: |s| match s.measures.first() {
            Some(MeasureSpec::HydrostaticPressure { depth, .. }) => (depth / gravity(s)).sqrt(),
            _ => 1.0,
        },
        time_label: "t sqrt(g/H)",
        observer: |scene| {
            let probe = *scene
                .measure_as::<CentreLinePressure>()
                .expect("the tank scene measures a CentreLinePressure");
            Box::new(TankObserver { probe })
        },
    },
    Case {
        name: "dam_break",
        scene: "dam_break",
        about: "square column collapse against Martin & Moyce's (1952) surge front",
        headline: "front_mean",
        end: 2.6,
        time_unit: |s| match s.measures.first() {
            Some(MeasureSpec::SurgeFront { column_width, .. }) => {
                (column_width / gravity(s)).sqrt()
            }
            _ => 1.0,
        },
        time_label: "t sqrt(g/a)",
        observer: |scene| {
            let front = *scene
                .measure_as::<SurgeFront>()
                .expect("the dam-break scene measures a SurgeFront");
            Box::new(DamBreakObserver {
                front,
                history: Vec::new(),
            })
        },
    },
];

impl std::fmt::Debug for Case {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Case({})", self.name)
    }
}

/// The case called `name`.
pub fn case(name: &str) -> Option<&'static Case> {
    CASES.iter().find(|c| c.name == name)
}

/// The names of every case.
pub fn case_names() -> Vec<&'static str> {
    CASES.iter().map(|c| c.name).collect()
}

fn gravity(s: &SceneSpec) -> f64 {
    (s.fluid.gravity.as_ref()).map_or(9.81, |g| g.iter().fold(0.0, |m, c| c.abs().max(m)))
}

struct TaylorGreenObserver {
    tg: TaylorGreen,
    /// `(t, kinetic energy)` after each step.
    energy: Vec<(f64, f64)>,
}

impl Observer for TaylorGreenObserver {
    fn sample(&mut self, sim: &Simulation<2>) {
        self.energy
            .push((sim.time(), sim.particles.kinetic_energy()));
    }

    fn finish(&self, sim: &Simulation<2>) -> Errors {
        let t = sim.time();
        let e = velocity_errors(&sim.particles, |x| self.tg.velocity(x, t));
        let mut errors = Errors::new();
        errors.set("speed_l1", e.speed_l1);
        errors.set("u_l2", e.l2);
        errors.set("u_linf", e.linf);
        let from = 0.1 * t;
        let samples: Vec<(f64, f64)> = self
            .energy
            .iter()
            .filter(|(s, k)| *s >= from && *k > 0.0)
            .map(|&(s, k)| (s, k.ln()))
            .collect();
        if let Some(slope) = least_squares_slope(&samples) {
            errors.set("decay_rate_error", 0.5 * slope / self.tg.decay_rate() - 1.0);
        }
        errors
    }
}

struct PoiseuilleObserver {
    series: PoiseuilleSeries,
}

impl Observer for PoiseuilleObserver {
    fn sample(&mut self, _: &Simulation<2>) {}

    fn finish(&self, sim: &Simulation<2>) -> Errors {
        let t = sim.time();
        let e = velocity_errors(&sim.particles, |x| {
            Vector2::new(self.series.velocity(x.y, t), 0.0)
        });
        let mut errors = Errors::new();
        errors.set("u_l2", e.l2);
        errors.set("u_linf", e.linf);
        errors.set("speed_l1", e.speed_l1);
        errors.set("profile_l2", self.series.l2_error(&sim.particles, t));
        errors
    }
}

struct TankObserver {
    probe: CentreLinePressure,
}

impl Observer for TankObserver {
    fn sample(&mut self, _: &Simulation<2>) {}

    fn finish(&self, sim: &Simulation<2>) -> Errors {
        let mut errors = Errors::new();
        errors.set(
            "pressure_rms",
            self.probe.rms_error(&sim.particles, sim.time()),
        );
        errors.set("u_linf", self.probe.speed_ratio(&sim.particles));
        errors
    }
}

struct DamBreakObserver {
    front: SurgeFront,
    /// `(T, x_front / a)` after each step.
    history: Vec<(f64, f64)>,
}

impl Observer for DamBreakObserver {
    fn sample(&mut self, sim: &Simulation<2>) {
        self.history.push((
            self.front.dimensionless_time(sim.time()),
            self.front.front(&sim.particles),
        ));
    }

    fn finish(&self, _: &Simulation<2>) -> Errors {
        let e = front_errors(&self.history);
        let mut errors = Errors::new();
        if !e.is_empty() {
            let n = e.len() as f64;
            errors.set(
                "front_mean",
                e.iter().map(|(_, x)| x.abs()).sum::<f64>() / n,
            );
            errors.set(
                "front_max",
                e.iter().map(|(_, x)| x.abs()).fold(0.0, f64::max),
            );
            errors.set("front_bias", e.iter().map(|(_, x)| x).sum::<f64>() / n);
        }
        errors
    }
}

/// The least-squares slope of `y` against `x`, or `None` with fewer than two distinct `x`.
pub fn least_squares_slope(points: &[(f64, f64)]) -> Option<f64> {
    let n = points.len() as f64;
    if points.len() < 2 {
        return None;
    }
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}
