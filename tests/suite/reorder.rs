//! Renumbering the fluid particles in cell order (`sph_runtime::reorder`) changes where they
//! are stored, not what they do: on the dam break at a/dx = 20 a run renumbered every 10 steps
//! follows the run never renumbered to round-off, particle by particle (matched by id); it
//! is the same run on any thread count; and after each renumbering the fluid is stored by
//! cell, then id.

use crate::common;

use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::neighbours::CellGrid;
use sph_runtime::pair_pass::Execution;
use sph_runtime::Simulation;

const STEPS: u64 = 400;

fn dam_break(reorder_every: u64, exec: Execution) -> (Simulation<2>, f64) {
    let mut spec = common::scene("dam_break");
    spec.discretisation.resolution = 20;
    spec.discretisation.reorder_every = Some(reorder_every);
    let mut scene = spec.build().unwrap();
    scene.sim.config.exec = exec;
    (scene.sim, scene.dx)
}

/// Per id: position, velocity and density.
fn by_id(sim: &Simulation<2>) -> Vec<(u64, [f64; 5])> {
    let p = &sim.particles;
    let mut rows: Vec<(u64, [f64; 5])> = p
        .fluid()
        .map(|i| (p.id[i], [p.x[i].x, p.x[i].y, p.u[i].x, p.u[i].y, p.rho[i]]))
        .collect();
    rows.sort_by_key(|r| r.0);
    rows
}

#[test]
fn a_renumbered_dam_break_follows_the_unrenumbered_one_to_round_off() {
    let (mut plain, dx) = dam_break(0, Execution::Parallel);
    let (mut sorted, _) = dam_break(10, Execution::Parallel);
    let built: Vec<u64> = sorted.particles.id.clone();
    let grid = CellGrid::new(&sorted.domain, sorted.kernel().support());
    let mut renumbered = 0;
    for _ in 0..STEPS {
        plain.step().unwrap();
        let before = sorted.particles.id.clone();
        sorted.step().unwrap();
        if sorted.particles.id != before {
            renumbered += 1;
        }
        if (sorted.steps() - 1) % 10 == 0 && sorted.steps() > 1 {
            // Renumbered at the start of this step: sorted by (cell, id), the cell that of
            // the position then (the step has moved each particle by less than a cell).
            let p = &sorted.particles;
            let nf = p.n_fluid();
            assert!(
                (1..nf).all(|i| p.sort_key(i - 1) < p.sort_key(i)),
                "step {}: fluid not stored by (cell, id)",
                sorted.steps()
            );
            let moved_cell = p
                .fluid()
                .filter(|&i| grid.cell(&p.x[i]) as u64 != p.order[i])
                .count();
            assert!(
                moved_cell * 20 < nf,
                "step {}: {moved_cell} of {nf} not in their key's cell",
                sorted.steps()
            );
        }
    }
    assert_ne!(sorted.particles.id, built, "the run never renumbered");
    assert!(renumbered >= 2, "renumbered {renumbered} times");
    let (a, b) = (by_id(&plain), by_id(&sorted));
    assert_eq!(a.len(), b.len());
    let (mut dx_max, mut du_max, mut drho_max) = (0.0f64, 0.0f64, 0.0f64);
    for ((ia, va), (ib, vb)) in a.iter().zip(&b) {
        assert_eq!(ia, ib);
        dx_max = dx_max.max((va[0] - vb[0]).hypot(va[1] - vb[1]) / dx);
        du_max = du_max.max((va[2] - vb[2]).hypot(va[3] - vb[3]));
        drho_max = drho_max.max((va[4] - vb[4]).abs() / 1000.0);
    }
    println!(
        "dam break a/dx = 20, {STEPS} steps, renumbered {renumbered} times: positions {dx_max:.1e} dx, \
         velocities {du_max:.1e} m/s, densities {drho_max:.1e} rho0 from the run never renumbered"
    );
    assert!(dx_max < 1e-11 && du_max < 1e-11 && drho_max < 1e-13);
    assert!((plain.time() - sorted.time()).abs() < 1e-12 * plain.time());
}

#[test]
fn a_renumbered_run_is_the_same_on_any_thread_count() {
    let (mut serial, _) = dam_break(10, Execution::Serial);
    let (mut parallel, _) = dam_break(10, Execution::Parallel);
    for _ in 0..STEPS / 2 {
        serial.step().unwrap();
        parallel.step().unwrap();
    }
    assert_eq!(serial.particles.id, parallel.particles.id);
    assert_eq!(serial.particles.x, parallel.particles.x);
    assert_eq!(serial.particles.u, parallel.particles.u);
    assert_eq!(serial.particles.rho, parallel.particles.rho);
    assert_eq!(serial.time(), parallel.time());
}
