//! Reading scene files, with errors that point at a line and column.
//!
//! A scene can be wrong in two ways:
//!
//! - it is not valid TOML, or does not fit the format of [`super::spec`] (a misspelt key, a
//!   string where a number belongs, a missing table). `toml` reports these with a byte span;
//!   the dotted key at that place is found in the parsed table ([`super::source_map`]);
//! - it fits the format but a value is out of range ([`SceneSpec::build`] returns a
//!   [`SceneError`] naming a dotted key such as `fluid.c0`). The key is looked up in the
//!   parsed table's spans; when the key is not in the file (its default was used) the error
//!   points at the nearest table that is, and says so.
//!
//! The text is parsed once, by `toml`, into a table whose keys and values carry their spans;
//! the scene is deserialised from that table. An error's [`Display`](fmt::Display) is one
//! line, as a compiler prints it:
//!
//! ```text
//! scenes/x.toml:12:1: key `fluid.c0`: must be a positive number, got -1
//! ```
//!
//! and [`SceneFileError::render_error`] draws it with its source line (by
//! `annotate-snippets`, the renderer of rustc's own messages):
//!
//! ```text
//! error: key `fluid.c0`: must be a positive number, got -1
//!   --> scenes/x.toml:12:1
//!    |
//! 12 | c0 = -1
//!    | ^^^^^^^
//! ```

use super::source_map::{Lookup, Place, SourceMap};
use super::spec::SceneSpec;
use super::{Scene, SceneError};
use annotate_snippets::{Level, Renderer, Snippet};
use serde::Deserialize;
use std::fmt;
use std::ops::Range;
use std::path::Path;

/// A scene file that cannot be read, parsed or built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct SceneFileError {
    /// Where the text came from (a path, or `builtin:NAME`).
    pub origin: String,
    /// 1-based line and column (in characters) of the offending place, when known.
    pub location: Option<(usize, usize)>,
    /// Dotted key the error is about, when known.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
    /// The source line at `location` and what to underline in it (boxed, so that a
    /// `Result` carrying this error stays small).
    pub snippet: Option<Box<SourceSnippet>>,
}

/// A line of a scene file and the bytes of it an error is about (the key and its value, a
/// table header, a character inside an expression).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SourceSnippet {
    pub line: String,
    pub underline: Range<usize>,
}

impl SceneFileError {
    fn new(
        origin: &str,
        text: &str,
        place: Option<Place>,
        key: Option<String>,
        message: String,
    ) -> Self {
        let location = place.as_ref().map(|p| line_column(text, p.at));
        let line = location.and_then(|(l, _)| {
            let start = text
                .split_inclusive('\n')
                .take(l - 1)
                .map(str::len)
                .sum::<usize>();
            text.lines().nth(l - 1).map(|line| (start, line))
        });
        let snippet = match (&place, line) {
            (Some(p), Some((start, line))) => {
                // The part of the place on its first line; at least one character.
                let from = p.at.clamp(start, start + line.len()) - start;
                let to = p.span.end.clamp(start, start + line.len()) - start;
                let to = if to > from {
                    to
                } else {
                    line[from..]
                        .chars()
                        .next()
                        .map_or(from, |c| from + c.len_utf8())
                };
                Some(Box::new(SourceSnippet {
                    line: line.to_owned(),
                    underline: from..to,
                }))
            }
            _ => None,
        };
        Self {
            origin: origin.to_owned(),
            location,
            key,
            message,
            snippet,
        }
    }

    /// An error with no place in a text (the file could not be read).
    fn unplaced(origin: &str, message: String) -> Self {
        Self {
            origin: origin.to_owned(),
            location: None,
            key: None,
            message,
            snippet: None,
        }
    }

    /// The error drawn as a compiler draws it: `error: ...`, then ` --> file:line:column`
    /// and the source line with the offending key underlined.
    pub fn render_error(&self) -> String {
        self.render(Level::Error)
    }

    /// As [`Self::render_error`], for a warning.
    pub fn render_warning(&self) -> String {
        self.render(Level::Warning)
    }

