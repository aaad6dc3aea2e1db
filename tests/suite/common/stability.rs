//! The hard cases of the stability suite, as runs that return what they measured; the fast
//! tier (`stability`) and the long tier (`stability_long`) run them at
//! different resolutions and durations and assert bounds on the figures.

use sph::scenes::measures::MeasureSpec;
use sph::scenes::shapes::Shape;
use sph::scenes::spec::SceneSpec;
use sph_runtime::Simulation;

/// Mechanical energy (kinetic + potential + elastic) of the fluid at the simulation's state.
pub fn energy(sim: &Simulation<2>) -> f64 {
    sim.energy()
        .expect("no force field without a potential")
        .total()
}

/// How far a fluid particle is outside the box `[0, length] x [0, inf)` (the inside of an
/// open tank whose walls start at the box edges): the largest distance over fluid particles,
/// 0 when all are inside, and how many are outside.
pub fn outside_tank(sim: &Simulation<2>, length: f64) -> (f64, usize) {
    let p = &sim.particles;
    p.fluid()
        .map(|i| {
            let x = p.x[i];
            (-x.x).max(x.x - length).max(-x.y).max(0.0)
        })
        .fold((0.0, 0), |(d, n), e| (d.max(e), n + (e > 0.0) as usize))
}

/// A square column `a = 0.1 m` at `a / dx = resolution` in a tank `4 a` long and `3 a` high
/// (Martin & Moyce's tank proportions: the surge reaches the far wall at T = t sqrt(g/a) ≈ 2.5
/// and climbs it); the built-in scene's other settings (Wendland C2, h = 1.3 dx, c0 = 20 m/s,
/// δ = 0.1, α = 0.02, Adami walls).
pub fn long_tank_dam_break(resolution: usize) -> SceneSpec {
    let mut spec = super::scene("dam_break");
    spec.discretisation.resolution = resolution;
    let g = &mut spec.geometry;
    let tank = g
        .bodies
        .iter_mut()
        .find(|b| b.name == "tank")
        .expect("a tank");
    tank.shape = Shape::Rectangle {
        min: vec![0.0, 0.0],
        max: vec![0.4, 0.3],
    };
    if let Some(d) = g.domain.as_mut() {
        d.max = vec![0.45, 0.3];
    }
    spec
}

/// The dam-break scene's column width `a` (from its surge-front measure) and tank length
/// (its `tank` body's rectangle).
fn dam_break_sizes(spec: &SceneSpec) -> (f64, f64) {
    let a = spec
        .measures
        .iter()
        .find_map(|m| match m {
            MeasureSpec::SurgeFront { column_width, .. } => Some(*column_width),
            _ => None,
        })
        .expect("a surge_front measure");
    let g = &spec.geometry;
    let tank = g.bodies.iter().find(|b| b.name == "tank").expect("a tank");
    let Shape::Rectangle { max, .. } = &tank.shape else {
        panic!("the tank is a rectangle")
    };
    (a, max[0])
}

/// What a dam-break run measured.
#[derive(Clone, Debug, Default)]
pub struct DamBreakFigures {
    pub steps: u64,
    /// `T = t sqrt(g/a)` reached.
    pub end: f64,
    /// Largest `|rho / rho0 - 1|` over fluid particles and steps.
    pub density_deviation: f64,
    /// Largest `(E(t) - E(0)) / E(0)` over steps (`E`: mechanical energy, potential from the
    /// floor).
    pub energy_rise: f64,
    /// The largest rise of `E` from one step to the next, over `E(0)`.
    pub energy_rise_per_step: f64,
    /// `E / E(0)` at the end.
    pub energy_end: f64,
    /// Most fluid particles outside the tank at any step.
    pub outside: usize,
    /// Farthest a fluid particle got outside the tank, over `dx`.
    pub outside_depth: f64,
    /// `T` when the front first reached the far wall (within 2 dx).
    pub impact: Option<f64>,
    /// Highest fluid particle over the run, over `a`.
    pub max_height: f64,
    /// The guard's report, if it stopped the run.
    pub stopped: Option<String>,
}

