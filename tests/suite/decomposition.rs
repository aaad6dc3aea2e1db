//! The domain decomposition a run over several processes will use
//! (`sph_runtime::decomposition`), on the dam break in 2D and 3D after it has moved: every
//! pair of the simulation's own pair list whose `i` a rank owns has its `j` owned by that
//! rank or in its halo, for 2 and 4 ranks; and the plan's field selection
//! (`sph_runtime::halo_traffic`) sends less than whole particles would.

use crate::common;

use sph_runtime::decomposition::Decomposition;
use sph_runtime::halo_traffic::{halo_traffic, selected_particle_bytes, whole_particle_bytes};
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::neighbours::SearchKind;
use sph_runtime::Simulation;

/// The kernel's support plus the Verlet skin: the reach a rank's halo must cover.
fn reach<const D: usize>(sim: &Simulation<D>) -> f64 {
    let skin = match sim.config.search {
        SearchKind::Verlet { skin } => skin,
        _ => 0.0,
    };
    sim.scheme().kernel().support() + skin
}

/// Checks the halos of `ranks` ranks against the pair list and returns the traffic ratio
/// (selected bytes over whole-particle bytes, all ranks together).
fn check<const D: usize>(sim: &Simulation<D>, ranks: usize) -> f64 {
    let p = &sim.particles;
    let d = Decomposition::balanced(&p.x, &sim.domain, reach(sim), ranks);
    let owners = d.owners(&p.x);
    let halos = d.halos(&p.x);
    let mut crossing = 0;
    for (i, j) in sim.pairs().iter() {
        let r = owners[i];
        if owners[j] != r {
            crossing += 1;
            assert!(
                halos[r].binary_search(&j).is_ok(),
                "{D}D, {ranks} ranks: pair ({i}, {j}) crosses from rank {r}, but {j} is not in its halo"
            );
        }
    }
    assert!(
        crossing > 0,
        "{D}D, {ranks} ranks: no pair crosses a rank boundary"
    );
    let plan = sim
        .scheme()
        .plan()
        .expect("a compiled scheme reports its plan");
    let traffic = halo_traffic(&d, p, &plan);
    let selected: usize = traffic.iter().map(|t| t.selected_bytes).sum();
    let whole: usize = traffic.iter().map(|t| t.whole_bytes).sum();
    let halo: usize = traffic.iter().map(|t| t.halo).sum();
    println!(
        "{D}D dam break, {ranks} ranks ({} particles): imbalance {:.1}%, halo particles {:.1}% of the owned (all ranks), {} B per halo particle per step from the plan against {} B whole ({} passes): {:.0}% of the traffic",
        p.len(),
        100.0 * d.imbalance(&p.x),
        100.0 * halo as f64 / p.len() as f64,
        selected_particle_bytes(&plan),
        whole_particle_bytes(p) * plan.passes.len(),
        plan.passes.len(),
        100.0 * selected as f64 / whole as f64
    );
    selected as f64 / whole as f64
}

/// `name` at `resolution`, run `steps` steps, then checked for 2 and 4 ranks.
fn check_scene<const D: usize>(name: &str, resolution: usize, steps: usize) {
    let mut spec = common::scene(name);
    spec.discretisation.resolution = resolution;
    let mut scene = spec.build_in::<D>().unwrap();
    for _ in 0..steps {
        scene.sim.step().unwrap();
    }
    for ranks in [2, 4] {
        let ratio = check(&scene.sim, ranks);
        assert!(
            ratio < 0.9,
            "{D}D: the plan's selection is {ratio} of whole particles"
        );
    }
}

#[test]
fn halos_hold_every_pair_that_crosses_a_rank_in_2d_and_3d() {
    check_scene::<2>("dam_break", 20, 200);
    check_scene::<3>("dam_break_3d", 8, 100);
}
