//! The size of a scene before it is built: the particle count its bodies will give, estimated
//! from their shapes' areas and perimeters (volumes and surfaces in 3D), against a limit from
//! the machine's memory.
//!
//! A fluid body gives about `A / dx^d` particles (its area or volume `A` over a lattice
//! cell), a wall body about `(P d + 4 d²) / dx²` in 2D, with `P` the shape's perimeter and
//! `d = layers dx` the depth of its layers, and `(S d + 4 d² E + 8 d³) / dx³` in 3D, with
//! `S` the shape's surface and `E` the sum of its bounding box's three sides (both exact for
//! a box's outside layers, a little over for a circle's or a sphere's), or at most its area
//! (volume) for layers inside. Unions and differences count all their
//! parts, so the estimate is never much below the count. A box's outside layers with `open`
//! sides are counted exactly: the lattice cells of the box grown by `d` on each closed side,
//! less the box. A run holds about [`bytes_per_particle`] per particle: 1300 B in 2D
//! (measured by `sph bench dam_break --resolution 160 --threads 1`, 2.5·10⁴ particles with
//! the paper's scheme: 893 B, and 1244 B while a checkpoint is written, which copies the
//! state), 2100 B in 3D (a particle has about 60 pairs, not 20: `sph bench dam_break_3d
//! --resolution 28 --threads 1`, 9.5·10⁴ particles, 1599 B and 2041 B while a checkpoint is
//! written; both with the kernel values the momentum pass keeps, 8 B per stored pair of a
//! fluid row, `sph_runtime::kernel_cache`), and the default limit is the
//! particle count that fills half the machine's memory (`MemTotal` of `/proc/meminfo`; 8 GB
//! where it cannot be read).
//! `run.max_particles` in the scene, or `--max-particles` on the command line, replaces it.

use super::shapes::Shape;
use super::spec::{BodySpec, Role, WallSide};
use super::SceneError;
use sph_runtime::Domain;

/// Memory a run of `dimension` dimensions holds per particle, in bytes (particles, pair
/// list, rates, monitor copy, and the copy a checkpoint makes while it is written).
pub fn bytes_per_particle(dimension: usize) -> f64 {
    if dimension == 3 {
        2100.0
    } else {
        1300.0
    }
}

/// The machine's memory in bytes, if it can be read.
fn machine_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// The default limit in `dimension` dimensions: the particles that fill half of the
/// machine's memory, and the memory it was taken from.
pub fn default_limit(dimension: usize) -> (u64, f64) {
    let memory = machine_memory().unwrap_or(8e9);
    (
        (0.5 * memory / bytes_per_particle(dimension)) as u64,
        memory,
    )
}

/// The particles a body of a scene of `dimension` dimensions will give at spacing `dx` with
/// `layers` wall layers (see the module docs), for a checked shape.
pub fn body_estimate(body: &BodySpec, dx: f64, layers: usize, dimension: usize) -> f64 {
    let cells = |measure: f64| measure / dx.powi(dimension as i32);
    let shape = &body.shape;
    match body.role {
        Role::Fluid => cells(shape.measure()),
        Role::Wall => {
            let depth = layers as f64 * dx;
            if let (WallSide::Outside, Shape::Rectangle { min, max }) = (body.side, shape) {
                return cells(outside_box_layers(body, min, max, depth, dimension));
            }
            let band = shape.boundary_measure() * depth;
            let corners = if dimension == 3 {
                let (lo, hi) = shape.bounds::<3>();
                4.0 * depth * depth * (hi - lo).sum() + 8.0 * depth.powi(3)
            } else {
                4.0 * depth * depth
            };
            match body.side {
                WallSide::Inside => cells(band.min(shape.measure())),
                WallSide::Outside => cells(band + corners),
            }
        }
    }
}

/// The volume (area) of a box's outside layers of depth `depth`: the box grown by `depth`
/// on each side that is not `open`, less the box.
fn outside_box_layers(
    body: &BodySpec,
    min: &[f64],
    max: &[f64],
    depth: f64,
    dimension: usize,
) -> f64 {
    let open: Vec<(usize, bool)> = body.open.iter().filter_map(|s| s.axis(dimension)).collect();
    let grown = |a: usize, upper: bool| {
        if open.contains(&(a, upper)) {
            0.0
        } else {
            depth
        }
    };
    let outer: f64 = (0..dimension)
        .map(|a| max[a] - min[a] + grown(a, false) + grown(a, true))
        .product();
    let inner: f64 = (0..dimension).map(|a| max[a] - min[a]).product();
    outer - inner
}

/// `bytes` in GB, or in MB below one GB (a small scene over a small limit is not "0.0 GB").
/// The particle limit and where it comes from.
fn limit(max_particles: Option<u64>, dimension: usize) -> (u64, String) {
    match max_particles {
        Some(n) => (n, "`run.max_particles`".to_owned()),
        None => {
            let (n, memory) = default_limit(dimension);
            (n, format!("half of this machine's {:.1} GB", memory / 1e9))
        }
    }
}

/// Bytes the neighbour search holds per cell of its grid (a `u32` start per cell, and the
/// copy its counting sort fills).
pub const BYTES_PER_CELL: f64 = 8.0;

/// The cells of the neighbour search's grid over `domain` with cells of edge at least
/// `radius` (as `sph_runtime::neighbours::CellGrid` makes it: `ceil(L/R)` on a closed axis,
/// `floor(L/R)` on a periodic one, at least one), as a float so that a huge box cannot
/// overflow the count.
pub fn grid_cells<const D: usize>(domain: &Domain<D>, radius: f64) -> f64 {
    (0..D)
        .map(|a| {
            let l = (domain.max[a] - domain.min[a]) / radius;
            let n = if domain.periodic[a] {
                l.floor()
            } else {
                l.ceil()
            };
            n.max(1.0)
        })
        .product()
}

