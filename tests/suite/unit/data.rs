//! Unit tests of `sph::data` (`src/data.rs`), here so that the library is compiled once.

use sph::data::*;

#[test]
fn every_file_parses_and_names_its_source() {
    for (name, _) in FILES {
        let t = table(name).unwrap();
        assert!(!t.source.is_empty(), "{name}: no source line");
        assert!(t.source[0].starts_with("source:"), "{name}");
        assert!(!t.rows.is_empty(), "{name}");
        assert!(t.rows.iter().all(|r| r.len() == t.columns.len()), "{name}");
    }
    assert!(table("nothing.csv").is_none());
}

#[test]
fn interpolation_is_linear_between_points() {
    let p = [(0.0, 0.0), (1.0, 2.0), (3.0, 3.0)];
    assert_eq!(interpolate(&p, 0.5), 1.0);
    assert_eq!(interpolate(&p, 2.0), 2.5);
    assert_eq!(interpolate(&p, 1.0), 2.0);
    assert_eq!(interpolate(&p, 4.0), 3.5);
}
