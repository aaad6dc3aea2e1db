//! The run-time monitor: each check triggers on a constructed breach and names the right
//! check, particle, field and step; `warn` goes on where `stop` stops; the report names the
//! largest rate term; the `sph` program writes the report and the flagged failing state; a
//! fixed time step above the stable limit is refused with the limit; `[monitor]` errors
//! point at their key.

use sph::reference::LoopReference;
use sph::scenes::load::{build_scene, parse_scene};
use sph::scenes::Scene;
use sph_runtime::kernel::Kernel;
use sph_runtime::monitor::{Action, Check, MonitorReport, Terms};
use sph_runtime::plan_info::PlanInfo;
use sph_runtime::{Contribution, FieldContext, RateContext, Rates, Scheme, Simulation, Vector2};
use std::path::PathBuf;
use std::process::Command;

/// A small periodic Taylor–Green box (16², no walls, no shifting) with `extra` appended.
fn taylor_green_text(extra: &str) -> String {
    let text = sph::scenes::builtin::builtin("taylor_green")
        .unwrap()
        .replace("resolution = 50", "resolution = 16")
        .replace("[shifting]\nanti_clumping = true\n", "");
    format!("{text}\n{extra}")
}

/// A coarse dam break (a/dx = 10) with `extra` appended.
fn dam_break_text(extra: &str) -> String {
    let text = sph::scenes::builtin::builtin("dam_break")
        .unwrap()
        .replace("resolution = 40 ", "resolution = 10 ");
    format!("{text}\n{extra}")
}

