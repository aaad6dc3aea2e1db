//! The hard cases of the stability suite, as runs that return what they measured; the fast
//! tier (`tests/stability.rs`) and the long tier (`tests/stability_long.rs`) run them at
//! different resolutions and durations and assert bounds on the figures.

use sph::scenes::spec::{DamBreakGeometry, Geometry, SceneSpec};
use sph_runtime::energy::mechanical_energy;
use sph_runtime::Simulation;

/// Mechanical energy (kinetic + potential + elastic) of the fluid at the simulation's state.
pub fn energy(sim: &Simulation<2>) -> f64 {
    mechanical_energy(
        &sim.particles,
        sim.scheme(),
        sim.config.body_force.at(sim.time()),
    )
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
    spec.geometry = Geometry::DamBreak(DamBreakGeometry {
        column_width: 0.1,
        column_height: 0.1,
        tank_length: 0.4,
        tank_height: 0.3,
    });
    spec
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

/// Runs a dam-break scene with geometry [`DamBreakGeometry`] to `T = t sqrt(g/a) = t_end`.
pub fn run_dam_break(spec: &SceneSpec, t_end: f64) -> DamBreakFigures {
    let Geometry::DamBreak(geo) = &spec.geometry else {
        panic!("not a dam break")
    };
    let (a, len, g) = (geo.column_width, geo.tank_length, 9.81);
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
    use sph::scenes::hydrostatic_tank::CentreLinePressure;
    let Geometry::HydrostaticTank(geo) = &spec.geometry else {
        panic!("not a hydrostatic tank")
    };
    let g = 9.81;
    let (width, depth) = (geo.width, geo.depth);
    let t_ref = (depth / g).sqrt();
    let mut scene = spec.build().unwrap();
    let dx = scene.dx;
    let rho0 = spec.fluid.rho0;
    let probe = CentreLinePressure {
        x: 0.5 * width,
        depth,
        rho0,
        g,
        body_force: scene.sim.config.body_force,
        kernel: *scene.sim.kernel(),
    };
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
