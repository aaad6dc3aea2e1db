//! Where each key of a scene file sits in its text.
//!
//! `toml` parses a scene into a [`DeTable`] whose every key and value is a
//! [`Spanned`] (a byte range of the text). The scene is deserialised from that table, and the
//! same table answers the questions an error needs: where is the dotted key `fluid.c0`
//! (a number segment indexes an array or an array of tables: `geometry.bodies.1.shape`), which
//! key covers byte 412 (a `toml` error gives only a span), where does a string value's text
//! begin (an expression's error points inside it).
//!
//! A place has a point (where `line:column` is taken: the key, or a `[table]` header) and a
//! range to underline (the key through its value, or the header).

use std::ops::Range;
use toml::de::{DeTable, DeValue};
use toml::Spanned;

/// A scene's text and its parsed table, every key and value with its span.
pub struct SourceMap<'t> {
    root: DeTable<'t>,
    text: &'t str,
}

/// Where a key is: the point its `line:column` is taken from, and the range to underline.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Place {
    pub at: usize,
    pub span: Range<usize>,
}

/// A dotted key looked up in the file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Lookup {
    /// The key is in the file.
    Found(Place),
    /// A value stands where the key wants a table (`fluid = 3` for `fluid.c0`): its place.
    NotATable(Place),
    /// The key is not in the file: the deepest enclosing key that is (`""` and `None` for the
    /// file's top level).
    Missing { parent: String, at: Option<Place> },
}

/// A node being walked: the top-level table, or a value.
#[derive(Clone, Copy)]
enum Node<'a, 't> {
    Root(&'a DeTable<'t>),
    Value(&'a DeValue<'t>),
}

impl<'a, 't> Node<'a, 't> {
    fn table(self) -> Option<&'a DeTable<'t>> {
        match self {
            Node::Root(t) => Some(t),
            Node::Value(v) => v.as_table(),
        }
    }
}

impl<'t> SourceMap<'t> {
    /// Parses `text` (the error is `toml`'s, with its span).
    pub fn parse(text: &'t str) -> Result<Self, toml::de::Error> {
        Ok(Self::new(DeTable::parse(text)?, text))
    }

    /// The map of an already parsed table of `text`.
    pub fn new(root: Spanned<DeTable<'t>>, text: &'t str) -> Self {
        Self {
            root: root.into_inner(),
            text,
        }
    }

    /// The place of `key`'s entry: a `[table]` header where the value is one, else the key
    /// through the end of its value.
    fn place(&self, key: &Spanned<std::borrow::Cow<'t, str>>, value: &Spanned<DeValue>) -> Place {
        if value.get_ref().is_table() && self.is_header(value.span()) {
            return Place {
                at: value.span().start,
                span: value.span(),
            };
        }
        let start = key.span().start;
        let end = value.span().end.max(key.span().end);
        Place {
            at: start,
            span: start..end,
        }
    }

    /// Whether `span` is a `[table]` or `[[array]]` header (an inline or dotted table's span is
    /// its value or key).
    fn is_header(&self, span: Range<usize>) -> bool {
        self.text.get(span).is_some_and(|s| s.starts_with('['))
    }

