//! The hydrostatic tank in three dimensions, built in Rust until the scene format states a
//! dimension (issue 17): water at rest in an open box `W x W x H` (`W = H = 1 m`), `dx = H/n`,
//! gravity `-9.81` along `z` ramped in over `sqrt(H/g)` (Adami et al. 2012, §6, as the 2D
//! scene `hydrostatic_tank`), the paper's scheme (`Mueller2024::<3>`, Wendland C2 at
//! `h = 1.3 dx`, `c0 = 10 sqrt(g H)`, Molteni–Colagrossi diffusion `delta = 0.1`, the
//! viscosity of `alpha = 0.05`), Adami walls of as many layers as the support needs, rising
//! 20% above the water, and the Verlet list with a skin of `dx / 2`.
//!
//! [`pressure_error`] is the 2D measure's in 3D: the RMS of
//! `(p(z_k) - rho0 g (H - z_k)) / (rho0 g H)` at the 19 heights `z_k = k H / 20` on the
//! vertical centre line, `p` interpolated by Shepard's sum over the fluid.

use crate::schemes::{Mueller2024, Mueller2024Params};
use sph_runtime::body_force::BodyForce;
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::lattice::{block_nd, layers_for, walls_nd};
use sph_runtime::neighbours::SearchKind;
use sph_runtime::pair_pass::Execution;
use sph_runtime::viscosity_alpha::nu_from_alpha;
use sph_runtime::{Domain, Particle, Particles, Simulation, SimulationConfig, Vector};

/// Gravity, m/s².
pub const G: f64 = 9.81;
/// The water's reference density, kg/m³.
pub const RHO0: f64 = 1000.0;

/// The tank at `n` particles per metre of depth, its passes run by `exec`.
pub fn tank(n: usize, exec: Execution) -> Simulation<3> {
    let depth = 1.0;
    let dx = depth / n as f64;
    let h = 1.3 * dx;
    let c0 = 10.0 * (G * depth).sqrt();
    let scheme = Mueller2024::<3>::new(
        h,
        Mueller2024Params {
            c0,
            rho0: RHO0,
            nu: nu_from_alpha(0.05, h, c0, 3),
            delta: 0.1,
        },
    )
    .with_effects(&["diffusion", "viscosity", "gravity"])
    .expect("the paper's effects");
    let layers = layers_for(scheme.kernel.support(), dx);
    let particle = |x: Vector<3>| Particle {
        x,
        u: Vector::<3>::zeros(),
        rho: RHO0,
        p: 0.0,
        m: RHO0 * dx.powi(3),
    };
    let fluid: Vec<Particle<3>> = block_nd(Vector::<3>::zeros(), [n, n, n], dx)
        .into_iter()
        .map(particle)
        .collect();
    let walls: Vec<Particle<3>> = walls_nd(
        Vector::<3>::zeros(),
        [n, n, n + n / 5],
        dx,
        layers,
        [(true, true), (true, true), (true, false)],
    )
    .into_iter()
    .map(particle)
    .collect();
    let margin = (layers + 1) as f64 * dx;
    let domain = Domain::new(
        Vector::<3>::repeat(-margin),
        Vector::<3>::new(depth + margin, depth + margin, 1.5 * depth),
    );
    let mut config = SimulationConfig::<3>::new(dx);
    config.body_force = BodyForce {
        g: Vector::<3>::new(0.0, 0.0, -G),
        ramp_time: (depth / G).sqrt(),
    };
    config.search = SearchKind::Verlet { skin: 0.5 * dx };
    config.exec = exec;
    Simulation::new(
        Particles::new(&fluid, &walls),
        domain,
        Box::new(scheme),
        config,
    )
    .expect("the tank is a valid simulation")
}

/// The centre-line pressure's RMS error relative to `rho0 g H` (module docs).
pub fn pressure_error(sim: &Simulation<3>) -> f64 {
    let kernel = sim.scheme().kernel();
    // No periodic axis: any box gives plain distances.
    let open = Domain::new(Vector::<3>::zeros(), Vector::<3>::zeros());
    let errors: Vec<f64> = (1..20)
        .map(|k| {
            let z = k as f64 / 20.0;
            let x = Vector::<3>::new(0.5, 0.5, z);
            let p =
                super::probes::shepard(&sim.particles, &open, &kernel, x, |j| sim.particles.p[j]);
            (p - RHO0 * G * (1.0 - z)) / (RHO0 * G)
        })
        .collect();
    (errors.iter().map(|e| e * e).sum::<f64>() / errors.len() as f64).sqrt()
}