/// Runs a dam-break scene (a column at the left wall of a `tank` body) to `T = t sqrt(g/a) = t_end`.
pub fn run_dam_break(spec: &SceneSpec, t_end: f64) -> DamBreakFigures {
    let (a, len) = dam_break_sizes(spec);
    let g = 9.81;
    let t_ref = (a / g).sqrt();
    let mut scene = spec.build().unwrap();
    let dx = scene.dx;
    let rho0 = spec.fluid.rho0;
    let e0 = energy(&scene.sim);
    let mut e_prev = e0;
    let mut f = DamBreakFigures {
        energy_end: 1.0,
        ..Default::default()
    };
    let result = scene.sim.run_until(t_end * t_ref, |sim, _| {
        let p = &sim.particles;
        f.density_deviation = f.density_deviation.max(super::density_deviation(p, rho0));
        let e = energy(sim);
        f.energy_rise = f.energy_rise.max((e - e0) / e0);
        f.energy_rise_per_step = f.energy_rise_per_step.max((e - e_prev) / e0);
        e_prev = e;
        f.energy_end = e / e0;
        let (depth, n) = outside_tank(sim, len);
        f.outside = f.outside.max(n);
        f.outside_depth = f.outside_depth.max(depth / dx);
        let (xmax, ymax) = p.fluid().fold((f64::MIN, f64::MIN), |(x, y), i| {
            (x.max(p.x[i].x), y.max(p.x[i].y))
        });
        if f.impact.is_none() && xmax > len - 2.0 * dx {
            f.impact = Some(sim.time() / t_ref);
        }
        f.max_height = f.max_height.max(ymax / a);
    });
    f.stopped = result.err().map(|e| e.to_string());
    f.steps = scene.sim.steps();
    f.end = scene.sim.time() / t_ref;
    f
}

/// The hydrostatic column an equation of state `p(rho)` (with `p(rho0) = 0`) settles into:
/// fluid of initial depth `depth` at `rho0` compressed by gravity `g`, `dp/dy = -rho g`. Returns
/// the compressed depth and the height of the centre of mass. Integrated from the free surface
/// down in depth with RK4 (exact for the linear equation of state to 1e-12: `H' = ln(1 + kH)/k`,
/// `y_c = (H - H') / (k H)`, `k = g / c0^2`).
pub fn hydrostatic_column(p: impl Fn(f64) -> f64, rho0: f64, g: f64, depth: f64) -> (f64, f64) {
    let dp = |r: f64| {
        let e = 1e-6 * rho0;
        (p(r + e) - p(r - e)) / (2.0 * e)
    };
    // State along the depth s below the surface: density, mass per area m = int rho ds and
    // moment q = int rho s ds.
    let rate = |y: [f64; 3], s: f64| [y[0] * g / dp(y[0]), y[0], y[0] * s];
    let target = rho0 * depth;
    let n = 20_000;
    let ds = 1.2 * depth / n as f64;
    let mut y = [rho0, 0.0, 0.0];
    let mut s = 0.0;
    for _ in 0..n {
        let add =
            |y: [f64; 3], k: [f64; 3], f: f64| [y[0] + f * k[0], y[1] + f * k[1], y[2] + f * k[2]];
        let k1 = rate(y, s);
        let k2 = rate(add(y, k1, 0.5 * ds), s + 0.5 * ds);
        let k3 = rate(add(y, k2, 0.5 * ds), s + 0.5 * ds);
        let k4 = rate(add(y, k3, ds), s + ds);
        let next = [0, 1, 2].map(|c| y[c] + ds / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]));
        if next[1] >= target {
            // Linear interpolation within the last step to the full mass.
            let f = (target - y[1]) / (next[1] - y[1]);
            let h = s + f * ds;
            let q = y[2] + f * (next[2] - y[2]);
            // The centre of mass measured from the floor: y = h - s.
            return (h, h - q / target);
        }
        y = next;
        s += ds;
    }
    panic!("the column did not reach its mass within 1.2 times its depth")
}

/// Height of the free surface of a tank `width` wide: the median, over lattice-column bins of
/// width `dx` at least `3 dx` from the side walls, of the highest fluid particle in the bin (the
/// median, so that a particle thrown off the surface does not move it).
pub fn free_surface(sim: &Simulation<2>, width: f64, dx: f64) -> f64 {
    let n = (width / dx).round() as usize;
    let mut top = vec![f64::NEG_INFINITY; n];
    let p = &sim.particles;
    for i in p.fluid() {
        let k = ((p.x[i].x / dx).floor().max(0.0) as usize).min(n - 1);
        top[k] = top[k].max(p.x[i].y);
    }
    let mut inner = top[3..n - 3].to_vec();
    inner.sort_by(f64::total_cmp);
    inner[inner.len() / 2]
}