fn build(text: &str) -> Scene {
    build_scene(text, "test.toml").unwrap_or_else(|e| panic!("{e}"))
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

fn fastest(sim: &Simulation<2>) -> usize {
    sim.limit_inputs().fastest.unwrap()
}

fn stop(sim: &mut Simulation<2>) -> Box<MonitorReport> {
    sim.step().expect_err("the monitor must stop this step")
}

#[test]
fn a_nan_velocity_is_named_with_its_particle_field_and_step() {
    let mut scene = build(&taylor_green_text("[monitor]\nmax_listed = 1000\n"));
    let sim = &mut scene.sim;
    for _ in 0..3 {
        sim.step().unwrap();
    }
    sim.particles.u[37].y = f64::NAN;
    let now = sim.check().expect_err("a NaN velocity is a breach");
    assert_eq!(now.check, Check::NonFinite);
    assert_eq!((now.offenders[0].index, now.field.as_ref()), (37, "u"));
    assert!(now.value.is_nan());
    assert_eq!(
        now.offenders[0].position,
        vec![sim.particles.x[37].x, sim.particles.x[37].y]
    );
    // Through a step: reported after step 4, the NaN particle among those listed (it has
    // spread to its neighbours by then, so all are listed here), the last good state the one
    // after step 3.
    let r = stop(sim);
    assert_eq!((r.step, r.check, r.stopped), (4, Check::NonFinite, true));
    assert!(r.offenders.iter().any(|o| o.id == 37), "{r}");
    assert_eq!(r.last_good_step, 3);
    assert!(sim
        .last_good()
        .u
        .iter()
        .all(|u| u.iter().all(|c| c.is_finite())));
}

#[test]
fn non_finite_values_stop_even_when_the_monitor_warns() {
    let mut scene = build(&taylor_green_text("[monitor]\naction = \"warn\"\n"));
    assert_eq!(scene.sim.config.monitor.action, Action::Warn);
    scene.sim.particles.rho[5] = f64::INFINITY;
    let r = stop(&mut scene.sim);
    assert_eq!(r.check, Check::NonFinite);
    assert!(r.stopped);
}

#[test]
fn densities_out_of_band_are_listed_worst_first() {
    let mut scene = build(&taylor_green_text("[monitor]\ndensity_band = 0.1\n"));
    let sim = &mut scene.sim;
    sim.particles.rho[9] = 1.3; // rho0 = 1
    sim.particles.rho[5] = 1.5;
    sim.particles.rho[200] = 0.85;
    let r = sim.check().expect_err("out of band");
    assert_eq!(r.check, Check::DensityBand);
    let order: Vec<usize> = r.offenders.iter().map(|o| o.index).collect();
    assert_eq!(order, vec![5, 9, 200]);
    assert_eq!((r.field.as_ref(), r.value, r.offending), ("rho", 1.5, 3));
    assert!(
        r.reason.contains("band") && r.reason.contains("[0.9, 1.1]"),
        "{}",
        r.reason
    );
    // A step reports it after step 1.
    assert_eq!(stop(sim).step, 1);
}

#[test]
fn the_report_list_is_capped_but_every_offender_is_counted() {
    let mut scene = build(&taylor_green_text("[monitor]\nmax_listed = 4\n"));
    for i in 0..30 {
        scene.sim.particles.rho[i] = 2.0 + i as f64 * 0.01;
    }
    let r = scene.sim.check().unwrap_err();
    assert_eq!((r.offenders.len(), r.offending), (4, 30));
    assert_eq!(r.offenders[0].index, 29, "the largest deviation first");
}

#[test]
fn fluid_through_a_wall_leaves_the_domain_but_a_splash_above_the_open_top_does_not() {
    let mut scene = build(&dam_break_text(""));
    let sim = &mut scene.sim;
    sim.particles.x[3] = Vector2::new(0.3, 0.5); // far above the tank: open top
    assert!(sim.check().is_ok(), "the tank is open at the top");
    sim.particles.x[4] = Vector2::new(-0.5, 0.05); // through the left wall
    sim.particles.x[6] = Vector2::new(0.2, -0.1); // through the floor
    let r = sim.check().expect_err("out of the tank");
    assert_eq!(r.check, Check::LeftDomain);
    let ids: Vec<u64> = r.offenders.iter().map(|o| o.id).collect();
    assert_eq!(ids, vec![4, 6], "farthest first");
    assert_eq!(r.field, "x");
    // The box includes the wall layers: the left wall's outer face is below x = 0.
    assert!(r.value > 0.4 && r.value < 0.5, "{}", r.value);

    // Turned off, nothing is found.
    let mut off = build(&dam_break_text("[monitor]\ndomain = false\n"));
    off.sim.particles.x[4] = Vector2::new(-0.5, 0.05);
    assert!(off.sim.check().is_ok());
}

#[test]
fn periodic_axes_never_breach_the_domain() {
    let mut scene = build(&taylor_green_text(""));
    let p = &mut scene.sim.particles;
    // Particle 0 (on the lattice at dx/2, dx/2) is put on the left edge, moving left.
    p.x[0].x = 1e-9;
    p.u[0] = Vector2::new(-1.0, 0.0);
    scene.sim.step().unwrap();
    assert!(
        scene.sim.particles.x[0].x > 0.9,
        "wrapped to the right edge"
    );
    assert!(scene.sim.monitor().reports().is_empty());
}

/// The Taylor–Green box with a closest-pair bound of 0.2 dx, stepped once, then particle 20
/// put 0.05 dx from particle 21 moving towards it at `approach` (away when negative), and
/// stepped into the monitor's stop: the report and `dx`.
fn close_pair_report(approach: f64) -> (Box<MonitorReport>, f64) {
    let text = taylor_green_text("[monitor]\nmin_pair_distance = 0.2\n");
    let mut scene = build(&text);
    let dx = scene.dx;
    let sim = &mut scene.sim;
    sim.step().unwrap();
    sim.particles.x[20] = sim.particles.x[21] + Vector2::new(0.05 * dx, 0.0);
    sim.particles.u[20] = sim.particles.u[21] + Vector2::new(-approach, 0.0);
    (stop(sim), dx)
}

#[test]
fn a_collapsing_pair_is_named_with_its_partner() {
    let (r, dx) = close_pair_report(0.0);
    assert_eq!((r.check, r.step), (Check::PairDistance, 2));
    let o = &r.offenders[0];
    assert_eq!((o.index, o.partner), (20, Some(21)));
    assert!(o.value < 0.2 * dx, "{}", o.value);
    assert!(r.reason.contains("dx"), "{}", r.reason);
    assert_eq!(r.flagged_ids(), vec![20, 21]);
}

/// The report says whether the pair it names is still approaching or already moving apart
/// (`Offender::closing_speed`, `-(u_j - u_i) . e_ij`): a pair caught after its closest
/// approach is being pushed apart, and the terms pulling it together at that moment did not
/// bring it there alone.
#[test]
fn a_pair_report_says_whether_the_pair_approaches_or_separates() {
    for (speed, words) in [
        (0.3, "the pair is approaching at"),
        (-0.3, "the pair is moving apart at"),
    ] {
        let (r, _) = close_pair_report(speed);
        let o = &r.offenders[0];
        assert_eq!((o.index, o.partner), (20, Some(21)));
        let closing = o.closing_speed.expect("a pair has a closing speed");
        assert!(
            (closing - speed).abs() < 0.1 * speed.abs(),
            "closing speed {closing}, set {speed}"
        );
        assert!(r.to_string().contains(words), "{r}");
    }
}

/// How a stopped pair got there (`sph_runtime::monitor::approach`): a pair that comes within
/// the approach distance (5 x the bound, here 0.25 dx) is recorded with the terms acting on
/// it then; the record is kept while the pair stays within that distance and dropped once it
/// separates, so the stop reports the pair's latest approach. The record survives
/// `report.json` (serde) unchanged.
#[test]
fn a_stopped_pair_reports_how_it_approached() {
    let text = taylor_green_text("[monitor]\nmin_pair_distance = 0.05\n");
    let place = |sim: &mut Simulation<2>, dx: f64, gap: f64| {
        sim.particles.x[20] = sim.particles.x[21] + Vector2::new(gap * dx, 0.0);
        sim.particles.u[20] = sim.particles.u[21];
    };
    // Within the approach distance, above the bound: no stop, a record; then the stop.
    let mut scene = build(&text);
    let dx = scene.dx;
    let sim = &mut scene.sim;
    sim.step().unwrap();
    place(sim, dx, 0.2);
    sim.step().expect("0.2 dx is above the bound");
    let recorded = sim.steps();
    sim.step()
        .expect("the pair stays above the bound for a step");
    place(sim, dx, 0.02);
    let r = stop(sim);
    assert_eq!(
        (r.check, r.offenders[0].partner),
        (Check::PairDistance, Some(21))
    );
    let a = r.offenders[0]
        .approach
        .as_ref()
        .expect("an approach record");
    assert_eq!(a.step, recorded, "{r}");
    assert!((a.within / dx - 0.25).abs() < 1e-12, "{a:?}");
    assert!((a.distance / dx - 0.2).abs() < 0.02, "{a:?}");
    assert!(
        matches!(&a.terms, Terms::Closing(t) if !t.is_empty()),
        "{a:?}"
    );
    assert!(r.to_string().contains("on its way in: first within"), "{r}");
    let json = serde_json::to_string(&r).unwrap();
    let back: MonitorReport = serde_json::from_str(&json).unwrap();
    assert_eq!(back, *r);

    // Separated in between: the record of the first approach is gone, and the stop's own
    // check records the pair afresh.
    let mut scene = build(&text);
    let sim = &mut scene.sim;
    sim.step().unwrap();
    place(sim, dx, 0.2);
    sim.step().unwrap();
    place(sim, dx, -1.0);
    sim.step().unwrap();
    place(sim, dx, 0.02);
    let r = stop(sim);
    let a = r.offenders[0]
        .approach
        .as_ref()
        .expect("an approach record");
    assert_eq!(a.step, r.step, "{r}");
    assert!(a.distance < 0.05 * dx, "{a:?}");
}

#[test]
fn energy_growth_is_caught_and_a_decaying_flow_passes() {
    let text = taylor_green_text("[monitor]\nmax_energy_growth = 0.01\n");
    let mut quiet = build(&text);
    for _ in 0..20 {
        quiet
            .sim
            .step()
            .expect("the vortex decays: no energy growth");
    }

    let mut scene = build(&text);
    let sim = &mut scene.sim;
    sim.step().unwrap();
    // Kick the fastest particle hard: the total rises by far more than 1%.
    let fast = fastest(sim);
    sim.particles.u[fast] *= 8.0;
    let r = stop(sim);
    assert_eq!(
        (r.check, r.field.as_ref(), r.step),
        (Check::EnergyGrowth, "energy", 2)
    );
    assert!(r.value > 0.01, "{}", r.value);
    assert_eq!(r.offenders[0].index, fast, "{r}");
    assert!(r.reason.contains("kinetic"), "{}", r.reason);
}

#[test]
fn a_fixed_step_that_outgrows_the_limit_is_a_cfl_breach_naming_the_fastest_particle() {
    let probe = build(&dam_break_text(""));
    let limit = probe.sim.dt_limits().min();
    let dt = 0.9 * limit;
    let text = dam_break_text("").replace(
        "[run]",
        &format!("[integrator]\nfixed_dt = {dt:e}\n\n[run]"),
    );
    let mut scene = build(&text);
    let sim = &mut scene.sim;
    sim.step().expect("0.9 of the limit is fine");
    // One fast particle lowers the acoustic limit below dt.
    sim.particles.u[12] = Vector2::new(10.0, 0.0); // c0 = 20
    let r = stop(sim);
    assert_eq!((r.check, r.field.as_ref(), r.step), (Check::Cfl, "dt", 2));
    assert_eq!(r.value, dt);
    assert_eq!(
        (r.offenders[0].index, r.offenders[0].field.as_ref()),
        (12, "u")
    );
    assert!(r.reason.contains("acoustic CFL"), "{}", r.reason);

    // With the check off, the same step passes the monitor.
    let mut off = build(&text.replace("[run]", "[monitor]\ncfl = false\n\n[run]"));
    off.sim.particles.u[12] = Vector2::new(10.0, 0.0);
    assert!(off.sim.step().is_ok());
}

#[test]
fn a_fixed_step_above_the_limit_is_refused_with_the_limit_and_the_place_of_dt() {
    let probe = build(&dam_break_text(""));
    let limit = probe.sim.dt_limits().min();
    let text = dam_break_text("").replace("[run]", "[integrator]\nfixed_dt = 1e-3\n\n[run]");
    let e = build_scene(&text, "x.toml").err().expect("refused");
    assert_eq!(e.key.as_deref(), Some("integrator.fixed_dt"));
    assert_eq!(e.location, Some((line_of(&text, "fixed_dt = 1e-3"), 1)));
    let shown = e.to_string();
    let limit_text = sph_runtime::monitor::cfl::short(limit);
    assert!(
        shown.starts_with(&format!(
            "x.toml:{}:1: key `integrator.fixed_dt`: fixed dt = 0.001 exceeds the stable limit {limit_text} (acoustic CFL: 0.25 h / (c0 + max|u|)",
            line_of(&text, "fixed_dt")
        )),
        "{shown}"
    );
    assert!(shown.contains("at t = 0"), "{shown}");
}

#[test]
fn warn_goes_on_and_records_one_warning_per_episode_where_stop_stops() {
    let band = "density_band = 0.05\n";
    let mut warn = build(&taylor_green_text(&format!(
        "[monitor]\naction = \"warn\"\n{band}"
    )));
    warn.sim.particles.rho[40] = 1.5;
    for _ in 0..3 {
        warn.sim.step().expect("a warning does not stop the run");
    }
    let w: Vec<&MonitorReport> = warn.sim.monitor().warnings().collect();
    assert_eq!(w.len(), 1, "one episode");
    assert_eq!(
        (w[0].check, w[0].step, w[0].stopped),
        (Check::DensityBand, 1, false)
    );
    assert!(w[0].repeated >= 1, "{}", w[0]);
    assert!(
        w[0].to_string().starts_with("monitor warning at step 1"),
        "{}",
        w[0]
    );
    assert_eq!(warn.sim.steps(), 3);
    assert_eq!(
        warn.sim.last_good_step(),
        3,
        "a state that only warned counts as passed"
    );

    let mut stopping = build(&taylor_green_text(&format!("[monitor]\n{band}")));
    stopping.sim.particles.rho[40] = 1.5;
    let r = stop(&mut stopping.sim);
    assert_eq!((r.check, r.step), (Check::DensityBand, 1));
    assert_eq!(stopping.sim.monitor().reports().len(), 1);
}

#[test]
fn checks_run_every_k_steps() {
    let mut scene = build(&taylor_green_text("[monitor]\nevery = 5\n"));
    let sim = &mut scene.sim;
    sim.particles.rho[3] = 2.0;
    for _ in 0..4 {
        sim.step().expect("no check before step 5");
    }
    let r = stop(sim);
    assert_eq!(r.step, 5);
    assert_eq!((r.last_good_step, sim.last_good_step()), (0, 0));
    assert!(
        sim.last_good().rho[3] < 1.1,
        "the last checked state: the initial one"
    );
}

#[test]
fn the_same_breach_gives_the_same_report() {
    let run = || {
        let mut scene = build(&taylor_green_text("[monitor]\ndensity_band = 0.05\n"));
        scene.sim.particles.rho[10] = 1.07;
        scene.sim.particles.rho[11] = 0.93;
        stop(&mut scene.sim)
    };
    let (a, b) = (run(), run());
    assert_eq!(a, b);
    assert_eq!(a.to_string(), b.to_string());
}

/// The loop reference with made-up per-term contributions (what compiled schemes give).
struct WithTerms(LoopReference);

impl Scheme<2> for WithTerms {
    fn name(&self) -> String {
        "loop with terms".into()
    }
    fn kernel(&self) -> Kernel {
        Scheme::<2>::kernel(&self.0)
    }
    fn rho0(&self) -> f64 {
        Scheme::<2>::rho0(&self.0)
    }
    fn sound_speed(&self) -> f64 {
        Scheme::<2>::sound_speed(&self.0)
    }
    fn kinematic_viscosity(&self) -> f64 {
        Scheme::<2>::kinematic_viscosity(&self.0)
    }
    fn pressure(&self, rho: f64) -> f64 {
        Scheme::<2>::pressure(&self.0, rho)
    }
    fn density(&self, p: f64) -> f64 {
        Scheme::<2>::density(&self.0, p)
    }
    fn rates(&self, ctx: &RateContext<'_, 2>, out: &mut Rates<2>) {
        self.0.rates(ctx, out)
    }
    fn update_fields(&self, ctx: &mut FieldContext<'_, 2>) {
        self.0.update_fields(ctx)
    }
    fn contributions(&self, _ctx: &RateContext<'_, 2>, i: usize) -> Vec<Contribution> {
        let c = |effect: &str, field, value| Contribution {
            effect: effect.into(),
            field,
            value,
        };
        vec![
            c("continuity", "rho", vec![5.0]),
            c("pressure", "u", vec![3.0, 4.0]),
            c("blowup", "u", vec![0.0, 1e9 * (i + 1) as f64]),
            c("diffusion", "rho", vec![-7.0]),
        ]
    }
    fn plan(&self) -> Option<PlanInfo> {
        None
    }
}

#[test]
fn the_report_names_the_largest_term_for_each_offender() {
    let text = taylor_green_text("[monitor]\ndensity_band = 0.05\n");
    let spec = parse_scene(&text, "t.toml").unwrap();
    let scheme = WithTerms(LoopReference::new(spec.scheme_params().unwrap()));
    let mut scene = spec.build_with(Box::new(scheme)).unwrap();
    scene.sim.particles.rho[3] = 1.5;
    let r = scene.sim.check().unwrap_err();
    let o = &r.offenders[0];
    // A density offender: the d(rho)/dt terms first, largest first.
    assert_eq!(
        o.largest_term().map(|t| t.effect.as_str()),
        Some("diffusion")
    );
    let Terms::Listed(terms) = &o.terms else {
        panic!("listed terms expected: {r}")
    };
    let names: Vec<&str> = terms.iter().map(|t| t.effect.as_str()).collect();
    assert_eq!(names, ["diffusion", "continuity", "blowup", "pressure"]);
    assert!(
        r.terms_at.starts_with("the failing state"),
        "{}",
        r.terms_at
    );
    let shown = r.to_string();
    assert!(
        shown.contains("largest term: diffusion on d(rho)/dt = -7"),
        "{shown}"
    );

    // A moving offender (energy): the d(u)/dt terms first.
    let text = taylor_green_text("[monitor]\nmax_energy_growth = 0.01\n");
    let spec = parse_scene(&text, "t.toml").unwrap();
    let scheme = WithTerms(LoopReference::new(spec.scheme_params().unwrap()));
    let mut energy = spec.build_with(Box::new(scheme)).unwrap();
    energy.sim.step().unwrap();
    let fast = fastest(&energy.sim);
    energy.sim.particles.u[fast] *= 10.0;
    let r = stop(&mut energy.sim);
    assert_eq!(r.check, Check::EnergyGrowth);
    assert_eq!(r.offenders[0].largest_term().unwrap().effect, "blowup");
}

#[test]
fn the_compiled_printed_diffusion_is_named_as_the_term_that_blew_up() {
    // The paper's §1 diffusion as printed, compiled (`ell = 1 m` restores its units), in
    // metres (dx = 2 mm): the density leaves the band within a few steps, driven by it.
    let text = dam_break_text("")
        .replace("resolution = 10 ", "resolution = 50 ")
        .replace("[scheme]\n", "[scheme]\nname = \"mueller2024_printed\"\n")
        .replace("delta = 0.1, ", "ell = 1.0, ");
    let mut scene = build(&text);
    let r = scene
        .sim
        .run_to(0.01)
        .expect_err("the printed term blows up in metres");
    assert_eq!((r.check, r.field.as_ref()), (Check::DensityBand, "rho"));
    assert!(r.step < 10, "caught only at step {}", r.step);
    for o in &r.offenders {
        let t = o.largest_term().expect("compiled schemes list their terms");
        assert_eq!(
            (t.effect.as_str(), t.field.as_ref()),
            ("diffusion", "rho"),
            "{r}"
        );
    }
    assert!(
        r.to_string()
            .contains("largest term: diffusion on d(rho)/dt"),
        "{r}"
    );
    // A checkpoint holds the reports: what report.json writes reads back as the report.
    let json = serde_json::to_string(&*r).unwrap();
    let back: MonitorReport = serde_json::from_str(&json).expect("reads back");
    assert_eq!(back, *r);
}

#[test]
fn hand_written_and_compiled_schemes_say_what_breakdown_they_give() {
    let text = taylor_green_text("[monitor]\ndensity_band = 0.05\n");
    let mut looped = build(&text.replace("[scheme]", "[scheme]\nimplementation = \"loop\""));
    looped.sim.particles.rho[3] = 1.5;
    let r = looped.sim.check().unwrap_err();
    assert_eq!(r.offenders[0].terms, Terms::HandWritten);
    assert!(
        r.to_string()
            .contains("no per-term breakdown (hand-written scheme)"),
        "{r}"
    );

    let mut compiled = build(&text);
    compiled.sim.particles.rho[3] = 1.5;
    let r = compiled.sim.check().unwrap_err();
    let Terms::Listed(terms) = &r.offenders[0].terms else {
        panic!("the compiled scheme lists its terms: {r}")
    };
    let names: Vec<&str> = terms.iter().map(|t| t.effect.as_str()).collect();
    assert!(
        names.contains(&"continuity") && names.contains(&"viscosity"),
        "{names:?}"
    );
}

#[test]
fn monitor_table_errors_point_at_their_key() {
    let text = taylor_green_text("[monitor]\nevry = 2\n");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    assert_eq!(e.key.as_deref(), Some("monitor.evry"));
    assert_eq!(e.location, Some((line_of(&text, "evry"), 1)));
    assert!(e.message.contains("did you mean `every`?"), "{e}");

    let text = taylor_green_text("[monitor]\naction = \"wrn\"\n");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    assert_eq!(e.key.as_deref(), Some("monitor.action"), "{e}");
    assert!(e.message.contains("did you mean `warn`?"), "{e}");

    let text = taylor_green_text("[monitor]\nevery = 0\n");
    let e = build_scene(&text, "x.toml").err().unwrap();
    assert_eq!(e.key.as_deref(), Some("monitor.every"));
    assert_eq!(e.location.map(|l| l.0), Some(line_of(&text, "every = 0")));

    let text = taylor_green_text("[monitor]\nmin_pair_distance = -0.1\n");
    let e = build_scene(&text, "x.toml").err().unwrap();
    assert_eq!(e.key.as_deref(), Some("monitor.min_pair_distance"));

    let text = taylor_green_text("[monitor]\ndensity_band = 0\n");
    let e = build_scene(&text, "x.toml").err().unwrap();
    assert_eq!(e.key.as_deref(), Some("monitor.density_band"));
    assert!(e.message.contains("positive"), "{e}");

    // The older spelling still sets the band; `[monitor]` replaces it.
    let old = taylor_green_text("").replace("[run]\n", "[run]\ndensity_band = 0.07\n");
    assert_eq!(build(&old).sim.config.monitor.density_band, 0.07);
    let both = old.replace("[run]\n", "[monitor]\ndensity_band = 0.03\n\n[run]\n");
    assert_eq!(build(&both).sim.config.monitor.density_band, 0.03);
}

/// A fresh, empty folder under `target/`.
fn out_dir(tag: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("monitor-{tag}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run_sph(scene_text: &str, dir: &std::path::Path) -> std::process::Output {
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, scene_text).unwrap();
    Command::new(env!("CARGO_BIN_EXE_sph"))
        .args(["run", scene.to_str().unwrap(), "--quiet", "--out"])
        .arg(dir.join("out"))
        .output()
        .expect("sph runs")
}

#[test]
fn a_stopped_run_writes_the_report_and_the_flagged_failing_state() {
    // The paper's §1 diffusion as printed, in metres: blows up within a few steps.
    let text = dam_break_text("")
        .replace("[scheme]\n", "[scheme]\nimplementation = \"loop\"\n")
        .replace("\"diffusion\", ", "\"diffusion_printed\", ")
        .replace("delta = 0.1, ", "")
        .replace("resolution = 10 ", "resolution = 20 ");
    let dir = out_dir("stop");
    let run = run_sph(&text, &dir);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("monitor stopped at step"), "{stderr}");
    let out = dir.join("out");
    let report = std::fs::read_to_string(out.join("report.txt")).unwrap();
    assert!(report.starts_with("monitor stopped at step"), "{report}");
    assert!(
        report.contains("no per-term breakdown (hand-written scheme)"),
        "{report}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let stopped = &json["stopped"];
    assert_eq!(stopped["check"], "density_band");
    assert_eq!(stopped["field"], "rho");
    assert_eq!(json["scene"], "dam_break");
    let worst = stopped["offenders"][0]["id"].as_u64().unwrap();
    assert!(
        stopped["offenders"][0]["position"]
            .as_array()
            .unwrap()
            .len()
            == 2
    );
    assert!(out.join("last_good.vtu").is_file());
    // The failing state carries `flagged`, 2 at the worst offender.
    let vtk = sph_runtime::output::read_vtu(&out.join("failed.vtu")).unwrap();
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        panic!("not an unstructured grid")
    };
    let vtkio::model::Piece::Inline(piece) = &pieces[0] else {
        panic!("not inline")
    };
    let array = |name: &str| {
        piece
            .data
            .point
            .iter()
            .find_map(|a| match a {
                vtkio::model::Attribute::DataArray(d) if d.name == name => Some(d.data.clone()),
                _ => None,
            })
            .unwrap_or_else(|| panic!("no {name}"))
    };
    let flagged: Vec<u8> = array("flagged").cast_into().unwrap();
    let ids: Vec<u64> = array("id").cast_into().unwrap();
    let k = ids.iter().position(|&i| i == worst).unwrap();
    assert_eq!(flagged[k], 2);
    let listed = stopped["offenders"].as_array().unwrap().len();
    assert_eq!(flagged.iter().filter(|&&f| f > 0).count(), listed);
}

