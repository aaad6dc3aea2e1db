//! The generated solver against a plain hand-written one (issue 15): the default dam break
//! (`scenes/dam_break.toml`: the paper's scheme with δ-SPH diffusion, artificial viscosity,
//! Adami walls, kick-drift-kick with an adaptive step) and
//! `sph::reference::plain_dam_break` (one fused pass, cell-ordered arrays, no stored pairs,
//! DBC walls, the Verlet scheme at a fixed step), at the same resolution, one thread each.
//!
//! Besides criterion's own timing of a step of each, the bench times them interleaved (20
//! steps of one, then 20 of the other, 15 rounds) and prints the medians and quartiles of
//! the time per step, the time per simulated second (a step's time over its `dt`: the
//! generated solver's mean `dt` over the round), and the median of the per-round ratios,
//! for a/dx = 40 and 100. The surge-front accuracy of each at a/dx = 40 is measured by
//! `validation_dam_break` and `plain_baseline` in the test suite.
//!
//! Run: `cargo bench --bench baseline`.

mod common;

use common::quantiles;
use criterion::{criterion_group, criterion_main, Criterion};
use sph::reference::plain_dam_break::PlainDamBreak;
use sph::scenes::spec::{SceneSpec, ThreadsSpec};
use sph::scenes::Scene;
use std::time::{Duration, Instant};

fn generated(resolution: usize) -> Scene {
    let mut spec = SceneSpec::builtin("dam_break").expect("built-in");
    spec.discretisation.resolution = resolution;
    spec.run.threads = ThreadsSpec::Serial;
    spec.build().expect("builds")
}

/// Seconds per step and seconds per simulated second of `n` steps.
fn time_generated(scene: &mut Scene, n: usize) -> (f64, f64) {
    let (t0, start) = (scene.sim.time(), Instant::now());
    for _ in 0..n {
        scene.sim.step().expect("step");
    }
    let wall = start.elapsed().as_secs_f64();
    (wall / n as f64, wall / (scene.sim.time() - t0))
}

fn time_plain(sim: &mut PlainDamBreak, n: usize) -> (f64, f64) {
    let (t0, start) = (sim.time, Instant::now());
    for _ in 0..n {
        sim.step();
    }
    let wall = start.elapsed().as_secs_f64();
    (wall / n as f64, wall / (sim.time - t0))
}

fn interleaved(resolution: usize) {
    let (mut a, mut b) = (generated(resolution), PlainDamBreak::new(resolution));
    time_generated(&mut a, 20);
    time_plain(&mut b, 20);
    let (mut per_step, mut per_second) = ([Vec::new(), Vec::new()], [Vec::new(), Vec::new()]);
    let (mut step_ratio, mut second_ratio) = (Vec::new(), Vec::new());
    for _ in 0..15 {
        let ga = time_generated(&mut a, 20);
        let pb = time_plain(&mut b, 20);
        per_step[0].push(ga.0);
        per_step[1].push(pb.0);
        per_second[0].push(ga.1);
        per_second[1].push(pb.1);
        step_ratio.push(ga.0 / pb.0);
        second_ratio.push(ga.1 / pb.1);
    }
    let q = |v: &mut Vec<f64>, scale: f64| {
        let q = quantiles(v);
        format!(
            "{:.3} ({:.3} to {:.3})",
            scale * q(0.5),
            scale * q(0.25),
            scale * q(0.75)
        )
    };
    println!(
        "dam break a/dx = {resolution}: generated {} particles, plain {} particles",
        a.sim.particles.len(),
        b.len()
    );
    println!(
        "  ms per step, median (quartiles): generated {}, plain {}; generated / plain {}",
        q(&mut per_step[0], 1e3),
        q(&mut per_step[1], 1e3),
        q(&mut step_ratio, 1.0)
    );
    println!(
        "  s per simulated second: generated {}, plain {}; generated / plain {}",
        q(&mut per_second[0], 1.0),
        q(&mut per_second[1], 1.0),
        q(&mut second_ratio, 1.0)
    );
}

fn baseline(c: &mut Criterion) {
    // One thread for both: the generated solver's serial code still calls rayon in its
    // neighbour search, which would otherwise run on a pool of every core.
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()
        .expect("the global pool, set before any use");
    for resolution in [40, 100] {
        interleaved(resolution);
    }
    let mut group = c.benchmark_group("dam_break_step_a_dx_100");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(10));
    let mut a = generated(100);
    group.bench_function("generated", |bench| {
        bench.iter(|| a.sim.step().expect("step"))
    });
    let mut b = PlainDamBreak::new(100);
    group.bench_function("plain", |bench| bench.iter(|| b.step()));
    group.finish();
}

criterion_group!(benches, baseline);
criterion_main!(benches);
