//! A ParaView `.pvd` collection: the frames of a run listed by time.
//!
//! The file is rewritten in full (atomically) after every frame, so an interrupted run still
//! leaves a valid collection of the frames written so far. File names are stored as given,
//! normally relative to the `.pvd` file's folder.

use super::write_atomically;
use std::fmt::Write as _;
use std::io;
use std::path::{Path, PathBuf};

/// A `.pvd` file and its `(time, file)` entries.
#[derive(Clone, Debug)]
pub struct PvdCollection {
    path: PathBuf,
    entries: Vec<(f64, String)>,
}

impl PvdCollection {
    /// An empty collection to be written to `path`; nothing is written until [`Self::push`].
    pub fn new(path: impl Into<PathBuf>) -> Self {
        Self {
            path: path.into(),
            entries: Vec::new(),
        }
    }

    /// A collection to be written to `path` holding `entries` (a resumed run's); nothing is
    /// written until [`Self::write`] or [`Self::push`].
    pub fn with_entries(path: impl Into<PathBuf>, entries: Vec<(f64, String)>) -> Self {
        Self {
            path: path.into(),
            entries,
        }
    }

    /// The `.pvd` file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// `(time, file)` entries so far.
    pub fn entries(&self) -> &[(f64, String)] {
        &self.entries
    }

    /// Adds a frame and rewrites the file.
    pub fn push(&mut self, time: f64, file: impl Into<String>) -> io::Result<()> {
        if !time.is_finite() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("frame time {time} is not finite"),
            ));
        }
        self.entries.push((time, file.into()));
        self.write()
    }

    /// Writes the file as it stands.
    pub fn write(&self) -> io::Result<()> {
        write_atomically(&self.path, render(&self.entries).as_bytes())
    }
}

/// The XML text of a collection.
pub fn render(entries: &[(f64, String)]) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
    );
    for (t, file) in entries {
        // `{:e}` keeps every digit of the time (shortest round-trip form) and strtod reads it.
        let _ = writeln!(
            s,
            "    <DataSet timestep=\"{t:e}\" group=\"\" part=\"0\" file=\"{}\"/>",
            escape(file)
        );
    }
    s.push_str("  </Collection>\n</VTKFile>\n");
    s
}

/// Escapes text for an XML attribute value.
pub(crate) fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `(timestep, file)` of every `DataSet` line.
    fn parse(text: &str) -> Vec<(f64, String)> {
        let attr = |line: &str, name: &str| {
            let start = line.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
            line[start..].split('"').next().unwrap().to_owned()
        };
        text.lines()
            .filter(|l| l.trim_start().starts_with("<DataSet"))
            .map(|l| (attr(l, "timestep").parse().unwrap(), attr(l, "file")))
            .collect()
    }

    #[test]
    fn the_collection_is_rewritten_after_each_frame() {
        let dir = std::env::temp_dir().join(format!("sph-runtime-pvd-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut pvd = PvdCollection::new(dir.join("run.pvd"));
        pvd.push(0.0, "frame_00000.vtu").unwrap();
        let first = std::fs::read_to_string(pvd.path()).unwrap();
        assert_eq!(parse(&first), vec![(0.0, "frame_00000.vtu".to_owned())]);
        assert!(first.trim_end().ends_with("</VTKFile>"));
        pvd.push(0.1 + 0.2, "frame_00001.vtu").unwrap();
        let second = parse(&std::fs::read_to_string(pvd.path()).unwrap());
        assert_eq!(second.len(), 2);
        assert_eq!(
            second[1],
            (0.1 + 0.2, "frame_00001.vtu".to_owned()),
            "times round-trip exactly"
        );
        assert!(pvd.push(f64::NAN, "x.vtu").is_err());
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn file_names_are_escaped() {
        assert!(render(&[(1.0, "a&b\".vtu".into())]).contains("file=\"a&amp;b&quot;.vtu\""));
    }
}
