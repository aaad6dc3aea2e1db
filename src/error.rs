//! The crate's error type, [`Error`]: everything that can go wrong between a command line or a
//! scene file and a finished run, each kind with what a reader needs to fix it (the file, line
//! and key; the argument; the path) and the exit code the `sph` program gives it.
//!
//! A scene file's errors are [`SceneFileError`]s, drawn with their source line
//! ([`SceneFileError::render_error`]); [`Error::render`] draws any error that way, or as one
//! `error: ...` line when it has no place in a file.

use crate::scenes::load::SceneFileError;
use std::path::PathBuf;

/// What went wrong.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A scene file that cannot be read, parsed or built (boxed: it holds its source line).
    #[error(transparent)]
    Scene(Box<SceneFileError>),
    /// A command-line argument (or a study's override) out of range, or in conflict with
    /// another: `--end-time: must be a positive number, got -1`.
    #[error("{argument}: {message}")]
    Argument { argument: String, message: String },
    /// A name not among those known: a kernel, a library scheme, a catalog entry.
    #[error("unknown {what} `{name}`{hint} (known: {})", known.join(", "))]
    Unknown {
        what: &'static str,
        name: String,
        /// `; did you mean `x`?`, or empty.
        hint: String,
        known: Vec<String>,
    },
    /// A file or folder given that is not what it should be: a folder given as a scene, an
    /// output folder that holds another run, a checkpoint that does not fit its scene.
    #[error("{}: {message}", path.display())]
    Input { path: PathBuf, message: String },
    /// A `study.csv` that cannot be read, with its line.
    #[error(transparent)]
    StudyFile(#[from] crate::study::record::ReadError),
    /// A simulation that cannot be set up with these values.
    #[error(transparent)]
    Runtime(#[from] sph_runtime::Error),
    /// A checkpoint that cannot be read (damaged, another version) or written.
    #[cfg(feature = "cli")]
    #[error(transparent)]
    Checkpoint(#[from] crate::cli::checkpoint::CheckpointError),
    /// Reading or writing a file failed.
    #[error("{}: {action}: {source}", path.display())]
    Io {
        path: PathBuf,
        /// What was being done: `cannot remove`, `cannot read the output folder`.
        action: &'static str,
        #[source]
        source: std::io::Error,
    },
    /// A run that failed part-way (output that could not be written), with its causes.
    #[error("{0:#}")]
    Run(#[from] anyhow::Error),
}

impl From<SceneFileError> for Error {
    fn from(e: SceneFileError) -> Self {
        Error::Scene(Box::new(e))
    }
}

impl Error {
    /// An [`Error::Unknown`], with a suggestion when `name` is a likely typo of one of
    /// `known`.
    pub fn unknown<'a>(
        what: &'static str,
        name: &str,
        known: impl IntoIterator<Item = &'a str>,
    ) -> Self {
        let known: Vec<String> = known.into_iter().map(str::to_owned).collect();
        let hint = sph_runtime::effects::suggest(name, known.iter().map(String::as_str))
            .map(|best| format!("; did you mean `{best}`?"))
            .unwrap_or_default();
        Error::Unknown {
            what,
            name: name.to_owned(),
            hint,
            known,
        }
    }

    /// An [`Error::Argument`].
    pub fn argument(argument: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Argument {
            argument: argument.into(),
            message: message.into(),
        }
    }

    /// An [`Error::Input`].
    pub fn input(path: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Error::Input {
            path: path.into(),
            message: message.into(),
        }
    }

    /// An [`Error::Io`].
    pub fn io(path: impl Into<PathBuf>, action: &'static str, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            action,
            source,
        }
    }

    /// The `sph` program's exit code for this error: 2 when the input is wrong (nothing has
    /// been written), 1 when the run failed (reading or writing files).
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Io { .. } | Error::Run(_) => 1,
            _ => 2,
        }
    }

    /// The error as the program prints it: a scene file's error with its source line, any
    /// other as one `error: ...` line.
    pub fn render(&self) -> String {
        match self {
            Error::Scene(e) => e.render_error(),
            other => format!("error: {other}"),
        }
    }
}
