//! The integration tests, in one binary so that the suite links the library once
//! (`cargo test --release --test suite`; one file with `cargo test --release --test suite
//! stability::`). Each module was a test file of its own and keeps its own docs; `unit/` holds
//! the library's unit tests, one file per module of `src/` (the library itself builds no
//! unit-test harness: that would compile it, with its generated schemes, a second time).
//!
//! The long tier is the `#[ignore]`d tests of `stability_long` and `variants`:
//! `cargo test --release --test suite stability_long -- --ignored`.

mod common;
mod unit;

mod after_step;
mod bad_scenes;
mod bodies;
mod body_force_time;
mod cli;
mod decomposition;
mod delta_sph;
mod density_summation;
mod distributed;
mod effects;
mod generated_vs_reference;
mod kernel_cache;
mod kernels;
mod memory_use;
mod monitor;
mod neighbours_dam_break;
mod plain_baseline;
mod readme_findings;
mod reference_agreement;
mod reorder;
mod resume;
mod scheme_checks;
mod stability;
mod stability_guard;
mod stability_long;
mod study;
mod validation_3d;
mod validation_buchner;
mod validation_cavity;
mod validation_central_force;
mod validation_couette;
mod validation_dam_break;
mod validation_elliptical_drop;
mod validation_hydrostatic;
mod validation_poiseuille;
mod validation_rotating_disc;
mod validation_taylor_green;
mod variants;
mod viscous_laplacian;

/// The blocks that must compile in a user's crate (the passing half of the macro's UI
/// tests; the failing half is `tests/ui.rs`): each compiles as part of this crate, which
/// depends on `sph` like a user's, and runs as a test.
mod ui_pass {
    mod corrected_diffusion;
    mod extends_mueller2024;
    mod fourtakas_tait_diffusion;
    mod maths_functions;
    mod minimal;
    mod paper_scheme_in_user_crate;
    mod pow_negative_power;
    mod run_constants_in_rate_terms;
    mod specialised_and_generic_effect_sets;
    mod wendland_c4_kernel;
}
mod free_surface_dam_break;
mod fuzz_scenes;
mod validation_free_disc;
