//! Unit tests of `sph::format` (`src/format.rs`), here so that the library is compiled once.

use sph::format::*;

#[test]
fn csv_numbers_stay_short_and_exact() {
    for v in [
        0.0,
        0.05,
        1.0,
        1234.5,
        1e-20,
        6.02e23,
        0.1 + 0.2,
        -3.5e-7,
        4.0269198444479607e-7,
    ] {
        let s = csv_number(v);
        assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
        assert!(s.len() <= 24, "{s}");
    }
    assert_eq!(csv_number(0.05), "0.05");
    assert_eq!(csv_number(1e-20), "1e-20");
}

#[test]
fn three_significant_figures() {
    assert_eq!(sig3(0.012345), "0.0123");
    assert_eq!(sig3(1.2345), "1.23");
    assert_eq!(sig3(123.45), "123");
    assert_eq!(sig3(1234.5), "1234");
    assert_eq!(sig3(0.0001234), "1.23e-4");
    assert_eq!(percent(Some(0.01234)), "1.23%");
    assert_eq!(seconds(None), "–");
    assert_eq!(tick(20.0), "20");
    assert_eq!(tick(0.05), "0.05");
    assert_eq!(tick(2e-4), "2e-4");
}
