//! A particle frame as a VTK XML UnstructuredGrid (`.vtu`).
//!
//! Written with `vtkio` (0.6), which produces a clean XML file (`version="1.0"`,
//! `header_type="UInt64"`, inline base64 binary arrays) that ParaView and `vtkio` itself read.
//!
//! Contents, for the owned (fluid and wall) particles in storage order:
//! - points: positions, padded with zeros to three components (`z = 0` in 2D);
//! - cells: one `VTK_VERTEX` cell per particle, so filters that need cells work;
//! - point data: `velocity` (3 components, padded like the points), `density`, `pressure`,
//!   `mass` (all `Float64`), `kind` (`UInt8`: 0 fluid, 1 wall) and `id` (`UInt64`, the
//!   particle's global id);
//! - with [`write_vtu_flagged`], also `flagged` (`UInt8`: 0 for most particles, 1 for those a
//!   monitor report names, 2 for the worst of them), to find them in ParaView with a
//!   threshold filter.

use super::write_atomically;
use crate::particles::{Kind, Particles};
use crate::vector::Vector;
use std::io;
use std::path::Path;
use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataArray, DataSet, ElementType,
    UnstructuredGridPiece, Version, VertexNumbers, Vtk,
};

/// Values of `kind` in the files.
pub const KIND_FLUID: u8 = 0;
/// Values of `kind` in the files.
pub const KIND_WALL: u8 = 1;

fn padded<const D: usize>(v: &[Vector<D>], range: std::ops::Range<usize>) -> Vec<f64> {
    assert!(D <= 3, "VTK points have at most three components");
    let mut out = Vec::with_capacity(range.len() * 3);
    for x in &v[range] {
        for c in 0..3 {
            out.push(if c < D { x[c] } else { 0.0 });
        }
    }
    out
}

fn scalars(name: &str, data: impl Into<vtkio::IOBuffer>) -> Attribute {
    Attribute::DataArray(DataArray {
        name: name.into(),
        elem: ElementType::Scalars {
            num_comp: 1,
            lookup_table: None,
        },
        data: data.into(),
    })
}

/// The owned particles as a `vtkio` model (one inline UnstructuredGrid piece).
pub fn frame_to_vtk<const D: usize>(particles: &Particles<D>) -> Vtk {
    let owned = particles.owned();
    let n = owned.len() as u64;
    let kind: Vec<u8> = owned
        .clone()
        .map(|i| match particles.kind(i) {
            Kind::Fluid => KIND_FLUID,
            Kind::Wall => KIND_WALL,
        })
        .collect();
    let point = vec![
        Attribute::DataArray(DataArray {
            name: "velocity".into(),
            elem: ElementType::Vectors,
            data: padded(&particles.u, owned.clone()).into(),
        }),
        scalars("density", particles.rho[owned.clone()].to_vec()),
        scalars("pressure", particles.p[owned.clone()].to_vec()),
        scalars("mass", particles.m[owned.clone()].to_vec()),
        scalars("kind", kind),
        scalars("id", particles.id[owned.clone()].to_vec()),
    ];
    Vtk {
        version: Version::new_xml(1, 0),
        byte_order: ByteOrder::native(),
        title: String::new(),
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece {
            points: padded(&particles.x, owned).into(),
            cells: Cells {
                cell_verts: VertexNumbers::XML {
                    connectivity: (0..n).collect(),
                    offsets: (1..=n).collect(),
                },
                types: vec![CellType::Vertex; n as usize],
            },
            data: Attributes {
                point,
                cell: Vec::new(),
            },
        }),
    }
}

/// Writes the owned particles to `path` (a `.vtu` file), atomically.
pub fn write_vtu<const D: usize>(path: &Path, particles: &Particles<D>) -> io::Result<()> {
    write_model(path, frame_to_vtk(particles))
}

/// Writes the owned particles with the point-data array `flagged` (one value per owned
/// particle, in storage order; missing values are 0).
pub fn write_vtu_flagged<const D: usize>(
    path: &Path,
    particles: &Particles<D>,
    flagged: &[u8],
) -> io::Result<()> {
    let n = particles.owned().len();
    let mut values = flagged[..flagged.len().min(n)].to_vec();
    values.resize(n, 0);
    write_model(
        path,
        with_arrays(particles, vec![scalars("flagged", values)]),
    )
}