/// Height of the fluid's centre of mass.
pub fn centre_of_mass_height(sim: &Simulation<2>) -> f64 {
    let p = &sim.particles;
    let m: f64 = p.fluid().map(|i| p.m[i]).sum();
    p.fluid().map(|i| p.m[i] * p.x[i].y).sum::<f64>() / m
}

/// What a hydrostatic-tank run measured (times `T = t sqrt(g/H)`, speeds over `sqrt(g H)`,
/// pressures over `rho0 g H`, lengths over `dx`).
#[derive(Clone, Debug, Default)]
pub struct TankFigures {
    pub steps: u64,
    pub end: f64,
    /// Largest max|u| / sqrt(gH) at any step with `T >= settled`, and when.
    pub max_speed_settled: f64,
    pub max_speed_time: f64,
    /// Largest max|u| / sqrt(gH) over the last quarter of the run.
    pub max_speed_last_quarter: f64,
    /// Largest centre-line pressure RMS error, sampled every `T = 1` from `settled` on.
    pub pressure_rms_max: f64,
    /// The same error at the end.
    pub pressure_rms_end: f64,
    /// Compression the equation of state predicts: surface and centre-of-mass displacement.
    pub expected_surface_shift: f64,
    pub expected_com_shift: f64,
    /// Largest |measured displacement - expected|, sampled every `T = 1` from `settled` on.
    pub surface_drift: f64,
    pub com_drift: f64,
    /// The same at the end (signed).
    pub surface_drift_end: f64,
    pub com_drift_end: f64,
    pub density_deviation: f64,
    pub outside: usize,
    pub stopped: Option<String>,
}

/// Runs a hydrostatic-tank scene to `T = t_end`, measuring at rest from `T = settled` on.
pub fn run_tank(spec: &SceneSpec, t_end: f64, settled: f64) -> TankFigures {
    use sph::scenes::centre_line_pressure::CentreLinePressure;
    let mut scene = spec.build().unwrap();
    let probe = *scene
        .measure_as::<CentreLinePressure>()
        .expect("a hydrostatic tank measures its centre-line pressure");
    let (g, depth) = (probe.g, probe.depth);
    let width = 2.0 * probe.x;
    let t_ref = (depth / g).sqrt();
    let dx = scene.dx;
    let rho0 = spec.fluid.rho0;
    let scheme = scene.sim.scheme();
    let (h_c, y_c) = hydrostatic_column(|r| scheme.pressure(r), rho0, g, depth);
    let mut f = TankFigures {
        expected_surface_shift: (h_c - depth) / dx,
        expected_com_shift: (y_c - 0.5 * depth) / dx,
        ..Default::default()
    };
    let surface0 = free_surface(&scene.sim, width, dx);
    let com0 = centre_of_mass_height(&scene.sim);
    let mut next_sample = settled;
    let drifts = |sim: &Simulation<2>, f: &TankFigures| {
        (
            (free_surface(sim, width, dx) - surface0) / dx - f.expected_surface_shift,
            (centre_of_mass_height(sim) - com0) / dx - f.expected_com_shift,
        )
    };
    let result = scene.sim.run_until(t_end * t_ref, |sim, _| {
        let t = sim.time() / t_ref;
        let p = &sim.particles;
        f.density_deviation = f.density_deviation.max(super::density_deviation(p, rho0));
        f.outside = f.outside.max(outside_tank(sim, width).1);
        let speed = probe.speed_ratio(p);
        if t >= settled && speed > f.max_speed_settled {
            f.max_speed_settled = speed;
            f.max_speed_time = t;
        }
        if t >= 0.75 * t_end {
            f.max_speed_last_quarter = f.max_speed_last_quarter.max(speed);
        }
        if t >= next_sample {
            next_sample += 1.0;
            f.pressure_rms_max = f.pressure_rms_max.max(probe.rms_error(p, sim.time()));
            let (s, c) = drifts(sim, &f);
            f.surface_drift = f.surface_drift.max(s.abs());
            f.com_drift = f.com_drift.max(c.abs());
        }
    });
    f.stopped = result.err().map(|e| e.to_string());
    f.steps = scene.sim.steps();
    f.end = scene.sim.time() / t_ref;
    f.pressure_rms_end = probe.rms_error(&scene.sim.particles, scene.sim.time());
    (f.surface_drift_end, f.com_drift_end) = drifts(&scene.sim, &f);
    f
}

