//! A run over several ranks equals the single-process run bit for bit
//! (`sph::distributed`, `sph_runtime::halo`): the dam break (Adami walls, gravity) and the
//! Taylor-Green vortex (periodic, shifting) after 200 steps on 2 and 4 ranks that are threads
//! of this process, with halo rebuilds, migration and rebalancing forced often. The dam break
//! is distributed after 1000 steps of one process, while its front runs along the floor.

use crate::common;

use sph::distributed::{halo_config, on_threads, owned_state, run_on_threads, ParticleState};
use sph_runtime::halo_exchange::HaloConfig;
use sph_runtime::Simulation;

/// The scene `name` at `resolution`, as one process builds it, restored to its state after
/// `warm_up` steps (so that particles move across cells in the steps compared: the dam
/// break's column has barely started to fall after 200 steps).
fn build<const D: usize>(
    name: &str,
    resolution: usize,
    warm_up: u64,
) -> impl Fn() -> Simulation<D> + Sync {
    let mut spec = common::scene(name);
    spec.discretisation.resolution = resolution;
    warmed(
        move || spec.build_in::<D>().expect("the scene builds").sim,
        warm_up,
    )
}

/// `make`'s simulation after `warm_up` steps: stepped once here, restored in every call.
fn warmed<const D: usize>(
    make: impl Fn() -> Simulation<D> + Sync,
    warm_up: u64,
) -> impl Fn() -> Simulation<D> + Sync {
    let mut sim = make();
    for _ in 0..warm_up {
        sim.step().expect("the warm-up passes its checks");
    }
    let state = sim.state();
    move || {
        let mut sim = make();
        sim.restore(state.clone()).expect("the state restores");
        sim
    }
}

/// The halo settings of `sim` with a rebuild every 10 steps and a recut every second one.
fn forced_rebuilds<const D: usize>(sim: &Simulation<D>) -> HaloConfig {
    let mut c = halo_config(sim);
    c.rebuild_every = 10;
    c.rebalance_every = 2;
    c
}

/// The single-process state after `steps` steps.
fn single<const D: usize>(make: &dyn Fn() -> Simulation<D>, steps: u64) -> Vec<ParticleState<D>> {
    let mut sim = make();
    for _ in 0..steps {
        sim.step()
            .expect("the single-process run passes its checks");
    }
    owned_state(&sim)
}

/// Asserts every particle of `run` has the bits of `reference`'s.
fn assert_equal<const D: usize>(
    what: &str,
    run: &[ParticleState<D>],
    reference: &[ParticleState<D>],
) {
    assert_eq!(run.len(), reference.len(), "{what}: particle count");
    for (a, b) in run.iter().zip(reference) {
        assert_eq!(a.id, b.id, "{what}: ids");
        let same = a.x == b.x
            && a.u == b.u
            && a.rho.to_bits() == b.rho.to_bits()
            && a.p.to_bits() == b.p.to_bits();
        assert!(
            same,
            "{what}: particle {} differs: {a:?} against {b:?}",
            a.id
        );
    }
}

/// Runs `name` on 1 process and on 2 and 4 ranks: with the halo's own schedule, and with
/// a rebuild every 10 steps and a recut every second rebuild.
fn check_scene<const D: usize>(name: &str, resolution: usize, warm_up: u64, steps: u64) {
    let make = build::<D>(name, resolution, warm_up);
    let reference = single(&make, steps);
    for ranks in [2, 4] {
        let run = run_on_threads(ranks, &make, halo_config, steps).unwrap();
        assert_equal(&format!("{name}, {ranks} ranks"), &run.state, &reference);
        let forced = run_on_threads(ranks, &make, forced_rebuilds, steps).unwrap();
        assert_equal(
            &format!("{name}, {ranks} ranks, forced rebuilds"),
            &forced.state,
            &reference,
        );
        let migrated: u64 = forced.stats.iter().map(|s| s.migrated).sum();
        let rebalances = forced.stats[0].rebalances;
        let rebuilds = forced.stats[0].rebuilds;
        println!(
            "{name}, {ranks} ranks: equal bit for bit after {steps} steps; forced: {rebuilds} rebuilds, {rebalances} recuts, {migrated} particles migrated; own schedule: {} rebuilds",
            run.stats[0].rebuilds
        );
        assert!(rebuilds >= steps / 10, "{name}: {rebuilds} rebuilds");
        assert!(rebalances >= rebuilds / 2, "{name}: {rebalances} recuts");
        assert!(migrated > 0, "{name}, {ranks} ranks: no particle migrated");
    }
}

#[test]
fn the_dam_break_on_two_and_four_ranks_equals_one_process() {
    check_scene::<2>("dam_break", 20, 1000, 200);
}

#[test]
fn the_taylor_green_vortex_on_two_and_four_ranks_equals_one_process() {
    check_scene::<2>("taylor_green", 30, 0, 200);
}

