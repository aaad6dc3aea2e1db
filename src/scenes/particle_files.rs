//! Bodies read from files: the `[[geometry.particles]]` entries of a bodies scene (see
//! [`ParticleFileSpec`]). The format follows the path's extension (in any case):
//!
//! - **`.csv`**: a header row naming the columns, `#` comments, then one particle per row.
//!   `columns = { x = .., y = .., u = .., v = .., p = .. }` (required; `z` and `w` too in
//!   3D) names the columns: positions from `x`, `y` (and `z`); for fluid also the velocity
//!   from `u`, `v` (`w`) and the pressure from `p` (each 0 where no column is named), the
//!   density following from the pressure by the scheme's equation of state; walls take only
//!   the positions and start at rest with `rho = rho0`, `p = 0`. Every mass is `rho0 dx^d`.
//! - **`.vtu`**: a frame written by this program (`sph_runtime::output::vtu`), so that a run
//!   can start from another run's frame. It names its own arrays, so `columns` is refused.
//!   Taken are the particles whose point-data `kind` is the entry's `role` (0 fluid, 1
//!   wall), in file order, with their position (the points; in a 2D scene every `z` must be
//!   0: a 2D scene reads 2D frames), for fluid their `velocity` (walls start at rest, as CSV walls do: a
//!   wall's velocity comes from the wall model or from a moving wall body), and their
//!   `density` and `mass` as written (a continued run keeps its state; masses are not reset
//!   to `rho0 dx^d`). The `pressure` array is not read: each particle's pressure is
//!   recomputed from its density, `p = c0^2 (rho - rho0)` ([`PaperWcsph::pressure`], the
//!   inverse of the `density(p)` that CSV bodies go through), so that `p` and `rho` agree.
//!   The file's own `pressure` would not do: the runtime applies the equation of state at
//!   the start of a step's rates, so a frame's pressure belongs to the density before its
//!   step's last density update. The scene build keeps these densities as they are (other
//!   bodies' densities follow from their pressures by the scheme's own equation of state),
//!   so a continued run starts from the written state whatever the scheme's equation of
//!   state; the runtime then takes each pressure from its density by that equation.
//!
//! Errors name `{key}.path` (an unreadable file, a missing array, a value that is not a
//! finite number, with its row or particle index, no particle of the wanted kind),
//! `{key}.columns` (missing for a CSV, given for a `.vtu`) or `{key}.columns.FIELD` (a
//! column the CSV lacks, a wall given more than positions, `z` or `w` in a 2D scene).

use super::spec::{ParticleColumns, ParticleFileSpec, Role, SceneSpec};
use super::SceneError;
use crate::reference::PaperWcsph;
use sph_runtime::output::vtu::{read_vtu, KIND_FLUID, KIND_WALL};
use sph_runtime::{Particle, Vector};
use std::path::{Path, PathBuf};
use vtkio::model::{Attribute, DataSet, UnstructuredGridPiece};

/// Whether the particles of `file` bring their own density (a `.vtu` frame), which the
/// scene build keeps instead of deriving it from the pressure.
pub fn keeps_density(file: &ParticleFileSpec) -> bool {
    Path::new(&file.path)
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("vtu"))
}

/// The particles of the entry `file` (at `key`, e.g. `geometry.particles.0`), read from the
/// `.csv` or `.vtu` its path names.
pub fn read<const D: usize>(
    spec: &SceneSpec,
    file: &ParticleFileSpec,
    key: &str,
    params: &PaperWcsph,
    dx: f64,
) -> Result<Vec<Particle<D>>, SceneError> {
    let path = match &spec.base_dir {
        Some(dir) => dir.join(&file.path),
        None => PathBuf::from(&file.path),
    };
    let extension = Path::new(&file.path)
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    match extension.as_deref() {
        Some("csv") => {
            let columns = file.columns.as_ref().ok_or_else(|| {
                SceneError::new(
                    format!("{key}.columns"),
                    "a CSV particle file needs `columns = { x = ..., y = ... }`",
                )
            })?;
            read_csv::<D>(&path, columns, file.role, key, params, dx)
        }
        Some("vtu") => {
            if file.columns.is_some() {
                return Err(SceneError::new(
                    format!("{key}.columns"),
                    "a .vtu names its own arrays (`velocity`, `density`, `mass`, `kind`): leave out `columns`",
                ));
            }
            read_vtu_frame::<D>(&path, file.role, key, params)
        }
        other => Err(SceneError::new(
            format!("{key}.path"),
            match other {
                Some(e) => format!(
                    "`{}` has the extension `.{e}`: a particle file is a `.csv` or a `.vtu`",
                    file.path
                ),
                None => format!(
                    "`{}` has no extension: a particle file is a `.csv` or a `.vtu`",
                    file.path
                ),
            },
        )),
    }
}

