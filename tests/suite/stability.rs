//! The stability suite's fast tier (see the README's "Stability" section): the hard cases
//! of issue 6 at coarse resolution, each asserting measured figures it prints
//! (`cargo test --release --test suite stability:: -- --nocapture`). The long tier, finer and
//! longer, is `stability_long` (`--ignored`).

use crate::common;

use common::stability::*;

fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let start = std::time::Instant::now();
    let r = f();
    (r, start.elapsed().as_secs_f64())
}

/// Dam break in a tank 4a long (a/dx = 20) to T = t sqrt(g/a) = 8: the surge hits the far
/// wall at T ≈ 2.8, climbs it and falls back as an overturning wave.
/// Measured: |rho/rho0 - 1| ≤ 1.50%; E - E(0) ≤ 1.2e-7 E(0) (E falls to 0.29 E(0)); two fluid
/// particles' centres get up to 0.25 dx past the geometric wall surface (none reaches the first
/// wall layer at 0.5 dx).
#[test]
fn dam_break_past_the_far_wall_impact() {
    let (f, secs) = timed(|| run_dam_break(&long_tank_dam_break(20), 8.0));
    println!("dam break a/dx = 20, tank 4a, to T = 8 ({secs:.1} s): {f:#?}");
    assert_dam_break(&f, 0.02);
}

#[test]
fn taylor_green_at_re_1e4() {
    // Wendland C2, 32²: every bound met. Gaussian (the scene's kernel), 24²: every bound but
    // the pair distance in the first strain phase, before shifting has acted: a limitation
    // the README states with its measured value, 0.486 dx at t = 0.14 against the bound of
    // 0.5 dx (above 0.5 dx after t = 1). What is measured is asserted, so a change that
    // makes it worse fails here.
    for (kernel, n) in [("wendland_c2", 32), ("gaussian", 24)] {
        let f = run_taylor_green_re_1e4(kernel, n);
        assert_taylor_green(&f, kernel == "wendland_c2");
        if kernel == "gaussian" {
            assert!(
                (0.48..0.5).contains(&f.min_pair_distance),
                "Gaussian early pair distance {} dx (measured 0.486; a value above 0.5 \
                 means the limitation is gone: update the README)",
                f.min_pair_distance
            );
        }
    }
}

/// Taylor–Green without background pressure (negative pressures) and without shifting, with the
/// cubic spline (prone to pairing), 32², Re = 100, to t = 2, for every library scheme; and with
/// δ⁺ shifting. Measured: every scheme runs to the end (no NaN, no guard stop); without shifting
/// particles pair (min distance 0.36 dx for mueller2024 and fourtakas2019, 0.21 dx for
/// crespo2015), with shifting they do not (0.58 dx).
#[test]
#[ignore = "long tier: Taylor-Green at 32^2 to t = 2 for every scheme, twice (about 2.5 minutes)"]
fn tensile_instability_trigger() {
    for s in sph::schemes::library() {
        for shifting in [false, true] {
            let f = run_tensile(&s, "cubic_spline", 1.3, 32, shifting);
            assert!(f.stopped.is_none(), "{}: {:?}", s.name, f.stopped);
            if shifting {
                assert!(
                    f.min_pair_distance > 0.55,
                    "{}: {}",
                    s.name,
                    f.min_pair_distance
                );
            } else {
                assert!(
                    (0.15..0.4).contains(&f.min_pair_distance),
                    "{}: min pair distance {}",
                    s.name,
                    f.min_pair_distance
                );
            }
            assert!(
                f.density_deviation < 0.1,
                "{}: {}",
                s.name,
                f.density_deviation
            );
        }
    }
}