/// Writes the owned particles with extra scalar point-data arrays `(name, values)`, one
/// value per owned particle in storage order (missing values are 0).
pub fn write_vtu_with<const D: usize>(
    path: &Path,
    particles: &Particles<D>,
    extra: &[(&str, Vec<f64>)],
) -> io::Result<()> {
    let n = particles.owned().len();
    let arrays = extra
        .iter()
        .map(|(name, v)| {
            let mut v = v[..v.len().min(n)].to_vec();
            v.resize(n, 0.0);
            scalars(name, v)
        })
        .collect();
    write_model(path, with_arrays(particles, arrays))
}

/// The frame of `particles` with `arrays` added to its point data.
fn with_arrays<const D: usize>(particles: &Particles<D>, arrays: Vec<Attribute>) -> Vtk {
    let mut vtk = frame_to_vtk(particles);
    if let DataSet::UnstructuredGrid { pieces, .. } = &mut vtk.data {
        if let Some(vtkio::model::Piece::Inline(piece)) = pieces.first_mut() {
            piece.data.point.extend(arrays);
        }
    }
    vtk
}

fn write_model(path: &Path, vtk: Vtk) -> io::Result<()> {
    let mut bytes = Vec::new();
    vtk.write_xml(&mut bytes)
        .map_err(|e| io::Error::other(format!("cannot encode {}: {e}", path.display())))?;
    write_atomically(path, &bytes)
}

/// Reads a `.vtu` file back (e.g. to check or post-process a frame).
pub fn read_vtu(path: &Path) -> io::Result<Vtk> {
    Vtk::import(path).map_err(|e| io::Error::other(format!("cannot read {}: {e}", path.display())))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::particles::Particle;
    use crate::vector::Vector2;
    use vtkio::model::Piece;

    fn particle(x: f64, y: f64, rho: f64) -> Particle<2> {
        Particle {
            x: Vector2::new(x, y),
            u: Vector2::new(2.0 * x, -y),
            rho,
            p: rho - 1000.0,
            m: 0.5,
        }
    }

    fn temp_dir(tag: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("sph-runtime-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_frame_reads_back() {
        let fluid = [particle(0.0, 0.0, 1000.0), particle(1.0, 0.5, 1002.5)];
        let walls = [particle(0.0, -1.0, 999.0)];
        let p = Particles::new(&fluid, &walls);
        let dir = temp_dir("vtu");
        let path = dir.join("frame_00000.vtu");
        write_vtu(&path, &p).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.starts_with("<VTKFile type=\"UnstructuredGrid\""),
            "{}",
            &text[..80]
        );

        let vtk = read_vtu(&path).unwrap();
        let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
            panic!("not an unstructured grid")
        };
        let Piece::Inline(piece) = &pieces[0] else {
            panic!("piece not inline")
        };
        assert_eq!(piece.num_points(), 3);
        assert_eq!(piece.cells.types, vec![CellType::Vertex; 3]);
        let points: Vec<f64> = piece.points.clone().cast_into().unwrap();
        assert_eq!(&points[3..6], &[1.0, 0.5, 0.0]);
        let field = |name: &str| {
            piece
                .data
                .point
                .iter()
                .find_map(|a| match a {
                    Attribute::DataArray(d) if d.name == name => Some(d.data.clone()),
                    _ => None,
                })
                .unwrap_or_else(|| panic!("no {name}"))
        };
        assert_eq!(
            field("density").cast_into::<f64>().unwrap(),
            vec![1000.0, 1002.5, 999.0]
        );
        assert_eq!(
            field("velocity").cast_into::<f64>().unwrap()[3..6],
            [2.0, -0.5, 0.0]
        );
        assert_eq!(
            field("kind").cast_into::<u8>().unwrap(),
            vec![KIND_FLUID, KIND_FLUID, KIND_WALL]
        );
        assert_eq!(field("id").cast_into::<u64>().unwrap(), vec![0, 1, 2]);

        let flagged = dir.join("failed.vtu");
        write_vtu_flagged(&flagged, &p, &[0, 2]).unwrap();
        let DataSet::UnstructuredGrid { pieces, .. } = read_vtu(&flagged).unwrap().data else {
            panic!("not an unstructured grid")
        };
        let Piece::Inline(piece) = &pieces[0] else {
            panic!("piece not inline")
        };
        let flags = piece.data.point.iter().find_map(|a| match a {
            Attribute::DataArray(d) if d.name == "flagged" => Some(d.data.clone()),
            _ => None,
        });
        assert_eq!(flags.unwrap().cast_into::<u8>().unwrap(), vec![0, 2, 0]);
        std::fs::remove_dir_all(&dir).ok();
    }
}
