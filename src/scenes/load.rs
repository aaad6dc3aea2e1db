//! Reading scene files, with errors that point at a line and column.
//!
//! A scene can be wrong in two ways:
//!
//! - it is not valid TOML, or does not fit the format of [`super::spec`] (a misspelt key, a
//!   string where a number belongs, a missing table). `toml` reports these with a byte span;
//!   it is turned into `line:column` and the dotted key found at that place;
//! - it fits the format but a value is out of range ([`SceneSpec::build`] returns a
//!   [`SceneError`] naming a dotted key such as `fluid.c0`). The key is looked up in the
//!   source with `toml_edit`'s spans; when the key is not in the file (its default was used)
//!   the error points at the nearest table that is, and says so.
//!
//! Either way the error prints like a compiler's:
//!
//! ```text
//! scenes/x.toml:12:1: key `fluid.c0`: must be a positive number, got -1
//! ```

use super::spec::SceneSpec;
use super::{Scene, SceneError};
use std::fmt;
use std::ops::Range;
use std::path::Path;
use toml_edit::{ImDocument, Item, TableLike};

/// A scene file that cannot be read, parsed or built.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFileError {
    /// Where the text came from (a path, or `builtin:NAME`).
    pub origin: String,
    /// 1-based line and column (in characters) of the offending place, when known.
    pub location: Option<(usize, usize)>,
    /// Dotted key the error is about, when known.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
    /// The source line at `location`, for a caret display.
    pub source_line: Option<String>,
}

impl SceneFileError {
    fn new(
        origin: &str,
        text: &str,
        offset: Option<usize>,
        key: Option<String>,
        message: String,
    ) -> Self {
        let location = offset.map(|o| line_column(text, o));
        let source_line = location
            .and_then(|(l, _)| text.lines().nth(l - 1))
            .map(str::to_owned);
        Self {
            origin: origin.to_owned(),
            location,
            key,
            message,
            source_line,
        }
    }

