//! Unit tests of `sph::study::plan` (`src/study/plan.rs`), here so that the library is compiled once.

use sph::study::plan::*;

#[test]
fn every_run_of_the_shipped_plans_is_a_valid_scene() {
    for plan in [StudyPlan::quick(), StudyPlan::full(), StudyPlan::three_d()] {
        for run in plan.runs() {
            let spec = run
                .spec
                .as_ref()
                .unwrap_or_else(|e| panic!("{} {} {}: {e}", plan.name, run.case.name, run.config));
            spec.physics()
                .unwrap_or_else(|e| panic!("{} {} {}: {e}", plan.name, run.case.name, run.config));
        }
    }
}

#[test]
fn configurations_vary_one_axis_and_drop_repeats() {
    let plan = StudyPlan {
        name: "t".into(),
        cases: vec![CasePlan::new("taylor_green", &[16, 24])
            .vary("shifting", &["on", "off"])
            .vary("kernel", &["wendland_c2"])],
        repeats: 1,
        threads: vec![1],
    };
    let runs = plan.runs();
    // shifting=on is the baseline again: left out.
    let labels: Vec<(String, usize)> = runs.iter().map(|r| (r.config.clone(), r.level)).collect();
    assert_eq!(
        labels,
        [
            ("baseline".to_string(), 16),
            ("baseline".to_string(), 24),
            ("shifting=off".to_string(), 16),
            ("shifting=off".to_string(), 24),
            ("kernel=wendland_c2".to_string(), 16),
            ("kernel=wendland_c2".to_string(), 24),
        ]
    );
    let spec = runs[2].spec.as_ref().unwrap();
    assert!(spec.shifting.is_none());
    assert_eq!(spec.discretisation.resolution, 16);
    assert_eq!(spec.run.end_time, 2.0);
}

#[test]
fn unknown_cases_are_named() {
    let e = StudyPlan::quick()
        .only_cases(&["taylor_gren".into()])
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("taylor_gren") && e.contains("did you mean `taylor_green`"),
        "{e}"
    );
    let p = StudyPlan::quick()
        .only_cases(&["poiseuille".into()])
        .unwrap();
    assert_eq!(p.cases.len(), 1);
}

#[test]
fn every_level_of_the_3d_plan_builds_its_periodic_axes_included() {
    // A periodic axis must be a whole number of spacings and at least twice the kernel's
    // reach; the plan's levels are chosen so (the runner would record `invalid:` otherwise).
    let plan = StudyPlan::three_d();
    let runs = plan.runs();
    assert!(runs.iter().all(|r| r.case.dimension == 3));
    for run in &runs {
        let spec = run.spec.as_ref().unwrap();
        assert_eq!(spec.dimension, 3);
        if let Err(e) = spec.build_3d() {
            panic!("{} {} @ {}: {e}", run.case.name, run.config, run.level);
        }
    }
}

#[test]
fn plans_are_found_by_name() {
    for name in PLAN_NAMES {
        assert_eq!(StudyPlan::named(name).unwrap().name, *name);
    }
    assert!(StudyPlan::named("2d").is_none());
}
