//! At every step of the default dam break at half its resolution (a/dx = 20, to
//! T = t sqrt(g/a) = 3: the collapse and the surge along the floor), the paper's incremental
//! bin update and a Verlet list give exactly the pair list of a fresh cell-list rebuild.

use crate::common;

use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::neighbours::{IncrementalBins, NeighbourSearch, PairList, VerletList};

#[test]
fn incremental_and_verlet_lists_equal_a_rebuild_at_every_step() {
    let mut spec = common::scene("dam_break");
    spec.discretisation.resolution = 20;
    let mut scene = spec.build().unwrap();
    let radius = scene.sim.kernel().support();
    let mut inc = IncrementalBins::<2>::new(radius);
    let mut ver = VerletList::<2>::new(radius, 0.5 * scene.dx);
    let (mut a, mut b) = (PairList::default(), PairList::default());
    let mut steps = 0usize;
    let mut changed = 0usize;
    let mut mismatches = Vec::new();
    scene
        .sim
        .run_until(spec.run.end_time, |sim, _| {
            inc.update(&sim.particles.x, &sim.domain, &mut a);
            ver.update(&sim.particles.x, &sim.domain, &mut b);
            if a != sim.pairs || b != sim.pairs {
                mismatches.push(sim.steps());
            }
            steps += 1;
            changed += inc.last_changed();
        })
        .unwrap();
    let fraction = changed as f64 / (steps as f64 * scene.sim.particles.len() as f64);
    println!(
        "dam_break neighbour lists: {steps} steps, {:.2}% of particles change bin per step, {} Verlet rebuilds, {} pairs at the end",
        100.0 * fraction,
        ver.rebuilds(),
        scene.sim.pairs.len()
    );
    assert!(
        mismatches.is_empty(),
        "lists differ from the rebuild at steps {:?}",
        &mismatches[..mismatches.len().min(10)]
    );
    assert!(steps > 2500, "{steps} steps");
    assert!(
        ver.rebuilds() > 1 && ver.rebuilds() < steps / 2,
        "Verlet rebuilt {} times",
        ver.rebuilds()
    );
    assert!(fraction > 0.0 && fraction < 0.5);
}