    fn render(&self, level: Level) -> String {
        let mut title = String::new();
        if let Some(key) = &self.key {
            title.push_str(&format!("key `{key}`: "));
        }
        title.push_str(&self.message);
        let (Some(snippet), Some((l, _))) = (&self.snippet, self.location) else {
            let title = format!("{}: {title}", self.origin);
            let rendered = Renderer::plain().render(level.title(&title)).to_string();
            return rendered;
        };
        let snippet = Snippet::source(&snippet.line)
            .line_start(l)
            .origin(&self.origin)
            // `^` under the place for a warning too, as rustc draws one (the renderer's
            // warning annotation would draw `-`, its mark for secondary places).
            .annotation(Level::Error.span(snippet.underline.clone()));
        let rendered = Renderer::plain()
            .render(level.title(&title).snippet(snippet))
            .to_string();
        // The renderer closes the snippet with an empty gutter line (`   |`): not needed
        // without notes below it.
        match rendered.rsplit_once('\n') {
            Some((body, last)) if last.trim() == "|" => body.to_owned(),
            _ => rendered,
        }
    }
}

impl fmt::Display for SceneFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.origin)?;
        if let Some((line, col)) = self.location {
            write!(f, ":{line}:{col}")?;
        }
        write!(f, ": ")?;
        if let Some(key) = &self.key {
            write!(f, "key `{key}`: ")?;
        }
        write!(f, "{}", self.message)
    }
}

/// 1-based line and column (in characters) of byte `offset` in `text`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = text[line_start..offset].chars().count() + 1;
    (line, column)
}

/// Parses a scene. `origin` names the text in errors (usually its path).
/// Paths in the scene are relative to the folder of `origin` (unless it is `builtin:NAME`).
pub fn parse_scene(text: &str, origin: &str) -> Result<SceneSpec, SceneFileError> {
    // Not TOML at all: the span is the syntax error's place; there is no key to name.
    let root = toml::de::DeTable::parse(text).map_err(|e| {
        let place = e.span().map(|s| Place {
            at: s.start,
            span: s,
        });
        SceneFileError::new(origin, text, place, None, syntax_message(text, &e))
    })?;
    let map = SourceMap::new(root.clone(), text);
    let mut spec = SceneSpec::deserialize(toml::Deserializer::from(root))
        .map_err(|e| locate_toml_error(&map, text, origin, &e))?;
    if !origin.starts_with("builtin:") {
        spec.base_dir = Path::new(origin).parent().map(Path::to_path_buf);
    }
    Ok(spec)
}

/// Reads and parses a scene file.
pub fn load_scene(path: &Path) -> Result<SceneSpec, SceneFileError> {
    let origin = path.display().to_string();
    parse_scene(&read(path, &origin)?, &origin)
}

/// Parses a scene and builds it ([`SceneSpec::build`]), pointing value errors at their key.
pub fn build_scene(text: &str, origin: &str) -> Result<Scene, SceneFileError> {
    build_parsed(&parse_scene(text, origin)?, text, origin)
}

/// Reads, parses and builds a scene file.
pub fn build_scene_file(path: &Path) -> Result<Scene, SceneFileError> {
    let origin = path.display().to_string();
    build_scene(&read(path, &origin)?, &origin)
}

/// Builds an already parsed `spec` (perhaps changed since, e.g. a new end time), mapping a
/// [`SceneError`] to its place in `text`, the source `spec` was parsed from.
pub fn build_parsed(spec: &SceneSpec, text: &str, origin: &str) -> Result<Scene, SceneFileError> {
    build_parsed_in::<2>(spec, text, origin)
}

/// [`build_parsed`] for a scene of `D` dimensions ([`SceneSpec::build_in`]).
pub fn build_parsed_in<const D: usize>(
    spec: &SceneSpec,
    text: &str,
    origin: &str,
) -> Result<Scene<D>, SceneFileError> {
    spec.build_in::<D>()
        .map_err(|e| locate_scene_error(text, origin, &e))
}

/// The scene's warnings, each pointed at its key in `text` (the scene's source).
pub fn located_warnings<const D: usize>(
    scene: &Scene<D>,
    text: &str,
    origin: &str,
) -> Vec<SceneFileError> {
    scene
        .warnings
        .iter()
        .map(|w| locate_scene_error(text, origin, w))
        .collect()
}

