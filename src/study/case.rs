//! The cases a study measures: scenes with a known answer, each with the errors it records
//! ([`METRICS`](super::metric::METRICS)) and the one that ranks its configurations (its
//! headline error).
//!
//! | case | scene | end | headline error | other errors |
//! | --- | --- | --- | --- | --- |
//! | `taylor_green` | Taylor–Green vortex, Re = 100 | `t U/L = 2` | `speed_l1`: relative L1 of `|u|` against `U e^{bt}` field | `u_l2`, `u_linf`, `decay_rate_error` |
//! | `poiseuille` | Poiseuille channel from rest | `t nu/L² = 1` (steady) | `u_l2` against the series solution at each particle | `u_linf`, `speed_l1`, `profile_l2` |
//! | `hydrostatic_tank` | tank at rest, gravity ramped in | `t sqrt(g/H) = 20` | `pressure_rms`: centre-line pressure against `rho g (H - y)`, relative to `rho g H` | `u_linf` = `max |u| / sqrt(g H)` |
//! | `dam_break` | square column collapse | `t sqrt(g/a) = 2.6` | `front_mean`: mean `|x_front - x_MM| / x_MM` over Martin & Moyce's points in `T` ∈ [0.5, 2.5] | `front_max`, `front_bias` (signed mean) |
//!
//! Each has a 3D twin measured the same way, to the same end, with the same errors:
//! `taylor_green_3d` (the vortex extruded along a periodic `z`, 0.2 L deep),
//! `poiseuille_3d` (the channel periodic in `x` and `z`, each L/2 long),
//! `hydrostatic_tank_3d` (a W × W × H tank, the pressure on the vertical centre line
//! against `rho g (H - z)`) and `dam_break_3d` (the column spanning the tank's width).
//!
//! A case names *what* it measures ([`Measured`]); the observer of a run is made for the
//! scene's dimension by [`Measured::observer`], so a 3D case is one more [`CASES`] entry
//! naming its scene and dimension, not another observer.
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
use sph_runtime::{Simulation, Vector};

/// What a case measures during a run in `D` dimensions: [`Observer::sample`] after every
/// step, then [`Observer::finish`] at the end time.
pub trait Observer<const D: usize> {
    fn sample(&mut self, sim: &Simulation<D>);
    fn finish(&self, sim: &Simulation<D>) -> Errors;
}

/// The quantity a case measures against its exact answer: it decides the case's unit of
/// time and its observer, in either dimension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measured {
    /// The decaying Taylor–Green field and its kinetic energy (`[[measures]] type =
    /// "taylor_green"`).
    TaylorGreen,
    /// The Poiseuille start-up against its series solution (`"poiseuille_profile"`).
    Poiseuille,
    /// The centre-line pressure of a tank at rest (`"hydrostatic_pressure"`).
    HydrostaticTank,
    /// The surge front of a collapsing column (`"surge_front"`).
    DamBreak,
}

impl Measured {
    /// The unit of time in the scene's units (`L/U`, `L²/nu`, `sqrt(H/g)`, `sqrt(a/g)`);
    /// 1 when the scene lacks the measure.
    pub fn time_unit(self, s: &SceneSpec) -> f64 {
        match (self, s.measures.first()) {
            (Self::TaylorGreen, Some(MeasureSpec::TaylorGreen { length, u0 })) => length / u0,
            // L² / nu, with the scene's nu
            (Self::Poiseuille, Some(MeasureSpec::PoiseuilleProfile { width })) => {
                width * width / s.scheme.params.get("nu").copied().unwrap_or(1e-6)
            }
            (Self::HydrostaticTank, Some(MeasureSpec::HydrostaticPressure { depth, .. })) => {
                (depth / gravity(s)).sqrt()
            }
            (Self::DamBreak, Some(MeasureSpec::SurgeFront { column_width, .. })) => {
                (column_width / gravity(s)).sqrt()
            }
            _ => 1.0,
        }
    }