/// The built-in hydrostatic tank (width 2H, H = 1 m, c0 = 10 sqrt(gH), α = 0.05, gravity
/// ramped in over T = 1) at `H / dx = resolution`.
pub fn tank(resolution: usize) -> SceneSpec {
    let mut spec = super::scene("hydrostatic_tank");
    spec.discretisation.resolution = resolution;
    spec
}

/// The built-in Taylor–Green box (L = 1, U = 1, Gaussian 3h, h = 1.3 dx, c0 = 10 U, δ = 0.1,
/// δ⁺ shifting) at `resolution`² particles with `nu = U L / re`.
pub fn taylor_green(resolution: usize, re: f64) -> SceneSpec {
    let mut spec = super::scene("taylor_green");
    spec.discretisation.resolution = resolution;
    spec.scheme.params.insert("nu".into(), 1.0 / re);
    spec
}

/// What a periodic-box run measured.
#[derive(Clone, Debug, Default)]
pub struct BoxFigures {
    pub steps: u64,
    pub end: f64,
    /// Smallest fluid pair distance over the run, over `dx`.
    pub min_pair_distance: f64,
    /// When it was reached.
    pub min_pair_time: f64,
    /// Smallest fluid pair distance after the first fifth of the run, over `dx`.
    pub min_pair_distance_late: f64,
    /// Largest `|rho / rho0 - 1|`.
    pub density_deviation: f64,
    /// Largest speed over the initial largest speed.
    pub max_speed: f64,
    /// Kinetic energy at the end over the initial.
    pub kinetic_end: f64,
    /// Kinetic energy sampled every `sample` in time: the largest relative rise between
    /// consecutive samples (`(K_{k+1} - K_k) / K_k`, 0 when it only decays) and how many rises.
    pub kinetic_rise: f64,
    pub kinetic_rises: usize,
    /// The same at every step.
    pub kinetic_rise_per_step: f64,
    /// Mechanical energy (kinetic + elastic) at the end over the initial, and its largest rise
    /// over the initial at any step.
    pub energy_end: f64,
    pub energy_rise: f64,
    /// The largest rise of the mechanical energy from one step to the next, over the initial.
    pub energy_rise_per_step: f64,
    pub stopped: Option<String>,
}

/// Runs a periodic-box scene to `t_end`, sampling the kinetic energy every `sample`.
pub fn run_box(spec: &SceneSpec, t_end: f64, sample: f64) -> BoxFigures {
    let mut scene = spec.build().unwrap();
    run_box_scene(&mut scene, t_end, sample)
}

/// [`run_box`] on a built scene.
pub fn run_box_scene(scene: &mut sph::scenes::Scene, t_end: f64, sample: f64) -> BoxFigures {
    let dx = scene.dx;
    let rho0 = scene.sim.scheme().rho0();
    let k0 = scene.sim.particles.kinetic_energy();
    let u0 = scene.sim.particles.max_speed();
    let e0 = energy(&scene.sim);
    let mut f = BoxFigures {
        min_pair_distance: super::min_fluid_pair_distance(&scene.sim) / dx,
        min_pair_distance_late: f64::INFINITY,
        kinetic_end: 1.0,
        energy_end: 1.0,
        ..Default::default()
    };
    let (mut k_prev, mut k_sample, mut next, mut e_prev) = (k0, k0, sample, e0);
    let result = scene.sim.run_until(t_end, |sim, _| {
        let p = &sim.particles;
        let d = super::min_fluid_pair_distance(sim) / dx;
        if d < f.min_pair_distance {
            f.min_pair_distance = d;
            f.min_pair_time = sim.time();
        }
        if sim.time() > 0.2 * t_end {
            f.min_pair_distance_late = f.min_pair_distance_late.min(d);
        }
        f.density_deviation = f.density_deviation.max(super::density_deviation(p, rho0));
        f.max_speed = f.max_speed.max(p.max_speed() / u0);
        let k = p.kinetic_energy();
        f.kinetic_rise_per_step = f.kinetic_rise_per_step.max((k - k_prev) / k_prev);
        k_prev = k;
        if sim.time() >= next {
            next += sample;
            if k > k_sample {
                f.kinetic_rises += 1;
                f.kinetic_rise = f.kinetic_rise.max((k - k_sample) / k_sample);
            }
            k_sample = k;
        }
        let e = energy(sim);
        f.energy_rise = f.energy_rise.max((e - e0) / e0);
        f.energy_rise_per_step = f.energy_rise_per_step.max((e - e_prev) / e0);
        e_prev = e;
        f.kinetic_end = k / k0;
        f.energy_end = e / e0;
    });
    f.stopped = result.err().map(|e| e.to_string());
    f.steps = scene.sim.steps();
    f.end = scene.sim.time();
    f
}