/// Points a [`SceneError`] at its key in `text`.
pub fn locate_scene_error(text: &str, origin: &str, e: &SceneError) -> SceneFileError {
    let Ok(map) = SourceMap::parse(text) else {
        return SceneFileError::new(origin, text, None, Some(e.key.clone()), e.message.clone());
    };
    let (place, message) = match map.find(&e.key) {
        Lookup::Found(place) => {
            // An expression's problem: point into the string (escapes aside, bytes match).
            let inside = e.offset.zip(map.string_start(&e.key)).map(|(i, s)| Place {
                at: s + i,
                span: s + i..s + i + 1,
            });
            (inside.unwrap_or(place), e.message.clone())
        }
        Lookup::NotATable(place) => (place, e.message.clone()),
        Lookup::Missing { parent, at } => {
            let message = if parent.is_empty() {
                format!(
                    "{} (the key is not in the file: its default was used)",
                    e.message
                )
            } else {
                format!(
                    "{} (the key is not in the file, nor in `[{parent}]`: its default was used)",
                    e.message
                )
            };
            let top = Place { at: 0, span: 0..0 };
            (at.unwrap_or(top), message)
        }
    };
    SceneFileError::new(origin, text, Some(place), Some(e.key.clone()), message)
}

fn read(path: &Path, origin: &str) -> Result<String, SceneFileError> {
    std::fs::read_to_string(path)
        .map_err(|e| SceneFileError::unplaced(origin, format!("cannot read the scene file: {e}")))
}

/// The name between the first pair of backticks after `prefix` in `message`.
fn quoted_after<'m>(message: &'m str, prefix: &str) -> Option<&'m str> {
    let rest = message.strip_prefix(prefix)?.strip_prefix('`')?;
    rest.split('`').next()
}

/// serde's "unknown field `x`, expected one of `a`, `b`" (or "unknown variant") with "; did
/// you mean `a`?" added when one of the expected names is a likely typo of `x`.
fn with_suggestion(message: String) -> String {
    let name = quoted_after(&message, "unknown field ")
        .or_else(|| quoted_after(&message, "unknown variant "));
    let Some(name) = name else {
        return message;
    };
    let Some((_, expected)) = message.split_once(", expected") else {
        return message;
    };
    // The names are every other piece between backticks.
    let candidates = expected.split('`').skip(1).step_by(2);
    match sph_runtime::effects::suggest(name, candidates) {
        Some(best) => format!("{message}; did you mean `{best}`?"),
        None => message,
    }
}

/// `toml`'s message on one line ("invalid string\nexpected ..." becomes "invalid string;
/// expected ...").
fn one_line(e: &toml::de::Error) -> String {
    let lines: Vec<&str> = e.message().trim().lines().map(str::trim).collect();
    lines.join("; ")
}

/// `toml`'s syntax error on one line, made more precise where it says little: a duplicate
/// key is named with its table, and "expected nothing" is left out.
fn syntax_message(text: &str, e: &toml::de::Error) -> String {
    let message = one_line(e);
    let span = e.span().unwrap_or_default();
    if message == "duplicate key" {
        let key = text.get(span.clone()).unwrap_or_default().trim();
        // The table is the last `[header]` above the key.
        let header = text[..span.start.min(text.len())]
            .lines()
            .rev()
            .map(str::trim)
            .find(|l| l.starts_with('['))
            .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_owned());
        return match header {
            Some(table) => format!("duplicate key `{key}` in table `{table}`"),
            None => format!("duplicate key `{key}`"),
        };
    }
    message
        .strip_suffix(", expected nothing")
        .map_or(message.clone(), str::to_owned)
}

/// Turns a `toml` error of shape (the text is TOML, but not a scene) into a located error
/// naming its key.
fn locate_toml_error(
    map: &SourceMap,
    text: &str,
    origin: &str,
    e: &toml::de::Error,
) -> SceneFileError {
    let message = with_suggestion(one_line(e));
    let Some(span) = e.span() else {
        return SceneFileError::new(origin, text, None, None, message);
    };
    let mut place = Place {
        at: span.start,
        span: span.clone(),
    };
    let mut path = map.key_at(span.start).unwrap_or_default();
    // Errors raised inside buffered content (the `geometry` table is an internally tagged
    // enum) carry the span of the whole table; find the named field in it.
    let named = quoted_after(&message, "unknown field ")
        .or_else(|| quoted_after(&message, "missing field "));
    if let Some(name) = named {
        if path.last().map(String::as_str) != Some(name) {
            if let Some(p) = map.key_in(&path, name) {
                place = p;
            }
            path.push(name.to_owned());
        }
    }
    let key = (!path.is_empty()).then(|| path.join("."));
    SceneFileError::new(origin, text, Some(place), key, message)
}