    /// How the unit of time is written (`t U/L`).
    pub fn time_label(self) -> &'static str {
        match self {
            Self::TaylorGreen => "t U/L",
            Self::Poiseuille => "t nu/L²",
            Self::HydrostaticTank => "t sqrt(g/H)",
            Self::DamBreak => "t sqrt(g/a)",
        }
    }

    /// The observer of one run of `scene`, or why the scene cannot be observed (it lacks
    /// the measure this quantity reads).
    pub fn observer<const D: usize>(
        self,
        scene: &Scene<D>,
    ) -> Result<Box<dyn Observer<D>>, String> {
        let missing = |what: &str| {
            format!(
                "the scene `{}` has no `[[measures]] type = \"{what}\"`, which the case reads",
                scene.spec.name
            )
        };
        Ok(match self {
            Self::TaylorGreen => Box::new(TaylorGreenObserver {
                tg: *scene
                    .measure_as::<TaylorGreen>()
                    .ok_or_else(|| missing("taylor_green"))?,
                energy: Vec::new(),
            }),
            Self::Poiseuille => Box::new(PoiseuilleObserver {
                series: *scene
                    .measure_as::<PoiseuilleSeries>()
                    .ok_or_else(|| missing("poiseuille_profile"))?,
            }),
            Self::HydrostaticTank => Box::new(TankObserver {
                probe: *scene
                    .measure_as::<CentreLinePressure<D>>()
                    .ok_or_else(|| missing("hydrostatic_pressure"))?,
            }),
            Self::DamBreak => Box::new(DamBreakObserver {
                front: *scene
                    .measure_as::<SurgeFront>()
                    .ok_or_else(|| missing("surge_front"))?,
                history: Vec::new(),
            }),
        })
    }
}

/// A case with a known answer.
pub struct Case {
    /// Its name (`--cases`, the `case` column).
    pub name: &'static str,
    /// The built-in scene it starts from (the study's baseline configuration).
    pub scene: &'static str,
    /// The scene's dimension, 2 or 3 (what the scene file states; the runner builds the
    /// scene in the dimension its file says, this is for the plots and summaries).
    pub dimension: usize,
    /// What is compared with what, for the README and plots.
    pub about: &'static str,
    /// The error that ranks configurations (Pareto front, `recommend`).
    pub headline: &'static str,
    /// The end time in the case's time unit (see [`Case::time_unit`]).
    pub end: f64,
    /// What the case measures: its unit of time and its observer.
    pub measured: Measured,
}

impl Case {
    /// The case's unit of time in the scene's units (`L/U`, `L²/nu`, `sqrt(H/g)`, ...).
    pub fn time_unit(&self, s: &SceneSpec) -> f64 {
        self.measured.time_unit(s)
    }

    /// How the unit of time is written (`t U/L`).
    pub fn time_label(&self) -> &'static str {
        self.measured.time_label()
    }

    /// The observer of one run of `scene` (see [`Measured::observer`]).
    pub fn observer<const D: usize>(
        &self,
        scene: &Scene<D>,
    ) -> Result<Box<dyn Observer<D>>, String> {
        self.measured.observer(scene)
    }
}

