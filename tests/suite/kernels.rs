//! The library's kernels, compiled from their kernel items (`src/kernels/`), against
//! independent references: the closed forms the runtime used before kernels were items
//! (written out here by hand), quadrature of `int W dV`, a finite difference of `W` for
//! `F = -(1/r) dW/dr`, and the lattice sum.

use sph::kernels::{CUBIC_SPLINE, GAUSSIAN, LIBRARY, WENDLAND_C2};
use sph::runtime::kernel::{Kernel, KernelChoice, SmoothingKernel};
use std::f64::consts::PI;

/// `(W, F)` of the closed forms, `q = r/h`, in `dim` dimensions.
fn closed_form(name: &str, cutoff: f64, h: f64, dim: usize, r: f64) -> (f64, f64) {
    let q = r / h;
    let hd = h.powi(dim as i32);
    match name {
        "wendland_c2" => {
            let sigma = [0.0, 7.0 / (4.0 * PI), 21.0 / (16.0 * PI)][dim - 1] / hd;
            if q >= 2.0 {
                return (0.0, 0.0);
            }
            let t = 1.0 - 0.5 * q;
            (
                sigma * t.powi(4) * (2.0 * q + 1.0),
                5.0 * sigma * t.powi(3) / (h * h),
            )
        }
        "cubic_spline" => {
            let sigma = [2.0 / 3.0, 10.0 / (7.0 * PI), 1.0 / PI][dim - 1] / hd;
            if q < 1.0 {
                (
                    sigma * (1.0 - 1.5 * q * q + 0.75 * q.powi(3)),
                    sigma * (3.0 - 2.25 * q) / (h * h),
                )
            } else if q < 2.0 {
                let t = 2.0 - q;
                (sigma * 0.25 * t.powi(3), sigma * 0.75 * t * t / q / (h * h))
            } else {
                (0.0, 0.0)
            }
        }
        "gaussian" => {
            if q >= cutoff {
                return (0.0, 0.0);
            }
            let w = (-q * q).exp() / (PI.powf(dim as f64 / 2.0) * hd);
            (w, 2.0 * w / (h * h))
        }
        _ => unreachable!(),
    }
}

/// The acceptance bound: the kernels written as items give `W` and `F` within 1e-14 of the
/// closed forms, relative to `W(0)` and `F(0)` (their scale), at 2001 radii in 2D and 3D.
#[test]
fn the_items_reproduce_the_closed_forms_to_1e_14() {
    let h = 0.37;
    let cases = [
        (KernelChoice::of(&WENDLAND_C2), "wendland_c2", 0.0),
        (KernelChoice::of(&CUBIC_SPLINE), "cubic_spline", 0.0),
        (
            KernelChoice {
                def: &GAUSSIAN,
                support: 3.0,
            },
            "gaussian",
            3.0,
        ),
        (
            KernelChoice {
                def: &GAUSSIAN,
                support: 2.0,
            },
            "gaussian",
            2.0,
        ),
    ];
    for (choice, name, cutoff) in cases {
        for dim in [2, 3] {
            let k = Kernel::new(choice, h, dim);
            let (w0, f0) = closed_form(name, cutoff, h, dim, 0.0);
            let (mut dw, mut df) = (0.0f64, 0.0f64);
            for i in 0..=2000 {
                let r = 1.05 * k.support() * i as f64 / 2000.0;
                let (w, f) = k.w_f(r * r);
                let (wr, fr) = closed_form(name, cutoff, h, dim, r);
                dw = dw.max((w - wr).abs() / w0);
                df = df.max((f - fr).abs() / f0);
            }
            println!(
                "{} in {dim}D: max |dW|/W(0) {dw:.2e}, max |dF|/F(0) {df:.2e}",
                choice.label()
            );
            assert!(
                dw < 1e-14 && df < 1e-14,
                "{} {dim}D: {dw:e} {df:e}",
                choice.label()
            );
        }
    }
}

