//! Kernel evaluation: the runtime's one evaluator of compiled kernel descriptors
//! (`Kernel::w_f`, Horner's rule on each piece) against the closed forms the runtime had
//! before kernels were items (written out here), side by side in one run, on 4096 distances
//! spread over the support (as a pair list's are: ~15% beyond it, where both return at once).
//!
//! Run: `cargo bench --bench kernels`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use sph::kernels::{CUBIC_SPLINE, GAUSSIAN, WENDLAND_C2};
use sph_runtime::kernel::{Kernel, KernelChoice, SmoothingKernel};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Duration;

const N: usize = 4096;

/// Wendland C2's closed form (2D).
#[inline(always)]
fn wendland_c2(inv_h: f64, sigma: f64, r2: f64) -> (f64, f64) {
    let q = r2.sqrt() * inv_h;
    if q >= 2.0 {
        return (0.0, 0.0);
    }
    let t = 1.0 - 0.5 * q;
    let t3 = t * t * t;
    (
        sigma * t3 * t * (2.0 * q + 1.0),
        5.0 * sigma * t3 * inv_h * inv_h,
    )
}

/// The cubic spline's closed form (2D).
#[inline(always)]
fn cubic_spline(inv_h: f64, sigma: f64, r2: f64) -> (f64, f64) {
    let q = r2.sqrt() * inv_h;
    let ih2 = inv_h * inv_h;
    if q < 1.0 {
        (
            sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q),
            sigma * (3.0 - 2.25 * q) * ih2,
        )
    } else if q < 2.0 {
        let t = 2.0 - q;
        (sigma * 0.25 * t * t * t, sigma * 0.75 * t * t / q * ih2)
    } else {
        (0.0, 0.0)
    }
}

/// The Gaussian's closed form (2D), cut at 3h.
#[inline(always)]
fn gaussian(inv_h2: f64, sigma: f64, support2: f64, r2: f64) -> (f64, f64) {
    if r2 >= support2 {
        return (0.0, 0.0);
    }
    let w = sigma * (-r2 * inv_h2).exp();
    (w, 2.0 * inv_h2 * w)
}

fn distances(support: f64) -> Vec<f64> {
    // a fixed low-discrepancy spread over [0, 1.08 support)
    (0..N)
        .map(|i| {
            let u = (i as f64 * 0.618_033_988_749_895).fract();
            (1.08 * support * u.sqrt()).powi(2)
        })
        .collect()
}

fn sum(r2: &[f64], f: impl Fn(f64) -> (f64, f64)) -> f64 {
    r2.iter().fold(0.0, |acc, &r2| {
        let (w, g) = f(black_box(r2));
        acc + w + g
    })
}

fn kernels(c: &mut Criterion) {
    let h = 0.013;
    let cases: [(&str, KernelChoice); 3] = [
        ("wendland_c2", KernelChoice::of(&WENDLAND_C2)),
        ("cubic_spline", KernelChoice::of(&CUBIC_SPLINE)),
        (
            "gaussian_3h",
            KernelChoice {
                def: &GAUSSIAN,
                support: 3.0,
            },
        ),
    ];
    for (name, choice) in cases {
        let k = Kernel::new(choice, h, 2);
        let r2 = distances(k.support());
        let mut group = c.benchmark_group(format!("kernels/{name}"));
        group.throughput(Throughput::Elements(N as u64));
        group.bench_function("descriptor", |b| b.iter(|| sum(&r2, |r2| k.w_f(r2))));
        let inv_h = 1.0 / h;
        match name {
            "wendland_c2" => {
                let sigma = 7.0 / (4.0 * PI * h * h);
                group.bench_function("closed_form", |b| {
                    b.iter(|| sum(&r2, |r2| wendland_c2(inv_h, sigma, r2)))
                });
            }
            "cubic_spline" => {
                let sigma = 10.0 / (7.0 * PI * h * h);
                group.bench_function("closed_form", |b| {
                    b.iter(|| sum(&r2, |r2| cubic_spline(inv_h, sigma, r2)))
                });
            }
            _ => {
                let sigma = 1.0 / (PI * h * h);
                let s2 = (3.0 * h) * (3.0 * h);
                group.bench_function("closed_form", |b| {
                    b.iter(|| sum(&r2, |r2| gaussian(inv_h * inv_h, sigma, s2, r2)))
                });
            }
        }
        group.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(30)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2));
    targets = kernels
}
criterion_main!(benches);