/// The body with negative pressure, the free disc (`scenes/rotating_free_disc.toml`,
/// R/dx = 20, a third of a revolution, t = 2), for every library scheme without shifting and
/// with surface-aware shifting; `monaghan2000` with its artificial stress on. A scheme
/// *holds* the disc when the fluid stays one body, no pair comes closer than 0.3 dx, the
/// radius stays within 10% and `L` within 1%; it *fails* when the fluid is in more than one
/// body (`edac` with shifting is allowed two: see below). The outcome of each is stated (the bounds, then what was measured, in the README's
/// stability table); the physical instability of the disc (see `validation_free_disc`) is
/// still small at t = 2.
#[test]
fn free_disc_for_every_scheme() {
    use crate::validation_free_disc::{run_spec, DiscFigures};
    let holds = |f: &DiscFigures| {
        f.stopped.is_none()
            && f.bodies == 1
            && f.closest_pair > 0.3
            && f.radius < 0.1
            && f.angular_momentum < 0.01
    };
    let mut wrong = Vec::new();
    for s in sph::schemes::library() {
        let mut spec = sph::scenes::variant::with_scheme(&common::scene("rotating_free_disc"), &s);
        if s.effects
            .effects
            .iter()
            .any(|e| e.name == "artificial_stress")
        {
            spec.scheme.set_effect("artificial_stress", true);
        }
        for aware in [None, Some(true)] {
            let f = run_spec(spec.clone(), aware, 2.0);
            // Measured: without shifting every scheme but the artificial stress's lets the
            // disc fall apart; with surface-aware shifting all hold it but becker2007 (its
            // summation density is clamped at rho0, so it has no tension to hold the disc),
            // crespo2015 (its artificial viscosity pairs particles: closest 0.160 dx, 11 bodies);
            // sun2017 holds it with its own `shifting_surface` in place of the runtime's.
            let expected = match (s.name, aware.is_some()) {
                ("monaghan2000", _) => true,
                ("becker2007" | "crespo2015", true) => false,
                (_, shifted) => shifted,
            };
            // `edac` with surface-aware shifting sits on the edge: a surface particle or two
            // leave the disc or not with round-off. Measured with the fluid renumbered in
            // cell order every 100 steps (the default), at CFL times 1, 1 ± 1e-9, 1 ± 2e-9
            // and 1 ± 1e-6: one body in one run of seven, two in five, three in one (the
            // unperturbed run), and in all seven |L/L0 - 1| 0.43-0.56%, radius
            // +5.47-5.56%, closest pair 0.36-0.45 dx (never renumbered, at 1, 1 ± 1e-9 and
            // 1 ± 1e-6: one body in two runs of five, two in three). It is held to every
            // bound but the body count, which may be three.
            let marginal = s.name == "edac" && aware.is_some();
            let held =
                holds(&f) || (marginal && f.bodies <= 3 && holds(&DiscFigures { bodies: 1, ..f }));
            if held != expected || (!expected && f.bodies == 1) {
                wrong.push(format!("{} shifting {aware:?}: {f:?}", s.name));
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// The dam break with surface-aware shifting for every library scheme (`scenes/dam_break.toml`
/// at a/dx = 20, to T = t sqrt(g/a) = 2.5), against the same scheme without shifting: the
/// surge front, the fluid volume and the spacing at the surface, as in
/// `free_surface_dam_break` (a/dx = 40). At a/dx = 20 one particle is 1.1% of the front, so
/// the bound on the front is two particles, 2.2%. Measured: 1.37–2.19% for all but
/// `antuono2010` (3.50%: its renormalised diffusion moves the front by three particles) and
/// `becker2007` (2.47%, its volume off by 0.89% with or without shifting: the summation
/// density at the surface), which have bounds of their own; volume as without shifting
/// (0.10% but those two: 0.19% for `edac`), surface spacing 0.98–1.00 dx. `sun2017`'s own
/// shifting is off here (the scene switches on none), so it runs as `mueller2024`.
///
/// A limitation, asserted as measured: the front is a particle, and which particle leads
/// moves with round-off, so each change that touches the shifted run's arithmetic moves these
/// figures by whole particles. At 48dde33 the front of `mueller2024` and the schemes that step
/// as it does here (`monaghan2000` and `sun2017` with their own effects off) was 2.36% and of
/// `mueller2024_printed` 2.53%; since the pair list is brought up to date after each shift
/// (the next step's density rate used to sum the pairs of the positions before it) they are
/// 3.16% (three particles) and 1.87%, held to 3.3%; the others 1.22–2.48% (`antuono2010`
/// 1.27%, `fourtakas2019` 1.22%, `crespo2015` 1.98%, `edac` 1.80%, `becker2007` 2.48%). With
/// nalgebra's inverse in the surface normal: 2.90% and 1.93%; `antuono2010` 1.30%,
/// `fourtakas2019` 2.17%, `crespo2015` 1.98%, `edac` 1.79%, `becker2007` 1.93%.
#[test]
#[ignore = "long tier: the dam break with shifting for every scheme (about 2 minutes)"]
fn dam_break_with_shifting_for_every_scheme() {
    use crate::free_surface_dam_break::{front_deviation, run_spec};
    let mut wrong = Vec::new();
    for s in sph::schemes::library() {
        let mut spec = sph::scenes::variant::with_scheme(&common::scene("dam_break"), &s);
        spec.discretisation.resolution = 20;
        let none = run_spec(spec.clone(), None);
        let aware = run_spec(spec, Some(true));
        let front = front_deviation(&aware, &none);
        println!(
            "dam break a/dx = 20, {}: surface-aware shifting front vs none {:.2}%, volume {:.3}% (none {:.3}%), surface spacing {:.3} dx (none {:.3} dx)",
            s.name,
            100.0 * front,
            100.0 * aware.volume,
            100.0 * none.volume,
            aware.surface_spacing,
            none.surface_spacing
        );
        let (front_bound, volume_bound) = match s.name {
            "antuono2010" => (0.036, 0.005),
            "becker2007" => (0.026, 0.01),
            "mueller2024" | "monaghan2000" | "sun2017" => (0.033, 0.005),
            "mueller2024_printed" => (0.026, 0.005),
            _ => (0.022, 0.005),
        };
        if front > front_bound || aware.volume > volume_bound || aware.surface_spacing > 1.2 {
            wrong.push(s.name);
        }
    }
    assert!(wrong.is_empty(), "{wrong:?}");
}

/// Mach 0.3 at the CFL limit. Taylor–Green (32², Re = 100, c0 = U / 0.3) with the fixed step
/// 0.25 h / (c0 + 1.1 U): measured |rho/rho0 - 1| ≤ 6.2% (the initial pressure field alone is
/// ±Ma²/2 = 4.5%), max speed 0.9994 U < 1.1 U (so the step stays within 2.3% of the limit),
/// mechanical energy never rising from one step to the next. Dam break (as above, c0 = 2
/// sqrt(g a) / 0.3 = 6.6 m/s, adaptive step at the limit): the impact on the far wall
/// compresses the fluid by more than the default guard band of 20% (the water-hammer estimate
/// is Ma = 0.3), so the band is opened to 50% and the run must stay finite, inside the tank,
/// and never gain energy.
#[test]
fn low_mach_at_the_cfl_limit() {
    use sph_runtime::kernel::SmoothingKernel;
    let mut spec = taylor_green(32, 100.0);
    spec.fluid.c0 = 1.0 / 0.3;
    let h = spec.kernel().unwrap().h();
    let u_bound = 1.1;
    let dt = 0.25 * h / (spec.fluid.c0 + u_bound);
    spec.integrator.fixed_dt = Some(dt);
    let (f, secs) = timed(|| run_box(&spec, 2.0, 0.05));
    println!("low Mach TGV, dt = {dt:.4e} ({secs:.1} s): {f:#?}");
    assert!(f.stopped.is_none(), "{:?}", f.stopped);
    assert!(
        f.max_speed < u_bound,
        "max speed {} above the bound the step was set for",
        f.max_speed
    );
    assert!(
        f.density_deviation < 0.07,
        "density {}",
        f.density_deviation
    );
    assert!(
        f.energy_rise_per_step <= 1e-12,
        "energy rose by {}",
        f.energy_rise_per_step
    );
    assert_eq!(f.kinetic_rises, 0);

    let mut spec = long_tank_dam_break(20);
    spec.fluid.c0 = 2.0 * (9.81_f64 * 0.1).sqrt() / 0.3;
    spec.run.density_band = 0.5;
    // At Mach 0.3 the splash after the far-wall impact brings a pair to 0.0089 dx at T = 5.9
    // (measured), and the default closest-pair check (0.01 dx) stops the run there; the
    // energy and wall figures below are measured with the check off.
    spec.monitor.min_pair_distance = 0.0;
    let (f, secs) = timed(|| run_dam_break(&spec, 8.0));
    println!("low Mach dam break ({secs:.1} s): {f:#?}");
    assert!(f.stopped.is_none(), "{:?}", f.stopped);
    assert!(f.energy_rise < 1e-3, "energy rose by {}", f.energy_rise);
    assert!(f.outside_depth < 0.5, "{} dx outside", f.outside_depth);
}

/// Every library scheme with every valid effect set, on a lattice perturbed by up to ±20% dx
/// (seed 7): the Taylor–Green box (20², Gaussian 3h, no shifting) and the dam-break column
/// (a/dx = 20, Wendland C2, walls), 300 steps each. Measured: no NaN; in the box the default
/// closest-pair check stops the variants without density diffusion that clump (30 of the 120
/// box runs, with `monaghan2000`'s, listed by the test's output), and no other guard stops any run; box |rho/rho0 - 1|
/// ≤ 9.5%, max speed ≤ 1.48 U; column ≤ 0.71%, max speed ≤ 0.52 sqrt(g a).
///
/// Monaghan's artificial stress (`monaghan2000` with `artificial_stress`) makes two cases
/// worse, which is not understood yet: with diffusion and no viscosity the box clumps (a pair
/// at 0.0073 dx at t = 0.32, where the same scheme without the stress does not), and the
/// column without diffusion reaches |rho/rho0 - 1| = 2.8% (bound 3% for it).
///
/// Two variants are measured against bounds of their own: `becker2007` sums its density
/// from the positions, so it reads the ±20% disorder as compression (box 11.8% and 1.88 U,
/// column 16.7% and 2.47 sqrt(g a): the particles spread out, no stop); `edac` has no density
/// diffusion, so its continuity density (which only gives volumes) drifts further (box 10.0%,
/// column 2.6%).
#[test]
fn perturbed_lattices_for_every_variant() {
    let mut failures = Vec::new();
    let own_bounds = |scene: &str, name: &str| -> Option<(f64, f64)> {
        if scene == "dam_break" && name.contains("artificial_stress") {
            // Measured 2.8% without diffusion (0.71% for the others): see below.
            return Some((0.03, 0.99));
        }
        match (scene, name.split(' ').next()?) {
            ("taylor_green", "becker2007") => Some((0.13, 2.0)),
            ("dam_break", "becker2007") => Some((0.18, 2.6)),
            ("taylor_green", "edac") => Some((0.11, 1.5)),
            ("dam_break", "edac") => Some((0.03, 0.99)),
            _ => None,
        }
    };
    for (scene, band, speed) in [("taylor_green", 0.1, 1.5), ("dam_break", 0.02, 0.99)] {
        let runs = run_perturbed(scene, 20, 300);
        let worst = |key: fn(&PerturbedFigures) -> f64| {
            runs.iter()
                .map(|(n, f)| (key(f), n.clone()))
                .fold((0.0, String::new()), |a, b| if b.0 > a.0 { b } else { a })
        };
        let (d, dn) = worst(|f| f.density_deviation);
        let (u, un) = worst(|f| f.max_speed);
        println!("perturbed {scene}: {} variants; largest |rho/rho0 - 1| {d:.4} ({dn}), largest speed {u:.3} ({un})", runs.len());
        assert!(runs.len() >= 30, "{} runs", runs.len());
        for (name, f) in &runs {
            let (band, speed) = own_bounds(scene, name).unwrap_or((band, speed));
            // Without density diffusion the disorder can pair particles: the default
            // monitor's closest-pair check (0.01 dx) stops those runs when a pair clumps,
            // which is what it is for. Measured in the box: every variant with neither
            // diffusion nor viscosity (a pair at 0.0068 dx at t = 0.19 for mueller2024),
            // crespo2015 with its viscosity and edac with viscosity_morris; none with
            // diffusion, and none in the dam-break column.
            let may_clump = !name.contains("diffusion") || name.contains("artificial_stress");
            let clumped = f
                .stopped
                .as_deref()
                .is_some_and(|s| s.contains("[pair_distance]"));
            if clumped && may_clump {
                println!("perturbed {scene} {name}: clumps, stopped by the closest-pair check");
                continue;
            }
            if f.stopped.is_some() || f.density_deviation >= band || f.max_speed >= speed {
                failures.push(format!("{scene} {name}: {f:?}"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

mod edge_cases {
    use super::common;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use sph_runtime::kernel::{Kernel, KernelChoice, SmoothingKernel};
    use sph_runtime::{Domain, Particle, Particles, Rates, Vector2};

    /// Dyadic lengths, so that a distance of exactly the kernel support is representable:
    /// h = 1/8, supports 1/4 (Wendland C2, cubic spline) and 3/8 (Gaussian cut at 3h).
    const H: f64 = 0.125;
    const DX: f64 = 0.125;
    const RHO0: f64 = 1000.0;
    const G: Vector2 = Vector2::new(0.0, -9.81);

    fn kernels() -> [Kernel; 3] {
        [
            Kernel::new(KernelChoice::of(&sph::kernels::WENDLAND_C2), H, 2),
            Kernel::new(KernelChoice::of(&sph::kernels::CUBIC_SPLINE), H, 2),
            Kernel::new(
                KernelChoice {
                    def: &sph::kernels::GAUSSIAN,
                    support: 3.0,
                },
                H,
                2,
            ),
        ]
    }

    fn particle(x: Vector2, u: Vector2, rho: f64) -> Particle<2> {
        Particle {
            x,
            u,
            rho,
            p: 0.0,
            m: RHO0 * DX * DX,
        }
    }

    /// A jittered `n` x `n` lattice from `origin` with random velocities and densities.
    fn lattice(rng: &mut ChaCha8Rng, origin: Vector2, n: usize) -> Vec<Particle<2>> {
        let mut out = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let jitter = Vector2::new(rng.gen_range(-0.2..0.2), rng.gen_range(-0.2..0.2));
                let x = origin + (Vector2::new(i as f64 + 0.5, j as f64 + 0.5) + jitter) * DX;
                let u = Vector2::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0));
                out.push(particle(x, u, RHO0 * rng.gen_range(0.99..1.01)));
            }
        }
        out
    }

    fn assert_finite(name: &str, case: &str, r: &Rates<2>, n: usize) {
        for i in 0..n {
            assert!(
                r.drho[i].is_finite() && r.du[i].iter().all(|c| c.is_finite()),
                "{name}, {case}: particle {i}: drho {} du {:?}",
                r.drho[i],
                r.du[i]
            );
        }
    }

    /// The rates of a particle that no other particle reaches: no density change, and the
    /// body force when the variant applies it.
    fn assert_alone(name: &str, case: &str, r: &Rates<2>, i: usize, g: Vector2) {
        assert_eq!(r.drho[i], 0.0, "{name}, {case}: drho of the lone particle");
        // The hand-written references add the context's body force whatever their effects
        // (a scene without gravity passes none); compiled schemes only with `gravity`.
        let reference = name.starts_with("loop") || name.starts_with("matrix");
        let expect = if name.contains("gravity") || reference {
            g
        } else {
            Vector2::zeros()
        };
        assert_eq!(r.du[i], expect, "{name}, {case}: du of the lone particle");
    }

    #[test]
    fn degenerate_configurations_give_finite_rates_for_every_variant() {
        let mut count = 0;
        for kernel in kernels() {
            let support = kernel.support();
            for (name, scheme) in common::all_variants(kernel, true) {
                let mut rng = ChaCha8Rng::seed_from_u64(61);
                // Coincident: a periodic lattice with particle 0 doubled (same position,
                // another velocity and density).
                let mut fluid = lattice(&mut rng, Vector2::zeros(), 8);
                let twin = particle(fluid[0].x, Vector2::new(0.3, -0.7), 1.005 * RHO0);
                fluid.push(twin);
                let mut p = Particles::new(&fluid, &[]);
                let domain = Domain::new(Vector2::zeros(), Vector2::new(1.0, 1.0))
                    .with_periodic([true, true]);
                let r = common::step_rates(scheme.as_ref(), &mut p, &domain, G, DX);
                assert_finite(&name, "coincident", &r, p.len());

                // Isolated: a lone particle far from a block, in a closed box.
                let mut fluid = lattice(&mut rng, Vector2::zeros(), 4);
                fluid.push(particle(
                    Vector2::new(1.5, 1.5),
                    Vector2::new(0.2, 0.1),
                    1.01 * RHO0,
                ));
                let mut p = Particles::new(&fluid, &[]);
                let domain = Domain::new(Vector2::zeros(), Vector2::new(2.0, 2.0));
                let r = common::step_rates(scheme.as_ref(), &mut p, &domain, G, DX);
                assert_finite(&name, "isolated", &r, p.len());
                assert_alone(&name, "isolated", &r, p.len() - 1, G);

                // On the cut-off: two particles exactly one support apart (the kernel is zero
                // there: each is alone), and a pair a relative 1e-12 inside it.
                for (case, d) in [
                    ("on the cut-off", support),
                    ("just inside", support * (1.0 - 1e-12)),
                ] {
                    let a = particle(Vector2::new(0.5, 0.5), Vector2::new(1.0, 0.0), 1.01 * RHO0);
                    let b = particle(
                        Vector2::new(0.5 + d, 0.5),
                        Vector2::new(-1.0, 0.0),
                        0.99 * RHO0,
                    );
                    let mut p = Particles::new(&[a, b], &[]);
                    let domain = Domain::new(Vector2::zeros(), Vector2::new(2.0, 2.0));
                    let r = common::step_rates(scheme.as_ref(), &mut p, &domain, G, DX);
                    assert_finite(&name, case, &r, 2);
                    if d == support {
                        assert_alone(&name, case, &r, 0, G);
                        assert_alone(&name, case, &r, 1, G);
                    }
                }

                // Periodic edges: a lattice translated so that it straddles both periodic
                // edges (and has a particle exactly on x = 0) has the rates of the original.
                let fluid = lattice(&mut rng, Vector2::new(0.25, 0.25), 6);
                let l = 1.0;
                let shift = Vector2::new(l - fluid[7].x.x, 0.625);
                let moved: Vec<Particle<2>> = fluid
                    .iter()
                    .map(|q| {
                        let mut x = q.x + shift;
                        x.x = x.x.rem_euclid(l);
                        x.y = x.y.rem_euclid(l);
                        Particle { x, ..*q }
                    })
                    .collect();
                assert_eq!(moved[7].x.x, 0.0);
                let domain =
                    Domain::new(Vector2::zeros(), Vector2::new(l, l)).with_periodic([true, true]);
                let mut p = Particles::new(&fluid, &[]);
                let mut q = Particles::new(&moved, &[]);
                let r = common::step_rates(scheme.as_ref(), &mut p, &domain, G, DX);
                let rq = common::step_rates(scheme.as_ref(), &mut q, &domain, G, DX);
                assert_finite(&name, "periodic edges", &rq, q.len());
                let su = r.du.iter().map(|v| v.norm()).fold(0.0, f64::max);
                let sr = r.drho.iter().map(|v| v.abs()).fold(0.0, f64::max);
                for i in 0..p.len() {
                    assert!(
                        (r.du[i] - rq.du[i]).norm() <= 1e-9 * su
                            && (r.drho[i] - rq.drho[i]).abs() <= 1e-9 * sr,
                        "{name}, periodic edges: particle {i}: {:?} vs {:?}, {} vs {}",
                        r.du[i],
                        rq.du[i],
                        r.drho[i],
                        rq.drho[i]
                    );
                }
                count += 1;
            }
        }
        println!("degenerate configurations: {count} variant-kernel combinations, all finite");
        assert!(count >= 3 * 20, "only {count} variants");
    }

    /// A jittered lattice in uniform motion through a periodic box: every particle crosses an
    /// edge (the lattice moves one box length in x and half in y); a uniform translation is an
    /// exact solution, so velocities and densities must not change and the positions must be
    /// the translated ones.
    #[test]
    fn uniform_flow_crosses_periodic_edges_unchanged() {
        use sph_runtime::{Simulation, SimulationConfig};
        let u = Vector2::new(2.0, 1.0);
        let t_end = 0.5;
        for s in sph::schemes::library() {
            // Every effect but after-step updates: shifting moves particles of a uniform
            // flow on purpose (its velocity scale is the largest speed).
            let set = common::effect_sets(s.effects, true)
                .into_iter()
                .filter(|set| {
                    s.effects
                        .effects
                        .iter()
                        .enumerate()
                        .all(|(k, e)| !(set.contains(k) && e.rates.iter().all(|&r| r == "x")))
                })
                .max_by_key(|s| s.0.count_ones())
                .unwrap();
            let kernel = Kernel::new(KernelChoice::of(&sph::kernels::WENDLAND_C2), 1.3 * DX, 2);
            let scheme = (s.build)(kernel, &common::test_param, set).unwrap();
            // A density by summation sees the jitter as compression and accelerates the
            // particles; for such a scheme the lattice is regular, where the summed density
            // is uniform and the flow must stay uniform to rounding.
            let summation = scheme
                .plan()
                .is_some_and(|p| p.passes.iter().any(|pass| pass.kind == "field rho"));
            let mut rng = ChaCha8Rng::seed_from_u64(62);
            let fluid: Vec<Particle<2>> = lattice(&mut rng, Vector2::zeros(), 8)
                .into_iter()
                .enumerate()
                .map(|(k, q)| {
                    let x = if summation {
                        Vector2::new((k % 8) as f64 + 0.5, (k / 8) as f64 + 0.5) * DX
                    } else {
                        q.x
                    };
                    Particle {
                        x,
                        u,
                        rho: RHO0,
                        ..q
                    }
                })
                .collect();
            let domain =
                Domain::new(Vector2::zeros(), Vector2::new(1.0, 1.0)).with_periodic([true, true]);
            let mut sim = Simulation::new(
                Particles::new(&fluid, &[]),
                domain.clone(),
                scheme,
                SimulationConfig::new(DX),
            )
            .unwrap();
            let rho_start = sim.particles.rho.clone();
            sim.run_to(t_end).unwrap();
            let t = sim.time();
            let p = &sim.particles;
            let mut worst: f64 = 0.0;
            // Particles are stored in cell order after a renumbering: built particle `k`
            // (id `k`) is found by its id.
            let index_of = p.index_of_ids();
            for (k, q) in fluid.iter().enumerate() {
                let i = index_of[&(k as u64)];
                if summation {
                    let du = (p.u[i] - u).norm() / u.norm();
                    assert!(du < 1e-9, "{}: velocity of {i} off by {du:e}", s.name);
                    let drho = (p.rho[i] - rho_start[k]).abs() / RHO0;
                    assert!(drho < 1e-12, "{}: density of {i} off by {drho:e}", s.name);
                } else {
                    assert_eq!(p.u[i], u, "{}: velocity of {i}", s.name);
                    assert_eq!(p.rho[i], RHO0, "{}: density of {i}", s.name);
                }
                assert!(p.x[i].x >= 0.0 && p.x[i].x < 1.0 && p.x[i].y >= 0.0 && p.x[i].y < 1.0);
                worst = worst.max(domain.delta(&p.x[i], &(q.x + u * t)).norm());
            }
            println!(
                "{} [{}]: {} steps across the periodic edges, position error {worst:.1e}",
                s.name,
                set.names(s.effects).join(", "),
                sim.steps()
            );
            assert!(worst < 1e-9, "{}: positions off by {worst}", s.name);
        }
    }
}