/// Every library scheme with its optional terms on the dam break, on 3 ranks: equal to one
/// process bit for bit (δ-SPH's gradient pass, summation density, EDAC's pressure, an
/// after-step shifting block among them, blind and reading the free surface).
#[test]
fn every_library_scheme_on_three_ranks_equals_one_process() {
    let mut report = Vec::new();
    let mut runs: Vec<(String, sph::scenes::spec::SceneSpec)> = Vec::new();
    for s in sph::schemes::library() {
        let mut spec = sph::scenes::variant::with_scheme(&common::scene("dam_break"), &s);
        spec.discretisation.resolution = 16;
        // The optional terms the dam break leaves off, on: sun2017's after-step shifting
        // (scaled by the fastest speed of all ranks) and monaghan2000's artificial stress.
        for e in s.effects.effects {
            if ["shifting", "artificial_stress", "diffusion"].contains(&e.name) {
                spec.scheme.set_effect(e.name, true);
            }
        }
        // sun2017's surface-aware shift too, which reads the detection made over the ranks.
        if s.effects.index("shifting_surface").is_some() {
            let mut aware = spec.clone();
            aware.scheme.set_effect("shifting", false);
            aware.scheme.set_effect("shifting_surface", true);
            runs.push((format!("{} (shifting_surface)", s.name), aware));
        }
        runs.push((s.name.to_string(), spec));
    }
    for (name, spec) in runs {
        let make = warmed(
            move || spec.build_in::<2>().expect("the scene builds").sim,
            300,
        );
        let reference = single(&make, 100);
        match run_on_threads(3, &make, halo_config, 100) {
            Ok(run) => {
                let differs = run.state.len() != reference.len()
                    || run.state.iter().zip(&reference).any(|(a, b)| a != b);
                report.push(format!(
                    "{name}: {}",
                    if differs { "DIFFERS" } else { "equal" }
                ));
            }
            Err(e) => report.push(format!("{name}: failed: {e} DIFFERS")),
        }
    }
    println!("{}", report.join("\n"));
    assert!(
        !report.iter().any(|r| r.ends_with("DIFFERS")),
        "{report:#?}"
    );
}

/// The 3D dam break on 2 and 4 ranks, rebuilt every 10 steps: equal to one process bit for bit.
#[test]
fn the_3d_dam_break_on_two_and_four_ranks_equals_one_process() {
    let make = build::<3>("dam_break_3d", 8, 1000);
    let reference = single(&make, 100);
    for ranks in [2, 4] {
        let run = run_on_threads(ranks, &make, forced_rebuilds, 100).unwrap();
        assert_equal(
            &format!("dam_break_3d, {ranks} ranks"),
            &run.state,
            &reference,
        );
        let migrated: u64 = run.stats.iter().map(|s| s.migrated).sum();
        let halo: u64 = run.stats.iter().map(|s| s.halo).sum();
        println!("dam_break_3d, {ranks} ranks: equal bit for bit; {migrated} migrated, {halo} halo copies of {} particles", reference.len());
        assert!(
            migrated > 0,
            "dam_break_3d, {ranks} ranks: no particle migrated"
        );
    }
}

/// Walls that move (the rotating ring of `rotating_disc`, the cavity's sliding lid),
/// free-slip walls (Buchner's tank) and shifting whose densities follow the shift
/// (`correct_density`, whose filter reads the halo copies' kernel sums) on 3 ranks, rebuilt
/// every 10 steps: equal to one process bit for bit, and particles migrate.
#[test]
fn moving_and_free_slip_walls_and_corrected_shifting_on_three_ranks_equal_one_process() {
    let cavity = {
        let mut spec = common::scene("lid_driven_cavity");
        spec.discretisation.resolution = 30;
        spec.shifting
            .as_mut()
            .expect("the cavity shifts")
            .correct_density = true;
        spec
    };
    let disc = common::scene("rotating_disc");
    let mut buchner = common::scene("buchner_dam_break");
    buchner.discretisation.resolution = 12;
    for (name, spec, warm_up) in [
        ("rotating_disc", disc, 0),
        ("lid_driven_cavity with correct_density", cavity, 200),
        ("buchner_dam_break (free-slip walls)", buchner, 300),
    ] {
        let make = warmed(
            move || spec.build_in::<2>().expect("the scene builds").sim,
            warm_up,
        );
        let steps = 150;
        let reference = single(&make, steps);
        let run = run_on_threads(3, &make, forced_rebuilds, steps).unwrap();
        assert_equal(&format!("{name}, 3 ranks"), &run.state, &reference);
        let migrated: u64 = run.stats.iter().map(|s| s.migrated).sum();
        println!("{name}, 3 ranks: equal bit for bit after {steps} steps, {migrated} migrated");
        assert!(migrated > 0, "{name}: no particle migrated");
    }
}

