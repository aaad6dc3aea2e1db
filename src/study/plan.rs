//! What a study runs: for each case, a list of configurations (the baseline scene, and the
//! baseline with one or more axes set otherwise), each at a list of resolutions.
//!
//! Three plans ship: [`StudyPlan::quick`] (every 2D case at three small resolutions, a few
//! configurations; minutes), [`StudyPlan::full`] (every axis the 2D case can take, one at a
//! time around the baseline, at three or four resolutions; hours) and [`StudyPlan::three_d`]
//! (the 3D cases at resolutions their periodic axes allow; about an hour). Each run is timed
//! `repeats` times at each thread count of `threads` (0 standing for all the machine's
//! threads), and the median kept.

use super::axis::{apply_all, read_all};
use super::case::{case, Case};
use crate::scenes::spec::SceneSpec;

/// One configuration: the case's baseline scene with `overrides` (axis, value).
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    pub overrides: Vec<(String, String)>,
    /// Resolutions of this configuration, if not its case's.
    pub levels: Option<Vec<usize>>,
}

impl Config {
    /// The baseline.
    pub fn baseline() -> Self {
        Self {
            overrides: Vec::new(),
            levels: None,
        }
    }

    /// The baseline with `axis` set to `value`.
    pub fn with(axis: &str, value: &str) -> Self {
        Self {
            overrides: vec![(axis.into(), value.into())],
            levels: None,
        }
    }

    /// This configuration at `levels` instead of its case's resolutions.
    pub fn at(mut self, levels: &[usize]) -> Self {
        self.levels = Some(levels.to_vec());
        self
    }

    /// `baseline`, or the overrides as `axis=value` joined by `+`.
    pub fn label(&self) -> String {
        if self.overrides.is_empty() {
            return "baseline".into();
        }
        self.overrides
            .iter()
            .map(|(a, v)| format!("{a}={v}"))
            .collect::<Vec<_>>()
            .join("+")
    }
}

/// One case of a plan.
#[derive(Clone, Debug)]
pub struct CasePlan {
    pub case: &'static Case,
    /// Resolutions (the scene's `discretisation.resolution`), coarse to fine.
    pub levels: Vec<usize>,
    /// End time in the case's unit, if not the case's own.
    pub end: Option<f64>,
    pub configs: Vec<Config>,
}

impl CasePlan {
    /// The case `name` at `levels`, with the baseline only.
    pub fn new(name: &str, levels: &[usize]) -> Self {
        Self {
            case: case(name).unwrap_or_else(|| panic!("no case `{name}`")),
            levels: levels.to_vec(),
            end: None,
            configs: vec![Config::baseline()],
        }
    }

    /// Adds one configuration per value: the baseline with `axis` set to it.
    pub fn vary(mut self, axis: &str, values: &[&str]) -> Self {
        self.configs
            .extend(values.iter().map(|v| Config::with(axis, v)));
        self
    }

    /// Adds a configuration.
    pub fn config(mut self, config: Config) -> Self {
        self.configs.push(config);
        self
    }

    /// Ends at `end` (in the case's unit of time).
    pub fn until(mut self, end: f64) -> Self {
        self.end = Some(end);
        self
    }
}

/// A whole study.
#[derive(Clone, Debug)]
pub struct StudyPlan {
    /// `quick`, `full`, `3d`, or a test's own name (the `plan` column).
    pub name: String,
    pub cases: Vec<CasePlan>,
    /// Timed runs per thread count (the median is kept).
    pub repeats: usize,
    /// Thread counts each run is timed at; 0 is all the machine's threads.
    pub threads: Vec<usize>,
}

/// The names of the shipped plans ([`StudyPlan::named`]).
pub const PLAN_NAMES: &[&str] = &["quick", "full", "3d"];

/// The schemes of the library other than the baseline's.
const OTHER_SCHEMES: &[&str] = &[
    "mueller2024_printed",
    "antuono2010",
    "becker2007",
    "crespo2015",
    "edac",
    "fourtakas2019",
    "sun2017",
];

