//! A frame of a run over several ranks: each rank writes the particles it owns as one piece
//! (a `.vtu` of [`super::vtu`]), and a `.pvtu` (VTK's PUnstructuredGrid) lists the pieces with
//! the arrays they hold, so ParaView opens the frame as one data set. The `.pvd` of the run
//! then lists the `.pvtu` files by time, as it lists `.vtu` files in one process.
//!
//! The arrays declared are those [`super::vtu`] writes (`velocity`, `density`, `pressure`,
//! `mass` as `Float64`, `kind` as `UInt8`, `id` as `UInt64`) and the extra `Float64` arrays
//! the run adds (`write_vtu_with`), in the same order.

use super::write_atomically;
use std::fmt::Write as _;
use std::io;
use std::path::Path;

/// Writes the `.pvtu` at `path` over the piece files `pieces` (names relative to its folder)
/// that hold the standard arrays and the `Float64` arrays `extra`, atomically.
pub fn write_pvtu(path: &Path, pieces: &[String], extra: &[&str]) -> io::Result<()> {
    write_atomically(path, render(pieces, extra).as_bytes())
}

/// The XML text of a `.pvtu` (see [`write_pvtu`]).
pub fn render(pieces: &[String], extra: &[&str]) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n    <PPointData>\n",
    );
    let mut array = |kind: &str, name: &str, components: usize| {
        let _ = writeln!(
            s,
            "      <PDataArray type=\"{kind}\" Name=\"{name}\" NumberOfComponents=\"{components}\"/>"
        );
    };
    array("Float64", "velocity", 3);
    for name in ["density", "pressure", "mass"] {
        array("Float64", name, 1);
    }
    array("UInt8", "kind", 1);
    array("UInt64", "id", 1);
    for name in extra {
        array("Float64", &super::pvd::escape(name), 1);
    }
    s.push_str("    </PPointData>\n    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n    </PPoints>\n");
    for piece in pieces {
        let _ = writeln!(s, "    <Piece Source=\"{}\"/>", super::pvd::escape(piece));
    }
    s.push_str("  </PUnstructuredGrid>\n</VTKFile>\n");
    s
}

/// The piece files a `.pvtu`'s text lists, in order.
pub fn pieces(text: &str) -> Vec<String> {
    text.split("<Piece Source=\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .map(|s| {
            s.replace("&quot;", "\"")
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&apos;", "'")
                .replace("&amp;", "&")
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pvtu_lists_its_pieces_and_declares_the_extra_arrays() {
        let pieces = vec![
            "frame_00003.rank0000.vtu".to_string(),
            "a&b.vtu".to_string(),
        ];
        let text = render(&pieces, &["lambda"]);
        assert_eq!(super::pieces(&text), pieces);
        assert!(text.contains("Name=\"lambda\""));
        assert!(text.contains("type=\"UInt64\" Name=\"id\""));
    }
}
