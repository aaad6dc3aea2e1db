//! Unit tests of `sph::study::summary` (`src/study/summary.rs`), here so that the library is compiled once.

use sph::study::summary::*;

#[test]
fn families_are_the_axis_varied() {
    assert_eq!(family("baseline"), "baseline");
    assert_eq!(family("kernel=wendland_c2"), "kernel");
    assert_eq!(family("kernel=wendland_c2+h_over_dx=2.0"), "kernel");
}