/// `int W dV` by Simpson's rule in polar (2D) and spherical (3D) coordinates, independent
/// of the compiler's own check: 1 for the compact kernels, `1 - exp(-c^2)` (2D) and
/// `erf(c) - 2c exp(-c^2)/sqrt(pi)` (3D) for the Gaussian cut at `c`.
#[test]
fn every_library_kernel_integrates_to_one() {
    let h = 0.8;
    for def in LIBRARY {
        for dim in [2, 3] {
            if def.sigma[dim - 1] == 0.0 {
                continue;
            }
            let k = Kernel::new(KernelChoice::of(def), h, dim);
            let n = 20_000;
            let rmax = k.support();
            let dr = rmax / n as f64;
            let shell = |r: f64| {
                if dim == 2 {
                    2.0 * PI * r
                } else {
                    4.0 * PI * r * r
                }
            };
            // just short of the support: a truncated kernel jumps to zero there
            let f = |r: f64| shell(r) * k.w((r * (1.0 - 1e-13)).powi(2));
            let mut s = f(0.0) + f(rmax);
            for i in 1..n {
                s += f(i as f64 * dr) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            let integral = s * dr / 3.0;
            let c = def.support;
            let expected = match (def.truncated, dim) {
                (false, _) => 1.0,
                (true, 2) => 1.0 - (-c * c).exp(),
                (true, _) => erf(c) - 2.0 * c * (-c * c).exp() / PI.sqrt(),
            };
            println!("{} {dim}D: int W dV = {integral:.12}", def.name);
            assert!(
                (integral - expected).abs() < 1e-9,
                "{} {dim}D: {integral} vs {expected}",
                def.name
            );
        }
    }
}

/// `erf` by its Taylor series (converges fast for the cut-offs used here, c <= 3).
fn erf(x: f64) -> f64 {
    let mut term = x;
    let mut sum = x;
    for n in 1..200 {
        term *= -x * x / n as f64;
        sum += term / (2 * n + 1) as f64;
    }
    2.0 / PI.sqrt() * sum
}

/// The derived `F` is `-(1/r) dW/dr` (a central difference of `W`), finite and positive at
/// `r = 0`, and both vanish at the support.
#[test]
fn the_derived_gradient_is_the_derivative_of_w() {
    let h = 0.5;
    for def in LIBRARY {
        let k = Kernel::new(KernelChoice::of(def), h, 2);
        let scale = k.w_f(0.0).1 * h;
        for i in 1..400 {
            let r = k.support() * i as f64 / 400.0;
            let e = 1e-6 * h;
            let dwdr = (k.w((r + e) * (r + e)) - k.w((r - e) * (r - e))) / (2.0 * e);
            let f = k.w_f(r * r).1;
            assert!(
                (f * r + dwdr).abs() < 1e-6 * scale,
                "{} at r = {r}: F r = {}, -dW/dr = {}",
                def.name,
                f * r,
                -dwdr
            );
        }
        let (w0, f0) = k.w_f(0.0);
        assert!(
            w0 > 0.0 && f0.is_finite() && f0 > 0.0,
            "{}: W(0) {w0}, F(0) {f0}",
            def.name
        );
        assert_eq!(k.w_f(k.support().powi(2)), (0.0, 0.0), "{}", def.name);
    }
}

/// `F` is continuous where pieces meet (the splines' `q = 1, 2`) and inside the single-piece
/// Wendland kernels: no jump larger than the finite step's `1e-7` change.
#[test]
fn gradients_are_continuous_across_pieces() {
    for def in LIBRARY {
        let k = Kernel::new(KernelChoice::of(def), 1.0, 2);
        for q in [0.5, 1.0, 1.5, 2.0, 2.5] {
            if q >= k.support() {
                continue;
            }
            let e = 1e-7;
            let (f_below, f_above) = (k.w_f((q - e).powi(2)).1, k.w_f((q + e).powi(2)).1);
            assert!(
                (f_below - f_above).abs() < 1e-5 * k.w_f(0.0).1,
                "{}: F jumps at q = {q}",
                def.name
            );
        }
    }
}

/// `sum_j W_ij V_j` over a square lattice with the self term is close to 1 (the known
/// lattice-sum error of compact kernels is about 1% at h/dx = 1.3).
#[test]
fn the_lattice_sum_is_close_to_one() {
    let dx = 0.1;
    for def in LIBRARY {
        for ratio in [1.3, 1.5] {
            let k = Kernel::new(KernelChoice::of(def), ratio * dx, 2);
            let m = (k.support() / dx).ceil() as i64 + 1;
            let mut s = 0.0;
            for a in -m..=m {
                for b in -m..=m {
                    s += k.w(((a * a + b * b) as f64) * dx * dx) * dx * dx;
                }
            }
            println!("{} h/dx = {ratio}: lattice sum {s:.5}", def.name);
            assert!((s - 1.0).abs() < 1.5e-2, "{} h/dx = {ratio}: {s}", def.name);
        }
    }
}

/// Each descriptor's compiled evaluation (literal coefficients, the pieces unrolled) equals
/// the interpretation of its own data to the last bit, so the code and the data that
/// `sph explain` shows cannot drift apart; and its row evaluation (`eval_row`, one call for a
/// row's neighbours) gives the same bits as one call per pair.
#[test]
fn the_compiled_evaluation_is_the_descriptor_data() {
    for def in LIBRARY {
        let k = Kernel::new(KernelChoice::of(def), 0.37, 2);
        let r2: Vec<f64> = (0..=3000)
            .map(|i| (1.02 * k.support() * i as f64 / 3000.0).powi(2))
            .collect();
        let (mut w, mut f) = (vec![0.0; r2.len()], vec![0.0; r2.len()]);
        k.w_f_row(&r2, &mut w, &mut f);
        for (n, &r2) in r2.iter().enumerate() {
            let compiled = k.w_f(r2);
            let interpreted = sph::runtime::kernel::evaluate_pieces(def, k.scales(), r2);
            assert_eq!(compiled, interpreted, "{} at r^2 = {r2}", def.name);
            assert_eq!((w[n], f[n]), compiled, "{}'s row at r^2 = {r2}", def.name);
        }
    }
}