/// Every case, in the order a study runs them: the 2D cases, then their 3D twins.
pub const CASES: &[Case] = &[
    Case {
        name: "taylor_green",
        scene: "taylor_green",
        dimension: 2,
        about: "Taylor–Green vortex at Re = 100 against the analytic decaying field",
        headline: "speed_l1",
        end: 2.0,
        measured: Measured::TaylorGreen,
    },
    Case {
        name: "poiseuille",
        scene: "poiseuille",
        dimension: 2,
        about: "Poiseuille flow from rest against the series solution of Morris et al. (1997)",
        headline: "u_l2",
        end: 1.0,
        measured: Measured::Poiseuille,
    },
    Case {
        name: "hydrostatic_tank",
        scene: "hydrostatic_tank",
        dimension: 2,
        about: "water at rest in a tank against rho g (H - y)",
        headline: "pressure_rms",
        end: 20.0,
        measured: Measured::HydrostaticTank,
    },
    Case {
        name: "dam_break",
        scene: "dam_break",
        dimension: 2,
        about: "square column collapse against Martin & Moyce's (1952) surge front",
        headline: "front_mean",
        end: 2.6,
        measured: Measured::DamBreak,
    },
    Case {
        name: "taylor_green_3d",
        scene: "taylor_green_3d",
        dimension: 3,
        about: "Taylor–Green vortex at Re = 100 extruded along a periodic z, against the analytic decaying field",
        headline: "speed_l1",
        end: 2.0,
        measured: Measured::TaylorGreen,
    },
    Case {
        name: "poiseuille_3d",
        scene: "poiseuille_3d",
        dimension: 3,
        about: "Poiseuille flow from rest in 3D (periodic x and z) against the series solution of Morris et al. (1997)",
        headline: "u_l2",
        end: 1.0,
        measured: Measured::Poiseuille,
    },
    Case {
        name: "hydrostatic_tank_3d",
        scene: "hydrostatic_tank_3d",
        dimension: 3,
        about: "water at rest in a 3D tank against rho g (H - z) on the vertical centre line",
        headline: "pressure_rms",
        end: 20.0,
        measured: Measured::HydrostaticTank,
    },
    Case {
        name: "dam_break_3d",
        scene: "dam_break_3d",
        dimension: 3,
        about: "square column collapse across a 3D tank against Martin & Moyce's (1952) surge front",
        headline: "front_mean",
        end: 2.6,
        measured: Measured::DamBreak,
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

/// The dimension of the case called `name` (2 for a name no case has: rows of an older
/// study were all 2D).
pub fn dimension_of(name: &str) -> usize {
    case(name).map_or(2, |c| c.dimension)
}

fn gravity(s: &SceneSpec) -> f64 {
    (s.fluid.gravity.as_ref()).map_or(9.81, |g| g.iter().fold(0.0, |m, c| c.abs().max(m)))
}

struct TaylorGreenObserver {
    tg: TaylorGreen,
    /// `(t, kinetic energy)` after each step.
    energy: Vec<(f64, f64)>,
}

impl<const D: usize> Observer<D> for TaylorGreenObserver {
    fn sample(&mut self, sim: &Simulation<D>) {
        self.energy
            .push((sim.time(), sim.particles.kinetic_energy()));
    }

    fn finish(&self, sim: &Simulation<D>) -> Errors {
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

impl<const D: usize> Observer<D> for PoiseuilleObserver {
    fn sample(&mut self, _: &Simulation<D>) {}

    fn finish(&self, sim: &Simulation<D>) -> Errors {
        let t = sim.time();
        // The flow is along x and depends on y only, in 2D and 3D.
        let e = velocity_errors(&sim.particles, |x| {
            let mut u = Vector::<D>::zeros();
            u[0] = self.series.velocity(x[1], t);
            u
        });
        let mut errors = Errors::new();
        errors.set("u_l2", e.l2);
        errors.set("u_linf", e.linf);
        errors.set("speed_l1", e.speed_l1);
        errors.set("profile_l2", self.series.l2_error(&sim.particles, t));
        errors
    }
}

struct TankObserver<const D: usize> {
    probe: CentreLinePressure<D>,
}

impl<const D: usize> Observer<D> for TankObserver<D> {
    fn sample(&mut self, _: &Simulation<D>) {}

    fn finish(&self, sim: &Simulation<D>) -> Errors {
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

impl<const D: usize> Observer<D> for DamBreakObserver {
    fn sample(&mut self, sim: &Simulation<D>) {
        self.history.push((
            self.front.dimensionless_time(sim.time()),
            self.front.front(&sim.particles),
        ));
    }

    fn finish(&self, _: &Simulation<D>) -> Errors {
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
