//! Unit tests of `sph::study::runner` (`src/study/runner.rs`), here so that the library is compiled once.

use sph::study::plan::{CasePlan, StudyPlan};
use sph::study::runner::*;

#[test]
fn median_of_odd_and_even_counts() {
    assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
    assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
    assert_eq!(median(&[]), None);
}

#[test]
fn a_3d_level_that_breaks_a_periodic_axis_is_recorded_invalid() {
    // taylor_green_3d is 0.2 L deep along a periodic z: at 20 that is 4 spacings, under
    // twice the Gaussian's reach (3 h = 3.9 dx); at 42 it is no whole number of spacings.
    let plan = StudyPlan {
        name: "t".into(),
        cases: vec![CasePlan::new("taylor_green_3d", &[20, 42])],
        repeats: 1,
        threads: vec![1],
    };
    let runs = plan.runs();
    let [short, ragged] =
        [(0, "twice the interaction radius"), (1, "multiples of dx")].map(|(k, why)| {
            let row = measure(&plan, &runs[k]);
            assert!(
                row.status.starts_with("invalid: ")
                    && row.status.contains("periodic axis 2")
                    && row.status.contains(why),
                "{}",
                row.status
            );
            row
        });
    for row in [&short, &ragged] {
        assert_eq!(
            (row.case.as_str(), row.error, row.steps),
            ("taylor_green_3d", None, 0)
        );
        assert!(row.wall_s_1_runs.is_empty());
    }
}