/// Refuses a domain whose neighbour-search grid would not fit the memory the particle limit
/// allows (a box far larger than its bodies: every step's search visits each cell).
pub fn check_grid<const D: usize>(
    domain: &Domain<D>,
    radius: f64,
    max_particles: Option<u64>,
) -> Result<(), SceneError> {
    let cells = grid_cells(domain, radius);
    let (limit, why) = limit(max_particles, D);
    let allowed = limit as f64 * bytes_per_particle(D);
    if cells.is_finite() && cells * BYTES_PER_CELL <= allowed {
        return Ok(());
    }
    Err(SceneError::new(
        "geometry.domain",
        format!(
            "the domain needs about {cells:.3e} neighbour-search cells (of edge {radius:.3e}, the \
             kernel's support), {} at {BYTES_PER_CELL} B each, more than the memory of the \
             limit of {limit} particles ({why}); make the domain fit the bodies",
            memory_size(cells * BYTES_PER_CELL)
        ),
    ))
}

fn memory_size(bytes: f64) -> String {
    if bytes >= 1e15 {
        format!("{:.1e} GB", bytes / 1e9)
    } else if bytes >= 1e9 {
        format!("{:.1} GB", bytes / 1e9)
    } else {
        format!("{:.1} MB", bytes / 1e6)
    }
}

/// Lattice points a body's build may scan per particle of the limit: a body is cut out of
/// the lattice points of its bounding box (grown by its wall layers), so a shape whose box
/// is far larger than its particles (the difference of two large shapes, a thin diagonal
/// band) costs its box, not its count.
pub const SCAN_PER_PARTICLE: f64 = 64.0;
/// ... and at least this many (a small limit still builds any shape a few spacings wide).
pub const MIN_SCAN: f64 = 1e7;

/// Refuses a body whose bounding box, grown by `pad` on each side, holds more lattice
/// points at spacing `dx` than its build may scan ([`SCAN_PER_PARTICLE`] times the particle
/// limit, at least [`MIN_SCAN`]), at `key` (the body's shape). Without it a mutated scene
/// could spend hours testing points of a box that holds a few particles.
pub fn check_scan<const D: usize>(
    shape: &Shape,
    key: &str,
    dx: f64,
    pad: f64,
    max_particles: Option<u64>,
) -> Result<(), SceneError> {
    let (lo, hi) = shape.bounds::<D>();
    let points: f64 = lo
        .iter()
        .zip(hi.iter())
        .map(|(l, h)| ((h - l + 2.0 * pad) / dx).max(0.0) + 2.0)
        .product();
    let dimension = D;
    let (limit, why) = limit(max_particles, dimension);
    let allowed = (SCAN_PER_PARTICLE * limit as f64).max(MIN_SCAN);
    if points.is_finite() && points <= allowed {
        return Ok(());
    }
    Err(SceneError::new(
        key,
        format!(
            "the shape's bounding box holds about {points:.3e} lattice points at dx = {dx:e}, \
             more than the {allowed:.3e} a body's build may scan ({SCAN_PER_PARTICLE} per \
             particle of the limit of {limit} particles, {why}); make the shape's box fit \
             the body, or raise the limit with `run.max_particles` or `--max-particles`"
        ),
    ))
}

/// Refuses an estimate above the limit (`max_particles`, or the default), at the key
/// `discretisation.resolution`, naming both.
pub fn check(
    estimate: f64,
    dx: f64,
    max_particles: Option<u64>,
    dimension: usize,
) -> Result<(), SceneError> {
    let (limit, why) = limit(max_particles, dimension);
    let bytes = bytes_per_particle(dimension);
    if estimate <= limit as f64 {
        return Ok(());
    }
    Err(SceneError::new(
        "discretisation.resolution",
        format!(
            "the bodies come to about {estimate:.3e} particles at dx = {dx:e} (about {} at \
             {bytes} B each), above the limit of {limit} particles ({why}); lower \
             the resolution, or raise the limit with `run.max_particles` or `--max-particles`",
            memory_size(estimate * bytes)
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rectangle(min: [f64; 2], max: [f64; 2]) -> Shape {
        Shape::Rectangle {
            min: min.to_vec(),
            max: max.to_vec(),
        }
    }

    /// A band one spacing wide left by the difference of two squares a thousand spacings
    /// wide holds a few thousand particles, but its build would scan its box's million
    /// lattice points: refused at its key under a limit of 6000 particles, as is a grown
    /// wall box; the band alone (its own box) builds.
    #[test]
    fn a_body_whose_box_dwarfs_its_particles_is_refused_before_its_scan() {
        let dx = 0.01;
        let band = Shape::Difference {
            shape: Box::new(rectangle([0.0, 0.0], [100.0, 100.0])),
            minus: vec![rectangle([0.0, 0.01], [100.0, 100.0])],
        };
        let key = "geometry.bodies.0.shape";
        let e = check_scan::<2>(&band, key, dx, 0.0, Some(6000)).unwrap_err();
        assert_eq!(e.key, key);
        assert!(e.message.contains("lattice points"), "{}", e.message);
        let thin = rectangle([0.0, 0.0], [10.0, 0.01]);
        assert!(check_scan::<2>(&thin, key, dx, 0.0, Some(6000)).is_ok());
        let wall = rectangle([0.0, 0.0], [0.5, 0.5]);
        assert!(check_scan::<2>(&wall, key, dx, 0.03, Some(6000)).is_ok());
        assert!(check_scan::<2>(&wall, key, dx, 100.0, Some(6000)).is_err());
    }
}