    /// The error followed by the source line and a caret under the column, when known.
    pub fn with_snippet(&self) -> String {
        match (&self.source_line, self.location) {
            (Some(line), Some((l, c))) => {
                let gutter = l.to_string().len();
                format!(
                    "{self}\n{:gutter$} |\n{l} | {line}\n{:gutter$} | {:>c$}",
                    "",
                    "",
                    "^",
                    gutter = gutter,
                    c = c
                )
            }
            _ => self.to_string(),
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

impl std::error::Error for SceneFileError {}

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
    let mut spec = toml::from_str::<SceneSpec>(text).map_err(|e| toml_error(text, origin, &e))?;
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
    spec.build()
        .map_err(|e| locate_scene_error(text, origin, &e))
}

/// The scene's warnings, each pointed at its key in `text` (the scene's source).
pub fn located_warnings(scene: &Scene, text: &str, origin: &str) -> Vec<SceneFileError> {
    scene
        .warnings
        .iter()
        .map(|w| locate_scene_error(text, origin, w))
        .collect()
}

/// Points a [`SceneError`] at its key in `text`.
pub fn locate_scene_error(text: &str, origin: &str, e: &SceneError) -> SceneFileError {
    let Ok(doc) = ImDocument::parse(text) else {
        return SceneFileError::new(origin, text, None, Some(e.key.clone()), e.message.clone());
    };
    let (mut offset, missing) = find_key(&doc, &e.key);
    if let (Some(inside), None) = (e.offset, &missing) {
        // An expression's problem: point into the string (escapes aside, bytes match).
        offset = string_start(&doc, &e.key).map(|s| s + inside).or(offset);
    }
    let message = match missing {
        None => e.message.clone(),
        Some(parent) if parent.is_empty() => {
            format!(
                "{} (the key is not in the file: its default was used)",
                e.message
            )
        }
        Some(parent) => {
            format!(
                "{} (the key is not in the file, nor in `[{parent}]`: its default was used)",
                e.message
            )
        }
    };
    SceneFileError::new(
        origin,
        text,
        Some(offset.unwrap_or(0)),
        Some(e.key.clone()),
        message,
    )
}

fn read(path: &Path, origin: &str) -> Result<String, SceneFileError> {
    std::fs::read_to_string(path).map_err(|e| SceneFileError {
        origin: origin.to_owned(),
        location: None,
        key: None,
        message: format!("cannot read the scene file: {e}"),
        source_line: None,
    })
}

/// A place being walked to: an item, an entry of an array of tables, or an array element.
#[derive(Clone, Copy)]
enum Node<'a> {
    Item(&'a Item),
    Table(&'a toml_edit::Table),
    Value(&'a toml_edit::Value),
}

impl<'a> Node<'a> {
    fn table_like(self) -> Option<&'a dyn TableLike> {
        match self {
            Node::Item(i) => i.as_table_like(),
            Node::Table(t) => Some(t),
            Node::Value(v) => v.as_inline_table().map(|t| t as &dyn TableLike),
        }
    }

    /// The child at `seg` (a key, or an index into an array), and where it starts.
    fn child(self, seg: &str) -> Option<(Option<usize>, Node<'a>)> {
        if let Ok(k) = seg.parse::<usize>() {
            return match self {
                Node::Item(Item::ArrayOfTables(a)) => {
                    let t = a.get(k)?;
                    Some((t.span().map(|s| s.start), Node::Table(t)))
                }
                Node::Item(Item::Value(toml_edit::Value::Array(a)))
                | Node::Value(toml_edit::Value::Array(a)) => {
                    let v = a.get(k)?;
                    Some((v.span().map(|s| s.start), Node::Value(v)))
                }
                _ => None,
            };
        }
        let (key, item) = self.table_like()?.get_key_value(seg)?;
        let at = match item {
            // A `[table]` header is the better place to point at than its first key.
            Item::Table(t) => t.span().or_else(|| key.span()),
            _ => key.span().or_else(|| item.span()),
        };
        Some((at.map(|s| s.start), Node::Item(item)))
    }

    fn value(self) -> Option<&'a toml_edit::Value> {
        match self {
            Node::Item(i) => i.as_value(),
            Node::Value(v) => Some(v),
            Node::Table(_) => None,
        }
    }
}

/// Byte offset of dotted `key` in `doc` (a segment that is a number indexes an array or an
/// array of tables: `geometry.bodies.1.shape`). When the key is absent: the offset of the
/// deepest existing parent (its table header or key; `None` for the root) and that parent's
/// dotted name as the second value.
fn find_key(doc: &ImDocument<&str>, key: &str) -> (Option<usize>, Option<String>) {
    let mut node = Node::Item(doc.as_item());
    let mut found: Option<usize> = None;
    let mut path: Vec<&str> = Vec::new();
    for seg in key.split('.') {
        if seg.parse::<usize>().is_err() && node.table_like().is_none() && !path.is_empty() {
            // A value where the key wants a table: point at the value.
            return (found, None);
        }
        let Some((at, next)) = node.child(seg) else {
            return (found, Some(path.join(".")));
        };
        path.push(seg);
        found = at.or(found);
        node = next;
    }
    (found, None)
}

/// The byte offset where the string value at dotted `key` starts (after its opening quote).
fn string_start(doc: &ImDocument<&str>, key: &str) -> Option<usize> {
    let mut node = Node::Item(doc.as_item());
    for seg in key.split('.') {
        node = node.child(seg)?.1;
    }
    let value = node.value()?;
    value.as_str()?;
    let start = value.span()?.start;
    // `"..."` and `'...'` open with one quote character, `"""` and `'''` with three.
    let rest = &doc.raw()[start..];
    let quote = if rest.starts_with("\"\"\"") || rest.starts_with("'''") {
        3
    } else {
        1
    };
    Some(start + quote)
}

/// A place in the document: a key (or table header) and its value.
struct Entry {
    path: Vec<String>,
    span: Range<usize>,
}

/// Every key, value and table header in the document, with its dotted path.
fn entries(doc: &ImDocument<&str>) -> Vec<Entry> {
    fn walk(table: &dyn TableLike, path: &mut Vec<String>, out: &mut Vec<Entry>) {
        for (name, item) in table.iter() {
            path.push(name.to_owned());
            if let Some(k) = table.key(name).and_then(|k| k.span()) {
                out.push(Entry {
                    path: path.clone(),
                    span: k,
                });
            }
            if let Some(s) = item.span() {
                out.push(Entry {
                    path: path.clone(),
                    span: s,
                });
            }
            match item {
                Item::Table(t) => walk(t, path, out),
                Item::Value(toml_edit::Value::InlineTable(t)) => walk(t, path, out),
                Item::ArrayOfTables(a) => {
                    // Each entry by its index, as the errors of `SceneSpec::build` name it
                    // (`geometry.bodies.1.shape`).
                    for (k, t) in a.iter().enumerate() {
                        path.push(k.to_string());
                        if let Some(s) = t.span() {
                            out.push(Entry {
                                path: path.clone(),
                                span: s,
                            });
                        }
                        walk(t, path, out);
                        path.pop();
                    }
                }
                _ => {}
            }
            path.pop();
        }
    }
    let mut out = Vec::new();
    walk(doc.as_table(), &mut Vec::new(), &mut out);
    out
}

/// The dotted key at byte `offset`: the innermost key, value or table header covering it.
fn key_at(doc: &ImDocument<&str>, offset: usize) -> Option<Vec<String>> {
    entries(doc)
        .into_iter()
        .filter(|e| e.span.start <= offset && offset < e.span.end.max(e.span.start + 1))
        .min_by_key(|e| (e.span.end - e.span.start, std::cmp::Reverse(e.path.len())))
        .map(|e| e.path)
}

/// The table at dotted `path` (a segment that is a number indexes an array of tables).
fn table_at<'a>(doc: &'a ImDocument<&str>, path: &[String]) -> Option<&'a dyn TableLike> {
    let mut node = Node::Item(doc.as_item());
    for seg in path {
        node = node.child(seg)?.1;
    }
    node.table_like()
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

/// Turns a `toml` error (syntax or shape) into a located error naming its key.
fn toml_error(text: &str, origin: &str, e: &toml::de::Error) -> SceneFileError {
    locate_toml_error(text, origin, e)
}

fn locate_toml_error(text: &str, origin: &str, e: &toml::de::Error) -> SceneFileError {
    // `toml`'s message may span several lines ("invalid string\nexpected ..."): keep one.
    let message = e
        .message()
        .trim()
        .lines()
        .map(str::trim)
        .collect::<Vec<_>>()
        .join("; ");
    let message = with_suggestion(message);
    let Some(span) = e.span() else {
        return SceneFileError::new(origin, text, None, None, message);
    };
    let mut offset = span.start;
    let Ok(doc) = ImDocument::parse(text) else {
        // Not TOML at all: the span is the syntax error's place; there is no key to name.
        return SceneFileError::new(origin, text, Some(offset), None, message);
    };
    let mut path = key_at(&doc, offset).unwrap_or_default();
    // Errors raised inside buffered content (the `geometry` table is an internally tagged
    // enum) carry the span of the whole table; find the named field in it.
    let named = quoted_after(&message, "unknown field ")
        .or_else(|| quoted_after(&message, "missing field "));
    if let Some(name) = named {
        if path.last().map(String::as_str) != Some(name) {
            let inner = table_at(&doc, &path).and_then(|t| t.get_key_value(name));
            if let Some((k, _)) = inner {
                offset = k.span().map_or(offset, |s| s.start);
            }
            path.push(name.to_owned());
        }
    }
    let key = (!path.is_empty()).then(|| path.join("."));
    SceneFileError::new(origin, text, Some(offset), key, message)
}