impl StudyPlan {
    /// Minutes on two cores: every case at three small resolutions, the baseline and the
    /// choices the README's findings are about.
    pub fn quick() -> Self {
        Self {
            name: "quick".into(),
            cases: vec![
                CasePlan::new("taylor_green", &[16, 24, 32])
                    .vary("kernel", &["gaussian_2h"])
                    .vary("shifting", &["off"]),
                CasePlan::new("poiseuille", &[10, 15, 20]).vary("kernel", &["gaussian_2h"]),
                CasePlan::new("hydrostatic_tank", &[10, 15, 20]),
                CasePlan::new("dam_break", &[10, 15, 20]).vary("walls", &["dbc"]),
            ],
            repeats: 3,
            threads: vec![1, 0],
        }
    }

    /// Hours on two cores: each axis a case can take, one at a time around the baseline.
    ///
    /// The Taylor–Green resolutions are multiples of 4: on a lattice of `n ≡ 2 (mod 4)`
    /// particles per side, particles sit on the vortices' centre lines and the error at
    /// `t = 2` is several times that of the neighbouring multiples of 4 (26, 30, 34 against
    /// 28, 32, 36), which would hide the trend with resolution.
    pub fn full() -> Self {
        let tg_fine = [20, 28, 40, 56];
        let poiseuille_fine = [10, 15, 20, 30, 40];
        let tank_fine = [10, 15, 20, 30, 40];
        let dam_fine = [10, 20, 30, 40, 60];
        Self {
            name: "full".into(),
            cases: vec![
                CasePlan {
                    configs: vec![
                        Config::baseline().at(&tg_fine),
                        Config::with("kernel", "gaussian_2h").at(&tg_fine),
                        Config::with("shifting", "off").at(&tg_fine),
                        Config::with("viscosity", "viscosity_morris").at(&tg_fine),
                    ],
                    ..CasePlan::new("taylor_green", &[20, 28, 40])
                }
                .vary("kernel", &["wendland_c2", "cubic_spline"])
                .vary("h_over_dx", &["1.0", "1.6", "2.0"])
                .vary("scheme", OTHER_SCHEMES)
                .vary("diffusion", &["off"])
                .vary("integrator", &["euler"])
                .vary("cfl", &["0.1", "0.4"])
                .vary("search", &["rebuild", "incremental"]),
                CasePlan {
                    configs: vec![Config::baseline().at(&poiseuille_fine)],
                    ..CasePlan::new("poiseuille", &[10, 15, 20, 30])
                }
                .vary("kernel", &["gaussian_2h", "wendland_c2", "cubic_spline"])
                .vary("h_over_dx", &["1.0", "1.6", "2.0"])
                .vary("scheme", OTHER_SCHEMES)
                .vary("walls", &["dbc"])
                .vary("viscosity", &["viscosity"])
                .vary("shifting", &["on"]),
                CasePlan {
                    configs: vec![Config::baseline().at(&tank_fine)],
                    ..CasePlan::new("hydrostatic_tank", &[10, 15, 20, 30])
                }
                .vary("kernel", &["gaussian_3h", "cubic_spline"])
                .vary("scheme", OTHER_SCHEMES)
                .vary("walls", &["dbc"])
                .vary("diffusion", &["diffusion_fluid", "off"]),
                CasePlan {
                    configs: vec![Config::baseline().at(&dam_fine)],
                    ..CasePlan::new("dam_break", &[10, 20, 30, 40])
                }
                .vary("kernel", &["gaussian_3h", "cubic_spline"])
                .vary("scheme", OTHER_SCHEMES)
                .vary("walls", &["dbc"])
                .vary("diffusion", &["diffusion_fluid", "off"])
                .vary("viscosity", &["viscosity_morris"]),
            ],
            repeats: 3,
            threads: vec![1, 0],
        }
    }