    /// The child of `node` at `seg` (a key, or an index into an array): its place, its
    /// value's span, and the value.
    fn child<'a>(
        &self,
        node: Node<'a, 't>,
        seg: &str,
    ) -> Option<(Place, Range<usize>, Node<'a, 't>)> {
        if let (Ok(k), Node::Value(DeValue::Array(a))) = (seg.parse::<usize>(), node) {
            let v = a.get(k)?;
            let place = Place {
                at: v.span().start,
                span: v.span(),
            };
            return Some((place, v.span(), Node::Value(v.get_ref())));
        }
        let (key, value) = node.table()?.get_key_value(seg)?;
        Some((
            self.place(key, value),
            value.span(),
            Node::Value(value.get_ref()),
        ))
    }

    /// Looks up dotted `key`.
    pub fn find(&self, key: &str) -> Lookup {
        let mut node = Node::Root(&self.root);
        let mut found: Option<Place> = None;
        let mut path: Vec<&str> = Vec::new();
        for seg in key.split('.') {
            let indexes =
                seg.parse::<usize>().is_ok() && matches!(node, Node::Value(v) if v.is_array());
            if !indexes && node.table().is_none() {
                if let Some(place) = found {
                    return Lookup::NotATable(place);
                }
            }
            let Some((place, _, next)) = self.child(node, seg) else {
                return Lookup::Missing {
                    parent: path.join("."),
                    at: found,
                };
            };
            path.push(seg);
            found = Some(place);
            node = next;
        }
        match found {
            Some(place) => Lookup::Found(place),
            None => Lookup::Missing {
                parent: String::new(),
                at: None,
            },
        }
    }

    /// The byte offset where the string value at dotted `key` begins (after its opening
    /// quote), when the value is a string.
    pub fn string_start(&self, key: &str) -> Option<usize> {
        let mut node = Node::Root(&self.root);
        let mut span = None;
        for seg in key.split('.') {
            let (_, value_span, next) = self.child(node, seg)?;
            span = Some(value_span);
            node = next;
        }
        let Node::Value(DeValue::String(_)) = node else {
            return None;
        };
        let start = span?.start;
        // `"..."` and `'...'` open with one quote character, `"""` and `'''` with three.
        let rest = self.text.get(start..)?;
        let quote = if rest.starts_with("\"\"\"") || rest.starts_with("'''") {
            3
        } else {
            1
        };
        Some(start + quote)
    }

    /// The dotted key at byte `offset`: the innermost key, value or header covering it.
    pub fn key_at(&self, offset: usize) -> Option<Vec<String>> {
        let mut best: Option<(Range<usize>, Vec<String>)> = None;
        let mut consider = |span: Range<usize>, path: &[String]| {
            let covers = span.start <= offset && offset < span.end.max(span.start + 1);
            let better = best.as_ref().is_none_or(|(b, p)| {
                (span.len(), std::cmp::Reverse(path.len())) < (b.len(), std::cmp::Reverse(p.len()))
            });
            if covers && better {
                best = Some((span, path.to_vec()));
            }
        };
        walk(&self.root, &mut Vec::new(), &mut consider);
        best.map(|(_, path)| path)
    }

    /// The place of key `name` directly inside the table at dotted `path`.
    pub fn key_in(&self, path: &[String], name: &str) -> Option<Place> {
        let mut node = Node::Root(&self.root);
        for seg in path {
            node = self.child(node, seg)?.2;
        }
        let (key, value) = node.table()?.get_key_value(name)?;
        Some(self.place(key, value))
    }
}

/// Calls `visit` with every key's span and every value's span, each with its dotted path (an
/// array's elements by index, as [`crate::scenes::spec::SceneSpec::build`]'s errors name
/// them).
fn walk(table: &DeTable, path: &mut Vec<String>, visit: &mut impl FnMut(Range<usize>, &[String])) {
    for (key, value) in table.iter() {
        path.push(key.get_ref().to_string());
        visit(key.span(), path);
        visit(value.span(), path);
        walk_value(value.get_ref(), path, visit);
        path.pop();
    }
}

fn walk_value(
    value: &DeValue,
    path: &mut Vec<String>,
    visit: &mut impl FnMut(Range<usize>, &[String]),
) {
    match value {
        DeValue::Table(t) => walk(t, path, visit),
        // An array of tables by its entries' indices; an array of values as one value.
        DeValue::Array(a) if a.iter().all(|v| v.get_ref().is_table()) => {
            for (k, v) in a.iter().enumerate() {
                path.push(k.to_string());
                visit(v.span(), path);
                walk_value(v.get_ref(), path, visit);
                path.pop();
            }
        }
        _ => {}
    }
}
