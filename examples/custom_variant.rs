//! A variant of your own: the paper's scheme with Tait's EOS (Monaghan 1994), checked against
//! the nearest library variant, run on a coarse dam break. A wrong unit is a compile error.
use sph::check::{compare, DEFAULT_SETS};
use sph::runtime::kernel::KernelKind;
use sph::scenes::{builtin::builtin, dam_break::SurgeFront, load::parse_scene};
use sph::schemes::catalog::{paper_block, CHECK_DX, CHECK_H};

sph::sph_scheme! {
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
    let params = TaitWcsphParams {
        c0: 20.0,
        rho0: 1000.0,
        nu: 1e-3,
        delta: 0.1,
    };
    // Rates from one state agree with `mueller2024` (pressures are state); only p(rho) differs.
    let nearest = paper_block(
        KernelKind::WendlandC2,
        &["diffusion", "viscosity", "gravity"],
    );
    let report = compare(
        &TaitWcsph::new(CHECK_H, params),
        &nearest,
        &DEFAULT_SETS,
        CHECK_DX,
    );
    println!("TaitWcsph vs mueller2024:\n{report}");
    assert!(
        report.drho < 1e-12 && report.du < 1e-12,
        "the rates must agree"
    );
    let mut spec = parse_scene(builtin("dam_break").unwrap(), "builtin:dam_break")?;
    spec.discretisation.resolution = 20;
    let mut scene = spec.build_with(Box::new(TaitWcsph::new(1.3 * spec.dx(), params)))?;
    scene.sim.run_to(1.0 / (9.81f64 / 0.1).sqrt())?;
    let x = scene
        .measure_as::<SurgeFront>()
        .unwrap()
        .front(&scene.sim.particles);
    println!("Tait dam break, a/dx = 20: front x/a = {x:.3} at T = 1");
    Ok(())
}