/// The particles of a CSV with a header row: positions from its `x`, `y` (`z`) columns, for
/// fluid also `u`, `v` (`w`), `p` (each 0 where no column is named), masses `rho0 dx^d`.
fn read_csv<const D: usize>(
    path: &Path,
    c: &ParticleColumns,
    role: Role,
    key: &str,
    params: &PaperWcsph,
    dx: f64,
) -> Result<Vec<Particle<D>>, SceneError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_path(path)
        .map_err(|e| {
            SceneError::new(
                format!("{key}.path"),
                format!("cannot read {}: {e}", path.display()),
            )
        })?;
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| SceneError::new(format!("{key}.path"), format!("{}: {e}", path.display())))?
        .iter()
        .map(str::to_owned)
        .collect();
    if header.is_empty() {
        return Err(SceneError::new(
            format!("{key}.path"),
            format!(
                "{} is empty: a CSV particle file starts with a header row naming its columns",
                path.display()
            ),
        ));
    }
    let wall = role == Role::Wall;
    // The slots: positions 0..3, velocities 3..6, pressure 6.
    let wanted = [
        ("x", Some(&c.x)),
        ("y", Some(&c.y)),
        ("z", c.z.as_ref()),
        ("u", c.u.as_ref()),
        ("v", c.v.as_ref()),
        ("w", c.w.as_ref()),
        ("p", c.p.as_ref()),
    ];
    if D == 3 && c.z.is_none() {
        return Err(SceneError::new(
            format!("{key}.columns"),
            "a 3D scene's particle file needs a `z` column: `columns = { x = ..., y = ..., z = ... }`",
        ));
    }
    let mut index = [None; 7];
    for (slot, (field, name)) in wanted.iter().enumerate() {
        let Some(name) = name else { continue };
        if D == 2 && (slot == 2 || slot == 5) {
            return Err(SceneError::new(
                format!("{key}.columns.{field}"),
                "the scene is 2D (`dimension = 2`): no z component",
            ));
        }
        if wall && slot >= 3 {
            return Err(SceneError::new(
                format!("{key}.columns.{field}"),
                "a wall's velocity and pressure come from the wall model: only positions",
            ));
        }
        index[slot] = Some(header.iter().position(|h| h == *name).ok_or_else(|| {
            SceneError::new(
                format!("{key}.columns.{field}"),
                format!(
                    "{} has no column `{name}` (its columns: {})",
                    path.display(),
                    header.join(", ")
                ),
            )
        })?);
    }
    let m = params.rho0 * dx.powi(D as i32);
    let mut out = Vec::new();
    for (row, record) in reader.records().enumerate() {
        let record = record.map_err(|e| {
            SceneError::new(format!("{key}.path"), format!("{}: {e}", path.display()))
        })?;
        let mut value = [0.0; 7];
        for (slot, col) in index.iter().enumerate() {
            let Some(col) = col else { continue };
            let text = record.get(*col).unwrap_or("");
            value[slot] = text
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    SceneError::new(
                        format!("{key}.path"),
                        format!(
                            "{}, data row {}: `{text}` in column `{}` is not a finite number",
                            path.display(),
                            row + 1,
                            header[*col]
                        ),
                    )
                })?;
        }
        let p = value[6];
        out.push(Particle {
            x: Vector::<D>::from_fn(|k, _| value[k]),
            u: Vector::<D>::from_fn(|k, _| value[3 + k]),
            rho: if wall { params.rho0 } else { params.density(p) },
            p,
            m,
        });
    }
    if out.is_empty() {
        return Err(SceneError::new(
            format!("{key}.path"),
            format!("{} has no particles", path.display()),
        ));
    }
    Ok(out)
}

/// The arrays of a frame that a body takes, over all its pieces, in file order.
#[derive(Default)]
struct Frame {
    /// Three components per point.
    points: Vec<f64>,
    /// Three components per point (empty when not read).
    velocity: Vec<f64>,
    density: Vec<f64>,
    mass: Vec<f64>,
    kind: Vec<f64>,
}

