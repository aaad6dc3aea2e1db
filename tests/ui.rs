//! Compile-time diagnostics of `sph_scheme!`: every `tests/ui/fail/*.rs` must be rejected with
//! exactly the errors in its `.stderr` (each pointing at the offending token). The blocks that
//! must compile are tests of the suite (`tests/suite/ui_pass/`), so trybuild only checks
//! (`cargo check`) and never builds the dependencies.
//!
//! Regenerate the expected output with `TRYBUILD=overwrite cargo test --release --test ui`.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/fail/*.rs");
}
