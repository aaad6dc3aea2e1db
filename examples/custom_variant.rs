//! A variant of your own: the paper's scheme with Tait's equation of state
//! `p = c0^2 rho0 / 7 ((rho / rho0)^7 - 1)` (Monaghan 1994) instead of the linear one.
//!
//! Copy this file, change a term, and `cargo run --release --example custom_variant`: a term
//! of the wrong unit or shape is a compile error underlining it; a scheme that compiles is
//! checked against the hand-written reference and run on a short dam break.

use sph::check::{compare, DEFAULT_SETS};
use sph::reference::{Diffusion, LoopReference, PaperWcsph, Viscosity};
use sph::runtime::kernel::{Kernel, KernelKind};
use sph::runtime::Scheme;
use sph::scenes::{builtin::builtin, dam_break::SurgeFront, load::parse_scene};
use sph::sph_scheme;

sph_scheme! {
    /// The paper's scheme with Tait's equation of state.
    pub scheme TaitWcsph {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s, delta: 1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair pi_ij = 8 * dot(ug_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
        p = c0 * c0 * rho0 / 7 * (pow(rho / rho0, 7) - 1);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        effect viscosity: d(u)/dt += nu * rho0 / rho_i * sum_j(pi_ij * gradW_ij * V_j);
        effect gravity: d(u)/dt += body_force;
        d(x)/dt = u;
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (h, dx) = (0.13, 0.1);
    let params = TaitWcsphParams {
        c0: 20.0,
        rho0: 1000.0,
        nu: 1e-3,
        delta: 0.1,
    };
    let mine = TaitWcsph::new(h, params);
    // The nearest hand-written scheme: the paper's, linear equation of state.
    let kernel = Kernel::new(KernelKind::WendlandC2, h, 2);
    let diffusion = Diffusion::MolteniColagrossi { delta: 0.1 };
    let viscosity = Viscosity::Paper { nu: 1e-3 };
    let nearest = LoopReference::new(PaperWcsph {
        kernel,
        rho0: 1000.0,
        c0: 20.0,
        diffusion,
        diffusion_with_walls: true,
        viscosity,
    });
    // Same state, same rates (the equation of state only sets p); p(rho) itself differs.
    println!(
        "{} vs the hand-written reference:\n{}\n",
        mine.name(),
        compare(&mine, &nearest, &DEFAULT_SETS, dx)
    );
    println!(
        "{}",
        TaitWcsph::<2>::PLAN
            .lines()
            .take(12)
            .collect::<Vec<_>>()
            .join("\n")
    );

    let mut spec = parse_scene(builtin("dam_break").unwrap(), "builtin:dam_break")?;
    spec.discretisation.resolution = 20;
    let dx = spec.dx();
    let mut scene = spec.build_with(Box::new(TaitWcsph::new(1.3 * dx, params)))?;
    let front = *scene.measure_as::<SurgeFront>().unwrap();
    scene.sim.run_to(1.0 / (9.81f64 / 0.1).sqrt())?;
    println!(
        "\nTait dam break, a/dx = 20: front x/a = {:.3} at T = 1",
        front.front(&scene.sim.particles)
    );
    Ok(())
}
