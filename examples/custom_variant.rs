//! A variant of your own: the paper's scheme with Tait's EOS (Monaghan 1994), checked against
//! the nearest library variant, run on a coarse dam break. A wrong unit is a compile error.
use sph::{check::against_library, check::catalog, scenes::spec::SceneSpec};

sph::sph_scheme! {
    /// The paper's scheme with Tait's equation of state.
    pub scheme TaitWcsph {
        kernel: wendland_c2;
        param c0: m/s, rho0: kg/m^3, nu: m^2/s, delta: 1;
        field rho: kg/m^3, p: Pa, u: vec m/s;
        pair pi_ij = 2 * (d + 2) * dot(ug_j - u_i, dx_ij) / (r2_ij + 0.01 * h * h);
        p = c0 * c0 * rho0 / 7 * (pow(rho / rho0, 7) - 1);
        effect continuity: d(rho)/dt += -rho_i * sum_j(dot(u_j - u_i, gradW_ij) * V_j);
        effect diffusion: d(rho)/dt += delta * h * c0 * sum_j(2 * (rho_j - rho_i) * dot(dx_ij, gradW_ij) / (r2_ij + 0.01 * h * h) * V_j);
        effect pressure: d(u)/dt += -1 / rho_i * sum_j((p_j + p_i) * gradW_ij * V_j);
        effect viscosity: d(u)/dt += nu * rho0 / rho_i * sum_j(pi_ij * gradW_ij * V_j);
        effect gravity: d(u)/dt += body_force;
        d(x)/dt = u;
        limit viscous: nu;
        conserves: momentum;
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Rates from one state agree with `mueller2024` (pressures are state); only p(rho) differs.
    let mine = TaitWcsph::new(catalog::CHECK_H, TaitWcsphParams::from_fn(catalog::value)?);
    let report = against_library(&mine, "mueller2024")?;
    println!("TaitWcsph vs mueller2024:\n{report}");
    assert!(
        report.drho < 1e-12 && report.du < 1e-12,
        "the rates must agree"
    );
    let mut spec = SceneSpec::builtin("dam_break")?;
    spec.discretisation.resolution = 20;
    let scheme = TaitWcsph::with_kernel(spec.kernel()?, mine.params);
    let mut scene = spec.build_with(Box::new(scheme))?;
    scene.sim.run_to(1.0 / (9.81f64 / 0.1).sqrt())?;
    let (names, values) = (scene.measure.names(), scene.measure.values(&scene.sim));
    println!("Tait dam break, a/dx = 20: {names:?} = {values:.3?}");
    Ok(())
}
