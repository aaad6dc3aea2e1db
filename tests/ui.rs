//! Compile-time diagnostics of `sph_scheme!`: every `tests/ui/fail/*.rs` must be rejected with
//! exactly the errors in its `.stderr` (each pointing at the offending token), and every
//! `tests/ui/pass/*.rs` must compile and run from a crate that depends only on `sph`.
//!
//! Regenerate the expected output with `TRYBUILD=overwrite cargo test --release --test ui`.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/fail/*.rs");
    t.pass("tests/ui/pass/*.rs");
}
