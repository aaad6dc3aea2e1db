//! Taylor–Green vortex (Re = 100) built from the runtime's pieces, without a scene file:
//! lattice particles, a periodic domain, a kernel, the paper's scheme (hand-written loop
//! reference) and δ⁺ shifting. Prints max |u| over the analytic decay and the velocity L2 error.
//! 30 x 30 particles keep it to a few seconds; at 50 x 50 max |u| is within 2% at t = 1.
//!
//! Run with `cargo run --release --example taylor_green`.

use sph::reference::{Diffusion, LoopReference, PaperWcsph, Viscosity};
use sph::scenes::taylor_green::TaylorGreen;
use sph_runtime::kernel::{Kernel, KernelChoice};
use sph_runtime::lattice::block;
use sph_runtime::shifting::Shifting;
use sph_runtime::{Domain, Particle, Particles, Simulation, SimulationConfig, Vector2};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Unit box, 30 x 30 particles, U = 1, nu = 0.01 (Re = 100), c0 = 10 U.
    let (length, n) = (1.0, 30);
    let dx = length / n as f64;
    let params = PaperWcsph {
        kernel: Kernel::new(
            KernelChoice {
                def: &sph::kernels::GAUSSIAN,
                support: 3.0,
            },
            1.3 * dx,
            2,
        ),
        rho0: 1.0,
        c0: 10.0,
        diffusion: Diffusion::MolteniColagrossi { delta: 0.1 },
        diffusion_with_walls: false,
        viscosity: Viscosity::Paper { nu: 0.01 },
    };
    let exact = TaylorGreen {
        length,
        u0: 1.0,
        nu: 0.01,
        rho0: params.rho0,
    };

    // Fluid particles on the lattice with the analytic velocity and pressure at t = 0.
    let fluid: Vec<Particle<2>> = block(Vector2::zeros(), n, n, dx)
        .into_iter()
        .map(|x| {
            let p = exact.pressure(&x, 0.0);
            let rho = params.density(p);
            Particle {
                x,
                u: exact.velocity(&x, 0.0),
                rho,
                p,
                m: rho * dx * dx,
            }
        })
        .collect();
    let particles = Particles::new(&fluid, &[]); // no walls
    let domain =
        Domain::new(Vector2::zeros(), Vector2::new(length, length)).with_periodic([true, true]);

    let mut config = SimulationConfig::new(dx);
    config.shifting = Some(Shifting::default());
    let scheme = Box::new(LoopReference::new(params));
    let mut sim = Simulation::new(particles, domain, scheme, config)?;

    println!("{n}x{n} particles, h = 1.3 dx, Gaussian cut at 3h, shifting on");
    println!(
        "{:>6} {:>6} {:>12} {:>10}",
        "t", "steps", "max|u| ratio", "L2 error"
    );
    for t_end in [0.25, 0.5, 1.0] {
        sim.run_to(t_end)?;
        let t = sim.time();
        println!(
            "{:>6.3} {:>6} {:>12.4} {:>10.4}",
            t,
            sim.steps(),
            exact.max_speed_ratio(&sim.particles, t),
            exact.l2_error(&sim.particles, t),
        );
    }
    Ok(())
}