#[test]
fn a_warning_run_finishes_and_appends_its_warnings_to_the_report() {
    // Every lattice neighbour is nearer than 1.5 spacings: one warning episode.
    let text = taylor_green_text("[monitor]\naction = \"warn\"\nmin_pair_distance = 1.5\n")
        .replace("end_time = 1.0", "end_time = 0.005")
        .replace("output_interval = 0.05", "output_interval = 0.001");
    let dir = out_dir("warn");
    let run = run_sph(&text, &dir);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(0), "{stderr}");
    assert_eq!(
        stderr.matches("warning: monitor warning at step 1").count(),
        1,
        "{stderr}"
    );
    let out = dir.join("out");
    let report = std::fs::read_to_string(out.join("report.txt")).unwrap();
    assert!(report.starts_with("the run finished"), "{report}");
    assert!(
        report.contains("particles too close [pair_distance]"),
        "{report}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    assert!(json["stopped"].is_null());
    assert_eq!(json["warnings"][0]["check"], "pair_distance");
    assert!(json["warnings"][0]["repeated"].as_u64().unwrap() >= 1);
    assert!(!out.join("failed.vtu").exists());
}

#[test]
fn the_momentum_pass_finds_each_rows_closest_neighbour() {
    // The generated momentum pass folds min r² into its pair loop (`Rates::min_r2`); it must
    // equal the closest neighbour over the pair list at the positions it was computed at.
    let mut scene = build(&dam_break_text(""));
    let sim = &mut scene.sim;
    sim.step().unwrap();
    let p = &sim.particles;
    assert_eq!(sim.rates.min_r2.len(), p.len());
    for i in p.fluid() {
        let brute = sim
            .pairs
            .row(i)
            .iter()
            .map(|&j| j as usize)
            .filter(|&j| j != i)
            .map(|j| sim.domain.delta(&p.x[i], &p.x[j]).norm_squared())
            .fold(f64::INFINITY, f64::min);
        assert_eq!(sim.rates.min_r2[i], brute, "particle {i}");
    }
    // With the check on by default, a clean step does not trip it.
    assert!(sim.config.monitor.min_pair_distance.is_some());
}