/// The particles of `role` in a `.vtu` frame (see the module's documentation).
fn read_vtu_frame<const D: usize>(
    path: &Path,
    role: Role,
    key: &str,
    params: &PaperWcsph,
) -> Result<Vec<Particle<D>>, SceneError> {
    let path_key = format!("{key}.path");
    let error = |message: String| SceneError::new(path_key.clone(), message);
    let shown = path.display();
    let vtk = read_vtu(path).map_err(|e| error(e.to_string()))?;
    let source = vtk.file_path.clone();
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        return Err(error(format!(
            "{shown} is not an UnstructuredGrid (the frames this program writes are)"
        )));
    };
    let fluid = role == Role::Fluid;
    let mut frame = Frame::default();
    for piece in pieces {
        let piece = piece
            .into_loaded_piece_data(source.as_deref())
            .map_err(|e| error(format!("cannot read a piece of {shown}: {e}")))?;
        let n = piece.num_points();
        let points: Vec<f64> = piece
            .points
            .clone()
            .cast_into()
            .filter(|p: &Vec<f64>| p.len() == 3 * n)
            .ok_or_else(|| error(format!("{shown}: the points are not 3 numbers each")))?;
        frame.points.extend(points);
        let array = |name: &str, components: usize| {
            point_array(&piece, name, components, path).map_err(error)
        };
        if fluid {
            frame.velocity.extend(array("velocity", 3)?);
        }
        frame.density.extend(array("density", 1)?);
        frame.mass.extend(array("mass", 1)?);
        frame.kind.extend(array("kind", 1)?);
    }
    let flat = [
        ("the points", &frame.points),
        ("`velocity`", &frame.velocity),
    ];
    for (what, values) in flat.into_iter().filter(|_| D == 2) {
        if let Some((i, z)) = values
            .chunks(3)
            .map(|c| c[2])
            .enumerate()
            .find(|&(_, z)| z != 0.0)
        {
            return Err(error(format!(
                "{shown}: particle {i} has z = {z} in {what}: a 2D scene reads 2D frames"
            )));
        }
    }
    let wanted = match role {
        Role::Fluid => KIND_FLUID,
        Role::Wall => KIND_WALL,
    };
    let mut out = Vec::new();
    for (i, &kind) in frame.kind.iter().enumerate() {
        if kind != f64::from(KIND_FLUID) && kind != f64::from(KIND_WALL) {
            return Err(error(format!(
                "{shown}: particle {i} has `kind` = {kind} (0 is fluid, 1 wall)"
            )));
        }
        if kind != f64::from(wanted) {
            continue;
        }
        let finite = |name: &str, v: f64| {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(error(format!(
                    "{shown}: particle {i}'s `{name}` is {v}, not a finite number"
                )))
            }
        };
        let positive = |name: &str, v: f64| {
            finite(name, v).and_then(|v| {
                if v > 0.0 {
                    Ok(v)
                } else {
                    Err(error(format!(
                        "{shown}: particle {i}'s `{name}` is {v}, not a positive number"
                    )))
                }
            })
        };
        let mut x = Vector::<D>::zeros();
        let mut u = Vector::<D>::zeros();
        for k in 0..D {
            x[k] = finite("points", frame.points[3 * i + k])?;
            if fluid {
                u[k] = finite("velocity", frame.velocity[3 * i + k])?;
            }
        }
        let rho = positive("density", frame.density[i])?;
        let m = positive("mass", frame.mass[i])?;
        out.push(Particle {
            x,
            u,
            rho,
            p: params.pressure(rho),
            m,
        });
    }
    if out.is_empty() {
        let what = match role {
            Role::Fluid => "fluid",
            Role::Wall => "wall",
        };
        return Err(error(format!(
            "{shown} has no {what} particles (`kind` = {wanted}; it holds {} particles in all)",
            frame.kind.len()
        )));
    }
    Ok(out)
}

/// The point-data array `name` of `piece` as numbers, `components` per point, or what is
/// wrong with it.
fn point_array(
    piece: &UnstructuredGridPiece,
    name: &str,
    components: usize,
    path: &Path,
) -> Result<Vec<f64>, String> {
    let shown = path.display();
    let arrays = || {
        piece.data.point.iter().filter_map(|a| match a {
            Attribute::DataArray(d) => Some(d),
            Attribute::Field { .. } => None,
        })
    };
    let Some(array) = arrays().find(|d| d.name == name) else {
        let names: Vec<&str> = arrays().map(|d| d.name.as_str()).collect();
        let names = if names.is_empty() {
            "none".to_string()
        } else {
            names.join(", ")
        };
        return Err(format!(
            "{shown} has no point-data array `{name}` (its arrays: {names})"
        ));
    };
    let n = piece.num_points();
    array
        .data
        .clone()
        .cast_into::<f64>()
        .filter(|v| v.len() == components * n)
        .ok_or_else(|| {
            format!(
                "{shown}: the array `{name}` does not hold {components} number(s) for each of its {n} points"
            )
        })
}