/// `spec`'s particles with every fluid position moved by a seeded uniform random offset of up
/// to `amplitude dx` per axis, run with `scheme` (densities and pressures as the scene set them).
pub fn perturbed(
    spec: &SceneSpec,
    scheme: impl Fn() -> Box<dyn sph_runtime::Scheme<2>>,
    amplitude: f64,
    seed: u64,
) -> sph::scenes::Scene {
    use rand::{Rng, SeedableRng};
    let mut scene = spec.build_with(scheme()).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut particles = scene.sim.particles.clone();
    let a = amplitude * scene.dx;
    for i in particles.fluid() {
        particles.x[i] += sph_runtime::Vector2::new(rng.gen_range(-a..a), rng.gen_range(-a..a));
        scene.sim.domain.wrap(&mut particles.x[i]);
    }
    scene.sim = Simulation::new(
        particles,
        scene.sim.domain.clone(),
        scheme(),
        scene.sim.config.clone(),
    )
    .unwrap();
    scene
}

/// The dam-break bounds both tiers assert: run to the end, `|rho/rho0 - 1| < band`, the
/// mechanical energy never above `E(0)` by more than `1e-4 E(0)` (the issue asks for 1%), no
/// fluid particle centre half a spacing or more past the wall surface (where the first wall
/// layer is), the far wall reached, and at least half of the energy dissipated by the end.
pub fn assert_dam_break(f: &DamBreakFigures, band: f64) {
    assert!(f.stopped.is_none(), "guard stop: {:?}", f.stopped);
    assert!(f.end >= 8.0);
    assert!(
        f.density_deviation < band,
        "density {}",
        f.density_deviation
    );
    assert!(
        f.energy_rise < 1e-4,
        "energy rose by {} E(0)",
        f.energy_rise
    );
    assert!(
        f.outside_depth < 0.5,
        "a particle {} dx outside the tank",
        f.outside_depth
    );
    assert!(
        f.impact.is_some_and(|t| t < 3.5),
        "far wall reached at {:?}",
        f.impact
    );
    assert!(f.energy_end < 0.5, "E(end) = {} E(0)", f.energy_end);
}

/// Taylor–Green at Re = 10⁴ with `kernel` at `n`² to t = 5, kinetic energy sampled every 0.05.
pub fn run_taylor_green_re_1e4(kernel: &str, n: usize) -> BoxFigures {
    let mut spec = taylor_green(n, 1e4);
    spec.discretisation.kernel = kernel.to_string();
    if kernel != "gaussian" {
        spec.discretisation.cutoff = None;
    }
    let start = std::time::Instant::now();
    let f = run_box(&spec, 5.0, 0.05);
    println!(
        "Taylor-Green Re 1e4, {n}², {kernel:?}, to t = 5 ({:.1} s): {f:#?}",
        start.elapsed().as_secs_f64()
    );
    f
}

/// The Taylor–Green bounds: no NaN or guard stop, no pairing after the first fifth of the run
/// (and from the start when `whole_run`), kinetic energy never rising between samples, the
/// mechanical energy never rising from one step to the next, the speed bounded by its initial
/// value (+10%).
pub fn assert_taylor_green(f: &BoxFigures, whole_run: bool) {
    assert!(f.stopped.is_none(), "guard stop: {:?}", f.stopped);
    assert!(
        f.min_pair_distance_late > 0.5,
        "pairs at {} dx",
        f.min_pair_distance_late
    );
    if whole_run {
        assert!(
            f.min_pair_distance > 0.5,
            "pairs at {} dx",
            f.min_pair_distance
        );
    }
    assert_eq!(
        f.kinetic_rises, 0,
        "kinetic energy rose by {}",
        f.kinetic_rise
    );
    assert!(
        f.energy_rise_per_step <= 1e-12,
        "energy rose by {}",
        f.energy_rise_per_step
    );
    assert!(f.max_speed < 1.1, "max speed {}", f.max_speed);
}

