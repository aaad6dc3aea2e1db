//! A scene's vector values (`[x, y]` or `[x, y, z]` points, vectors, expression lists,
//! periodic flags): read so that an array of a length no dimension has is an error at its
//! place in the file, then checked against the scene's `dimension` where they are used.
//!
//! `toml` 0.8 fills a `[T; 2]` from the first two elements of an array and drops the rest
//! without a word, so the fields are read whole, as vectors: [`components`] and
//! [`optional_components`] (named in `#[serde(deserialize_with = ...)]`) refuse any length
//! but 2 or 3 while the file is parsed, and [`vector`], [`array()`] refuse a length other than
//! the scene's dimension `D` when the scene is built, naming the key.

use super::SceneError;
use serde::de::{Deserialize, Deserializer, Error};
use sph_runtime::Vector;

/// What a wrong length is compared with in the message.
const EXPECTED: &str = "an array of 2 values `[x, y]` (a 2D scene) or 3 values `[x, y, z]` (3D)";

fn two_or_three<T, E: Error>(values: Vec<T>) -> Result<Vec<T>, E> {
    match values.len() {
        2 | 3 => Ok(values),
        n => Err(E::invalid_length(n, &EXPECTED)),
    }
}

/// An array of 2 or 3 values; any other length is refused.
pub fn components<'de, De, T>(d: De) -> Result<Vec<T>, De::Error>
where
    De: Deserializer<'de>,
    T: Deserialize<'de>,
{
    two_or_three(Vec::<T>::deserialize(d)?)
}

/// An optional array of 2 or 3 values (use with `#[serde(default)]`).
pub fn optional_components<'de, De, T>(d: De) -> Result<Option<Vec<T>>, De::Error>
where
    De: Deserializer<'de>,
    T: Deserialize<'de>,
{
    Option::<Vec<T>>::deserialize(d)?
        .map(two_or_three)
        .transpose()
}

/// The values of `key` as an array of the scene's `D` components.
pub fn array<const D: usize, T: Clone>(key: &str, values: &[T]) -> Result<[T; D], SceneError> {
    <[T; D]>::try_from(values.to_vec()).map_err(|_| {
        let n = values.len();
        let other = if n == 2 || n == 3 {
            format!(", or make the scene {n}D with `dimension = {n}` at its top")
        } else {
            String::new()
        };
        SceneError::new(
            key,
            format!("has {n} components, but the scene is {D}D: write {D}{other}"),
        )
    })
}

/// The point or vector of `key` in the scene's `D` dimensions.
pub fn vector<const D: usize>(key: &str, values: &[f64]) -> Result<Vector<D>, SceneError> {
    Ok(Vector::<D>::from(array::<D, f64>(key, values)?))
}

/// Names of the axes, `x y z`, for messages and columns.
pub const AXES: [&str; 3] = ["x", "y", "z"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_vector_of_the_other_dimension_is_refused_naming_the_key() {
        let e = vector::<2>("fluid.gravity", &[0.0, 0.0, -9.81]).unwrap_err();
        assert_eq!(e.key, "fluid.gravity");
        assert!(
            e.message.contains("3 components") && e.message.contains("2D"),
            "{e}"
        );
        assert_eq!(
            vector::<3>("g", &[1.0, 2.0, 3.0]).unwrap(),
            Vector::<3>::new(1.0, 2.0, 3.0)
        );
    }
}
