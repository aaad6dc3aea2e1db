//! `Simulation::memory_use`: the parts of a run's memory add up to what its columns and
//! lists hold, counted independently here from their lengths.

use crate::common;
use sph_runtime::memory_use::MemoryUse;

fn part(m: &MemoryUse, name: &str) -> usize {
    m.parts
        .iter()
        .find(|p| p.name == name)
        .unwrap_or_else(|| panic!("no part {name:?} in {m:?}"))
        .bytes
}

#[test]
fn the_memory_parts_are_the_columns_and_lists_a_dam_break_holds() {
    let mut spec = common::scene("dam_break");
    spec.discretisation.resolution = 20;
    // Renumbered (so the storage-order column is filled) before the last step.
    spec.discretisation.reorder_every = Some(4);
    let mut scene = spec.build().unwrap();
    for _ in 0..5 {
        scene.sim.step().unwrap();
    }
    let sim = &scene.sim;
    let m = sim.memory_use();
    let (n, pairs) = (sim.particles.len(), sim.pairs.len());
    // Columns of 2-vectors (x, u, ug), of f64 or u64 (rho, p, m, id, order), and the
    // scheme's auxiliary columns.
    let aux: usize = sim.particles.aux.iter().map(|c| 8 * c.len()).sum();
    let vec_headers = sim.particles.aux.len() * std::mem::size_of::<Vec<f64>>();
    assert_eq!(
        part(&m, "particles"),
        n * (3 * 16 + 5 * 8) + aux + vec_headers
    );
    // u32 columns and row offsets.
    assert_eq!(part(&m, "pair list"), 4 * (pairs + sim.pairs.n_rows() + 1));
    // The paper's scheme keeps one kernel value (F) per pair of the fluid rows.
    let fluid_pairs = sim.pairs.offsets[sim.particles.n_fluid()] as usize;
    assert_eq!(part(&m, "kept kernel values"), 8 * fluid_pairs);
    // The Verlet list holds its candidates within R + skin: more than the pairs, and fewer
    // than ((R + s) / R)^2 times them with margin (R = 2h = 2.6 dx, s = 0.5 dx: 1.42).
    let candidates = part(&m, "Verlet candidates") as f64 / 4.0;
    let ratio = candidates / pairs as f64;
    println!("dam break a/dx = 20: {}", m.summary(n, pairs));
    assert!(ratio > 1.0 && ratio < 1.6, "candidates / pairs = {ratio}");
    // A parallel search writes its rows through per-chunk buffers that keep the last
    // list written (the pairs) between updates; a serial one writes straight into the list.
    assert_eq!(part(&m, "search row buffers"), 4 * pairs + 4 * n);
    assert_eq!(m.total(), m.parts.iter().map(|p| p.bytes).sum::<usize>());
}
