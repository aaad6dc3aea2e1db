//! Reading a scene's two-component values (`[x, y]` points, vectors, expression pairs) so
//! that an array of another length is an error.
//!
//! `toml` 0.8 fills a `[T; 2]` from the first two elements of an array and drops the rest
//! without a word, so `gravity = [0.0, -9.81, 0.0]` read as `[0.0, -9.81]`. The fields that
//! take such a value name one of these functions in `#[serde(deserialize_with = ...)]`: the
//! array is read whole and refused, at its place in the file, unless it has two elements.
//! (The shapes and measures, read through serde's buffered tagged enums, were already
//! checked by serde itself.)

use serde::de::{Deserialize, Deserializer, Error};

/// What a wrong length is compared with in the message.
const EXPECTED: &str = "an array of 2 values, `[x, y]`";

fn exactly_two<T, E: Error>(values: Vec<T>) -> Result<[T; 2], E> {
    let n = values.len();
    <[T; 2]>::try_from(values).map_err(|_| E::invalid_length(n, &EXPECTED))
}

/// A `[T; 2]` that refuses an array of any other length.
pub fn two<'de, D, T>(d: D) -> Result<[T; 2], D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    exactly_two(Vec::<T>::deserialize(d)?)
}

/// An optional `[T; 2]` (use with `#[serde(default)]`) that refuses an array of any other
/// length.
pub fn optional_two<'de, D, T>(d: D) -> Result<Option<[T; 2]>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    Option::<Vec<T>>::deserialize(d)?
        .map(exactly_two)
        .transpose()
}