    /// About an hour on two cores: the four 3D cases, each baseline at small resolutions, and
    /// Taylor–Green with shifting off. One timed run per thread count (`repeats = 1`: three
    /// would triple the hour, and the runs last seconds to minutes, where the 2D plans'
    /// repeats guard sub-second runs against noise), on one thread and on all, so that the
    /// `deterministic` column still compares the two.
    ///
    /// The levels keep every periodic axis a whole number of spacings and at least twice the
    /// kernel's reach (the Gaussian cut at 3h with `h = 1.3 dx`: 7.8 dx); a level that breaks
    /// either is recorded `invalid:` with the scene's message. So:
    ///
    /// - `taylor_green_3d` is 0.2 L deep along a periodic z: its resolution is a multiple of 5
    ///   and at least 40. It runs at 40 and 45 (12 800 and 18 225 particles), with shifting on
    ///   (the baseline) and off, to `t U/L = 1` (the scene file's own end) rather than the
    ///   case's 2. Measured on two cores: the baseline at 40 to `t U/L = 1` takes 10.5 min
    ///   (one thread and two); the four runs about 47 min. To `t U/L = 2` the baseline at 45
    ///   alone would take about 34 min and at 50 about 50 min.
    /// - `poiseuille_3d` is L/2 long in x and z: its resolution is even and at least 16. It
    ///   runs at 16, 20 and 24: 5 min in all (the viscous step limit, `dt ∝ dx²`, makes each
    ///   level about 2.5 times the last).
    /// - `hydrostatic_tank_3d` and `dam_break_3d` have no periodic axis; they run at 8, 10 and
    ///   12: about 2.5 min each.
    pub fn three_d() -> Self {
        Self {
            name: "3d".into(),
            cases: vec![
                CasePlan::new("taylor_green_3d", &[40, 45])
                    .until(1.0)
                    .vary("shifting", &["off"]),
                CasePlan::new("poiseuille_3d", &[16, 20, 24]),
                CasePlan::new("hydrostatic_tank_3d", &[8, 10, 12]),
                CasePlan::new("dam_break_3d", &[8, 10, 12]),
            ],
            repeats: 1,
            threads: vec![1, 0],
        }
    }

    /// The plan called `name` (one of [`PLAN_NAMES`]: `quick`, `full`, `3d`).
    pub fn named(name: &str) -> Option<Self> {
        match name {
            "quick" => Some(Self::quick()),
            "full" => Some(Self::full()),
            "3d" => Some(Self::three_d()),
            _ => None,
        }
    }

    /// Keeps only the cases named in `names`; `Err` names an unknown one.
    pub fn only_cases(mut self, names: &[String]) -> Result<Self, crate::Error> {
        for n in names {
            if !self.cases.iter().any(|c| c.case.name == n) {
                return Err(crate::Error::unknown(
                    "case",
                    n,
                    self.cases.iter().map(|c| c.case.name),
                ));
            }
        }
        self.cases
            .retain(|c| names.iter().any(|n| n == c.case.name));
        Ok(self)
    }

    /// Every run of the plan, in order: case by case, configuration by configuration,
    /// coarse to fine. A configuration whose axis values equal an earlier one's is left out.
    pub fn runs(&self) -> Vec<Run> {
        let mut runs: Vec<Run> = Vec::new();
        for cp in &self.cases {
            let base = SceneSpec::builtin(cp.case.scene).expect("a case's scene is built in");
            let end = cp.end.unwrap_or(cp.case.end);
            let mut seen: Vec<Vec<(&'static str, String)>> = Vec::new();
            for config in &cp.configs {
                let applied = apply_all(&base, &config.overrides);
                if let Ok(spec) = &applied {
                    let values = read_all(spec);
                    if seen.contains(&values) {
                        continue;
                    }
                    seen.push(values);
                }
                for &level in config.levels.as_deref().unwrap_or(&cp.levels) {
                    let spec = applied.clone().map(|mut s| {
                        s.discretisation.resolution = level;
                        s.run.end_time = end * cp.case.time_unit(&s);
                        s
                    });
                    runs.push(Run {
                        case: cp.case,
                        config: config.label(),
                        level,
                        end,
                        spec,
                    });
                }
            }
        }
        runs
    }
}

/// One run of a plan: a configuration of a case at one resolution.
#[derive(Clone, Debug)]
pub struct Run {
    pub case: &'static Case,
    /// [`Config::label`].
    pub config: String,
    /// The resolution.
    pub level: usize,
    /// End time in the case's unit.
    pub end: f64,
    /// The scene to run (its `run.end_time` set), or why the configuration is invalid.
    pub spec: Result<SceneSpec, super::axis::Refusal>,
}
