//! What building a scene of bodies costs, and what probes cost per step (issue 12).
//!
//! - `build`: the tank of `scenes/hydrostatic_probes.toml` at H/dx = 708, 1.0025·10⁶ fluid particles
//!   (and its wall layers): the lattice cut from the shapes, the initial fields, and the
//!   whole `SceneSpec::build` (which also sets up the simulation: the first neighbour search
//!   and rates);
//! - `probes`: the same tank at H/dx = 40 (3200 fluid particles, serial), one step against one
//!   reading of 10 point probes; the bench prints the median ratio.
//!
//! Run: `cargo bench --bench scenes`.

use criterion::{criterion_group, criterion_main, Criterion};
use sph::scenes::bodies;
use sph::scenes::probes::{ProbeSpec, Quantity};
use sph::scenes::spec::{SceneSpec, ThreadsSpec};
use std::time::{Duration, Instant};

fn tank(resolution: usize) -> SceneSpec {
    let mut spec = SceneSpec::builtin("hydrostatic_probes").expect("built-in");
    spec.discretisation.resolution = resolution;
    spec
}

fn build(c: &mut Criterion) {
    let spec = tank(708);
    let g = &spec.geometry;
    let params = spec.scheme_params().expect("params");
    let dx = spec.dx();
    let n = bodies::build::<2>(&spec, g, dx, &params)
        .expect("builds")
        .layout
        .particles
        .n_fluid();
    assert!(n >= 1_000_000, "{n} fluid particles");
    println!("{n} fluid particles");
    let mut group = c.benchmark_group("build_1e6_fluid");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(20));
    group.bench_function("bodies", |b| {
        b.iter(|| bodies::build::<2>(&spec, g, dx, &params).expect("builds"))
    });
    group.bench_function("scene", |b| b.iter(|| spec.build().expect("builds")));
    group.finish();
}

fn probes(c: &mut Criterion) {
    let mut spec = tank(40);
    spec.run.threads = ThreadsSpec::Serial;
    spec.probes = (0..10)
        .map(|k| ProbeSpec {
            name: format!("p{k}"),
            quantity: Quantity::Pressure,
            at: Some(vec![0.2 + 0.16 * k as f64, 0.5]),
            from: None,
            to: None,
            points: None,
            body: None,
        })
        .collect();
    let mut scene = spec.build().expect("builds");
    for _ in 0..100 {
        scene.sim.step().expect("step");
    }
    let mut ratios = Vec::new();
    let mut group = c.benchmark_group("probes_10_vs_step");
    group.bench_function("step", |b| b.iter(|| scene.sim.step().expect("step")));
    group.bench_function("probes", |b| b.iter(|| scene.probes.values(&scene.sim)));
    group.finish();
    for _ in 0..200 {
        let t = Instant::now();
        scene.sim.step().expect("step");
        let step = t.elapsed().as_secs_f64();
        let t = Instant::now();
        std::hint::black_box(scene.probes.values(&scene.sim));
        ratios.push(t.elapsed().as_secs_f64() / step);
    }
    ratios.sort_by(f64::total_cmp);
    println!(
        "10 probes / one step, 3200 fluid particles, serial: median {:.2}% (200 pairs)",
        100.0 * ratios[100]
    );
}

criterion_group!(benches, build, probes);
criterion_main!(benches);