/// The tensile-instability trigger: Taylor–Green (no background pressure, Re = 100, `n`², to
/// t = 2) with `kernel` at `h_over_dx`, with or without δ⁺ shifting, for library scheme `s`.
pub fn run_tensile(
    s: &sph::schemes::LibraryScheme,
    kernel: &str,
    h_over_dx: f64,
    n: usize,
    shifting: bool,
) -> BoxFigures {
    let mut spec = taylor_green(n, 100.0);
    if !shifting {
        spec.shifting = None;
    }
    spec.discretisation.kernel = kernel.to_string();
    spec.discretisation.h_over_dx = h_over_dx;
    if kernel != "gaussian" {
        spec.discretisation.cutoff = None;
    }
    let spec = sph::scenes::variant::with_scheme(&spec, s);
    let start = std::time::Instant::now();
    let f = run_box(&spec, 2.0, 0.05);
    println!(
        "tensile trigger {} {kernel:?} h/dx {h_over_dx} {n}² shifting {shifting} ({:.1} s): min pair {:.3} dx at t = {:.3}, |rho/rho0 - 1| {:.4}, max speed {:.3} U, K(end)/K(0) {:.4}, stopped {:?}",
        s.name,
        start.elapsed().as_secs_f64(),
        f.min_pair_distance,
        f.min_pair_time,
        f.density_deviation,
        f.max_speed,
        f.kinetic_end,
        f.stopped
    );
    f
}

/// What a perturbed-lattice run measured: speeds over `U` (box) or `sqrt(g a)` (column).
#[derive(Clone, Debug, Default)]
pub struct PerturbedFigures {
    pub density_deviation: f64,
    pub max_speed: f64,
    pub stopped: Option<String>,
}

/// The built-in scene `scene` (`taylor_green` without shifting, or `dam_break`) at
/// `resolution`, fluid positions perturbed by ±20% dx (seed 7), `steps` steps, for every
/// library scheme and valid effect set.
pub fn run_perturbed(
    scene: &str,
    resolution: usize,
    steps: usize,
) -> Vec<(String, PerturbedFigures)> {
    use sph_runtime::kernel::{Kernel, SmoothingKernel};
    let mut base = super::scene(scene);
    base.discretisation.resolution = resolution;
    base.shifting = None;
    let kernel = base.kernel().unwrap();
    let (rho0, c0) = (base.fluid.rho0, base.fluid.c0);
    let speed_scale = if scene == "dam_break" {
        (9.81_f64 * 0.1).sqrt()
    } else {
        1.0
    };
    let mut out = Vec::new();
    for s in sph::schemes::library() {
        for set in super::effect_sets(s.effects, true) {
            // The scene's values: rho0 and c0 from [fluid], its viscosity (Taylor–Green's
            // nu = 0.01, the dam break's alpha = 0.02), delta = 0.1.
            let value = |n: &str| match n {
                "rho0" => Some(rho0),
                "c0" => Some(c0),
                "nu" if scene == "taylor_green" => Some(0.01),
                "nu" => Some(0.02 * kernel.h() * c0 / 8.0),
                "alpha" => Some(0.02),
                "delta" => Some(0.1),
                // The printed diffusion with lengths in spacings; EDAC's damping; the summed
                // density's free-surface clamp where there is a free surface.
                "ell" => Some(base.dx()),
                "edac_alpha" => Some(0.5),
                "rho_floor" => Some(if scene == "dam_break" { rho0 } else { 0.0 }),
                _ => None,
            };
            let build =
                || (s.build)(Kernel::new(kernel.choice(), kernel.h(), 2), &value, set).unwrap();
            let mut sc = perturbed(&base, build, 0.2, 7);
            let mut f = PerturbedFigures::default();
            for _ in 0..steps {
                if let Err(e) = sc.sim.step() {
                    f.stopped = Some(e.to_string());
                    break;
                }
                let p = &sc.sim.particles;
                f.density_deviation = f.density_deviation.max(super::density_deviation(p, rho0));
                f.max_speed = f.max_speed.max(p.max_speed() / speed_scale);
            }
            let name = format!("{} [{}]", s.name, set.names(s.effects).join(", "));
            println!(
                "perturbed {scene} {name}: |rho/rho0 - 1| {:.4}, max speed {:.3}, stopped {:?}",
                f.density_deviation, f.max_speed, f.stopped
            );
            out.push((name, f));
        }
    }
    out
}
