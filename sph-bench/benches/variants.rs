//! Time per step of every library scheme (issue 5's variant table), against the paper's
//! scheme measured interleaved with it.
//!
//! Each scheme runs the hydrostatic tank (H/dx = 40, serial) for 300 steps with the scene's
//! effects mapped onto its own ([`sph::scenes::variant::with_scheme`]); then one whole
//! `Simulation::step` (neighbour search, wall model, every pass, integration, after-step
//! updates) is timed again and again from that state, restored untimed before each step.
//! Each criterion sample steps the scheme and `mueller2024` (from its own 300-step state)
//! alternately; the bench prints the median ms/step and the median per-sample ratio to
//! `mueller2024`, with quartiles: the shared machine's speed drifts more than the differences.
//!
//! `monaghan2000` runs with its `artificial_stress` on.
//!
//! Run: `cargo bench --bench variants` (filter with e.g. `-- edac`).

mod common;

use common::{quantiles, step_from, Snapshot};
use criterion::{criterion_group, criterion_main, Criterion};
use sph::scenes::spec::{SceneSpec, ThreadsSpec};
use sph::scenes::variant::with_scheme;
use sph::schemes::{find_scheme, library, LibraryScheme};
use sph_runtime::Simulation;
use std::time::Duration;

/// The tank with `scheme`, serial, after 300 steps, and that state.
fn tank(scheme: &LibraryScheme) -> (Simulation<2>, Snapshot) {
    let mut spec = SceneSpec::builtin("hydrostatic_tank").expect("built-in");
    spec.run.threads = ThreadsSpec::Serial;
    let mut spec = with_scheme(&spec, scheme);
    if scheme.name == "monaghan2000" {
        // What the scheme adds: its artificial stress, evaluated on every pair (zero in
        // the tank, where no pressure is negative, but computed all the same).
        spec.scheme.set_effect("artificial_stress", true);
    }
    let mut sim = spec.build().expect("builds").sim;
    for _ in 0..300 {
        sim.step().expect("step");
    }
    let snap = Snapshot::of(&sim);
    (sim, snap)
}

fn step_per_scheme(c: &mut Criterion) {
    let (mut reference, reference_snap) = tank(&find_scheme("mueller2024").expect("library"));
    let mut group = c.benchmark_group("variants");
    group
        .measurement_time(Duration::from_secs(8))
        .sample_size(40);
    let mut summary = Vec::new();
    for scheme in library() {
        let (mut sim, snap) = tank(&scheme);
        let (mut ratios, mut per_step) = (Vec::new(), Vec::new());
        group.bench_function(scheme.name, |bench| {
            bench.iter_custom(|iters| {
                let (mut t_it, mut t_ref) = (Duration::ZERO, Duration::ZERO);
                for k in 0..iters {
                    if k % 2 == 0 {
                        t_it += step_from(&mut sim, &snap);
                        t_ref += step_from(&mut reference, &reference_snap);
                    } else {
                        t_ref += step_from(&mut reference, &reference_snap);
                        t_it += step_from(&mut sim, &snap);
                    }
                }
                ratios.push(t_it.as_secs_f64() / t_ref.as_secs_f64());
                per_step.push(1e3 * t_it.as_secs_f64() / iters as f64);
                t_it
            })
        });
        if ratios.is_empty() {
            continue; // filtered out
        }
        let samples = ratios.len();
        let ms = quantiles(&mut per_step)(0.5);
        let q = quantiles(&mut ratios);
        summary.push(format!(
            "{:<20} {ms:.3} ms/step, {:.3} x mueller2024 (quartiles {:.3} .. {:.3}, {samples} samples, {} pairs)",
            scheme.name,
            q(0.5),
            q(0.25),
            q(0.75),
            snap.pairs.len()
        ));
    }
    group.finish();
    eprintln!(
        "variants: hydrostatic tank after 300 steps, {} particles, serial",
        reference_snap.particles.len()
    );
    for line in summary {
        eprintln!("{line}");
    }
}

criterion_group!(benches, step_per_scheme);
criterion_main!(benches);