/// Each rank's state of the particles it owns (`Simulation::owned_state`), merged
/// (`SimulationState::merge`), is the one-process state to the bit, and it goes on as that
/// state does in one process and on another number of ranks: what a checkpoint over ranks
/// holds and how it resumes.
#[test]
fn the_ranks_states_merge_into_the_one_process_state_which_resumes_on_any_number_of_ranks() {
    use sph_runtime::SimulationState;
    let make = build::<2>("dam_break", 20, 1000);
    let (steps, more) = (100, 100);
    let mut one = make();
    for _ in 0..steps {
        one.step().unwrap();
    }
    let pieces: Vec<SimulationState<2>> = on_threads(3, &make, forced_rebuilds, |mut sim| {
        for _ in 0..steps {
            sim.step().unwrap();
        }
        sim.owned_state()
    })
    .unwrap();
    let owned: Vec<usize> = pieces.iter().map(|p| p.particles.len()).collect();
    assert!(owned.iter().all(|&n| n > 0), "{owned:?}");
    let merged = SimulationState::merge(pieces.clone()).unwrap();
    let whole = one.state();
    assert!(merged.particles == whole.particles, "the particles differ");
    assert!(merged.rates == whole.rates, "the rates differ");
    assert!(
        merged.last_good == whole.last_good,
        "the last good state differs"
    );
    assert_eq!(
        (merged.time.to_bits(), merged.step, merged.last_good_step),
        (whole.time.to_bits(), whole.step, whole.last_good_step)
    );
    // Two pieces with a particle in common are refused, as are pieces of different steps.
    let twice = SimulationState::merge(vec![pieces[0].clone(), pieces[0].clone()]);
    assert!(twice
        .unwrap_err()
        .to_string()
        .contains("in the states of two ranks"));
    let mut later = pieces.clone();
    later[1].step += 1;
    assert!(SimulationState::merge(later)
        .unwrap_err()
        .to_string()
        .contains("rank 1"));
    // Resumed from the merged state: in one process and on 2 ranks, as the run went on.
    for _ in 0..more {
        one.step().unwrap();
    }
    let reference = owned_state(&one);
    let resumed = || {
        let mut sim = make();
        sim.restore(merged.clone()).unwrap();
        sim
    };
    assert_equal(
        "resumed in one process",
        &single(&resumed, more),
        &reference,
    );
    let run = run_on_threads(2, resumed, halo_config, more).unwrap();
    assert_equal("resumed on 2 ranks", &run.state, &reference);
    println!("3 ranks' states merged after {steps} steps: the one-process state; resumed in one process and on 2 ranks, equal after {more} more");
}

/// The energy-growth check over ranks: the total is the ranks' sum, so every rank takes the
/// same decision. A decaying vortex passes on 3 ranks as in one process (bit for bit); with
/// its fastest particle kicked, every rank stops at the step one process stops, with the
/// growth one process finds to round-off, and the rank that owns the kicked particle names
/// it first.
#[test]
fn the_energy_check_over_ranks_stops_where_one_process_stops() {
    use sph_runtime::monitor::{Check, MonitorReport};
    let mut spec = common::scene("taylor_green");
    spec.discretisation.resolution = 30;
    spec.monitor.max_energy_growth = Some(0.01);
    let make = move || spec.build_in::<2>().expect("the scene builds").sim;
    let reference = single(&make, 100);
    let run = run_on_threads(3, &make, halo_config, 100).unwrap();
    assert_equal(
        "taylor_green with the energy check, 3 ranks",
        &run.state,
        &reference,
    );

    // The kick: the fastest particle's velocity times 8 after 5 steps.
    let mut one = make();
    for _ in 0..5 {
        one.step().unwrap();
    }
    let fast = one.limit_inputs().fastest.unwrap();
    let id = one.particles.id[fast];
    one.particles.u[fast] *= 8.0;
    let expected = one.step().expect_err("the kick breaks the energy check");
    assert_eq!(expected.check, Check::EnergyGrowth);
    let reports: Vec<MonitorReport> = on_threads(3, &make, halo_config, |mut sim| {
        for _ in 0..5 {
            sim.step().unwrap();
        }
        let p = &mut sim.particles;
        if let Some(k) = (0..p.len()).find(|&k| p.id[k] == id) {
            p.u[k] *= 8.0;
        }
        *sim.step().expect_err("every rank stops")
    })
    .unwrap();
    for (rank, r) in reports.iter().enumerate() {
        assert_eq!(
            (r.check, r.step),
            (Check::EnergyGrowth, expected.step),
            "rank {rank}: {r}"
        );
        let off = (r.value - expected.value).abs() / expected.value;
        assert!(
            off < 1e-12,
            "rank {rank}: growth {} against {}",
            r.value,
            expected.value
        );
        assert_eq!(r.value.to_bits(), reports[0].value.to_bits(), "rank {rank}");
    }
    let named = reports
        .iter()
        .filter(|r| r.offenders.first().is_some_and(|o| o.id == id))
        .count();
    assert_eq!(
        named, 1,
        "the kicked particle {id} is named first by its owner alone"
    );
    println!(
        "energy check on 3 ranks: stops at step {} with growth {} (one process {}), the owner names particle {id}",
        reports[0].step, reports[0].value, expected.value
    );
}
