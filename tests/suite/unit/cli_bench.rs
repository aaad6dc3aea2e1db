//! `sph bench`'s report (`src/cli/bench.rs`).

use sph::cli::bench::report;
use sph_runtime::StepProfile;
use std::time::Duration;

#[test]
fn the_report_gives_median_quartiles_and_shares() {
    let profile = StepProfile {
        steps: 4,
        total: Duration::from_millis(40),
        neighbours: Duration::from_millis(10),
        rates: Duration::from_millis(20),
        pair_evaluations: 4_000_000,
        ..StepProfile::default()
    };
    let mut steps: Vec<Duration> = [13, 9, 8, 10].map(Duration::from_millis).to_vec();
    let text = report(&profile, &mut steps, 1000);
    assert!(
        text.contains("median 10.000 ms (quartiles 9.000 to 10.000 ms)"),
        "{text}"
    );
    assert!(
        text.contains("particle-steps per second (fluid and wall particles): 1.000e5"),
        "{text}"
    );
    assert!(text.contains("2.000e8 (1000000 per step)"), "{text}");
    assert!(text.contains("neighbours 25.0%"), "{text}");
    assert!(text.contains("rate passes 50.0%"), "{text}");
    assert!(text.contains("rest 25.0%"), "{text}");
}
