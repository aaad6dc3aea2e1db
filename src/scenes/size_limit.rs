//! The size of a scene before it is built: the particle count its bodies will give, estimated
//! from their shapes' areas and perimeters, against a limit from the machine's memory.
//!
//! A fluid body gives about `A / dx²` particles (its area `A` over a lattice cell), a wall
//! body about `P d / dx² + 4 d² / dx²` with `P` the shape's perimeter and `d = layers dx`
//! the depth of its layers (exact for a rectangle's outside layers, a little over for a
//! circle's), or at most its area for layers inside. Unions and differences count all their
//! parts, so the estimate is never much below the count. A run holds about
//! [`BYTES_PER_PARTICLE`] per particle (measured by `sph bench dam_break --resolution 160
//! --threads 1`, 2.5·10⁴ particles with the paper's scheme: 877 B, and 1198 B while a
//! checkpoint is written, which copies the state), and the default limit is the particle count that fills
//! half the machine's memory (`MemTotal` of `/proc/meminfo`; 8 GB where it cannot be read).
//! `run.max_particles` in the scene, or `--max-particles` on the command line, replaces it.

use super::spec::{BodySpec, Role, WallSide};
use super::SceneError;

/// Memory a run holds per particle, in bytes (particles, pair list, rates, monitor copy, and
/// the copy a checkpoint makes while it is written).
pub const BYTES_PER_PARTICLE: f64 = 1200.0;

/// The machine's memory in bytes, if it can be read.
fn machine_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// The default limit: the particles that fill half of the machine's memory, and the memory
/// it was taken from.
pub fn default_limit() -> (u64, f64) {
    let memory = machine_memory().unwrap_or(8e9);
    ((0.5 * memory / BYTES_PER_PARTICLE) as u64, memory)
}

/// The particles a body will give at spacing `dx` with `layers` wall layers (see the module
/// docs).
pub fn body_estimate(body: &BodySpec, dx: f64, layers: usize) -> f64 {
    let cells = |area: f64| area / (dx * dx);
    match body.role {
        Role::Fluid => cells(body.shape.area()),
        Role::Wall => {
            let depth = layers as f64 * dx;
            let band = body.shape.perimeter() * depth;
            match body.side {
                WallSide::Inside => cells(band.min(body.shape.area())),
                WallSide::Outside => cells(band + 4.0 * depth * depth),
            }
        }
    }
}

/// `bytes` in GB, or in MB below one GB (a small scene over a small limit is not "0.0 GB").
fn memory_size(bytes: f64) -> String {
    if bytes >= 1e9 {
        format!("{:.1} GB", bytes / 1e9)
    } else {
        format!("{:.1} MB", bytes / 1e6)
    }
}

/// Refuses an estimate above the limit (`max_particles`, or the default), at the key
/// `discretisation.resolution`, naming both.
pub fn check(estimate: f64, dx: f64, max_particles: Option<u64>) -> Result<(), SceneError> {
    let (limit, why) = match max_particles {
        Some(n) => (n, "`run.max_particles`".to_owned()),
        None => {
            let (n, memory) = default_limit();
            (n, format!("half of this machine's {:.1} GB", memory / 1e9))
        }
    };
    if estimate <= limit as f64 {
        return Ok(());
    }
    Err(SceneError::new(
        "discretisation.resolution",
        format!(
            "the bodies come to about {estimate:.3e} particles at dx = {dx:e} (about {} at \
             {BYTES_PER_PARTICLE} B each), above the limit of {limit} particles ({why}); lower \
             the resolution, or raise the limit with `run.max_particles` or `--max-particles`",
            memory_size(estimate * BYTES_PER_PARTICLE)
        ),
    ))
}
