//! Unit tests of `sph::cli::run` (`src/cli/run.rs`), here so that the library is compiled once.

use sph::cli::run::*;

#[test]
fn scene_names_become_safe_file_names() {
    assert_eq!(file_name_safe("dam_break"), "dam_break");
    assert_eq!(file_name_safe("a/b c"), "a_b_c");
    assert_eq!(file_name_safe(""), "scene");
}

#[test]
fn unknown_scene_names_list_the_builtins() {
    let e = scene_source("no_such_scene").unwrap_err();
    assert!(
        matches!(&e, sph::Error::Unknown { known, .. } if known.iter().any(|k| k == "dam_break")),
        "{e:?}"
    );
    assert!(e.to_string().contains("dam_break"), "{e}");
    assert!(scene_source("taylor_green").is_ok());
}
