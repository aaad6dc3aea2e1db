//! A step in 3D against a step in 2D (issue 17): the 3D hydrostatic tank
//! (the scene `hydrostatic_tank_3d`, `dx = H/20`: 8 000 fluid and 8 652 wall particles) and the 2D
//! scene `hydrostatic_tank` at `resolution = 64` (8 192 fluid particles), both serial, after
//! 200 steps of gravity ramp. Besides criterion's figures the bench prints, for 200 more
//! steps of each taken in turn, the median time per step, particle-steps per second, stored
//! pairs per particle and the pair evaluations per second of the rate passes
//! (`sph_runtime::StepProfile`).
//!
//! Run: `cargo bench --bench three_d`.

use criterion::{criterion_group, criterion_main, Criterion};
use sph::scenes::spec::{SceneSpec, ThreadsSpec};
use std::time::Instant;

/// One simulation of either dimension, stepped and profiled.
trait Stepped {
    fn step(&mut self);
    fn particles(&self) -> usize;
    fn pairs(&self) -> usize;
    fn reset(&mut self);
    fn pair_rate(&self) -> f64;
}

impl<const D: usize> Stepped for sph_runtime::Simulation<D> {
    fn step(&mut self) {
        sph_runtime::Simulation::step(self).expect("step");
    }
    fn particles(&self) -> usize {
        self.particles.len()
    }
    fn pairs(&self) -> usize {
        self.pairs.len()
    }
    fn reset(&mut self) {
        self.reset_profile();
    }
    fn pair_rate(&self) -> f64 {
        self.profile().pair_rate()
    }
}

fn three_d(c: &mut Criterion) {
    let mut spec = SceneSpec::builtin("hydrostatic_tank").expect("built-in");
    spec.discretisation.resolution = 64;
    spec.run.threads = ThreadsSpec::Serial;
    let mut spec_3d = SceneSpec::builtin("hydrostatic_tank_3d").expect("built-in");
    spec_3d.discretisation.resolution = 20;
    spec_3d.run.threads = ThreadsSpec::Serial;
    let mut runs: Vec<(&str, Box<dyn Stepped>)> = vec![
        ("2d_tank_64", Box::new(spec.build().expect("builds").sim)),
        (
            "3d_tank_20",
            Box::new(spec_3d.build_3d().expect("builds").sim),
        ),
    ];
    for (_, sim) in runs.iter_mut() {
        for _ in 0..200 {
            sim.step();
        }
    }
    let mut group = c.benchmark_group("tank_step");
    group.sample_size(20);
    for (name, sim) in runs.iter_mut() {
        group.bench_function(*name, |b| b.iter(|| sim.step()));
    }
    group.finish();
    let mut times: Vec<Vec<f64>> = vec![Vec::new(); runs.len()];
    for (_, sim) in runs.iter_mut() {
        sim.reset();
    }
    for _ in 0..200 {
        for (k, (_, sim)) in runs.iter_mut().enumerate() {
            let t = Instant::now();
            sim.step();
            times[k].push(t.elapsed().as_secs_f64());
        }
    }
    for ((name, sim), t) in runs.iter().zip(&mut times) {
        t.sort_by(f64::total_cmp);
        let median = t[t.len() / 2];
        let n = sim.particles();
        println!(
            "{name}: {n} particles, median {:.3} ms per step (quartiles {:.3}-{:.3}), {:.3e} particle-steps/s, {:.1} stored pairs per particle, {:.3e} pair evaluations/s",
            1e3 * median,
            1e3 * t[t.len() / 4],
            1e3 * t[3 * t.len() / 4],
            n as f64 / median,
            sim.pairs() as f64 / n as f64,
            sim.pair_rate()
        );
    }
}

criterion_group!(benches, three_d);
criterion_main!(benches);
