//! Unit tests of `sph::scenes::load` (`src/scenes/load.rs`), here so that the library is compiled once.

use sph::scenes::builtin::{builtin, BUILTIN};
use sph::scenes::load::*;
use sph::scenes::spec::SceneSpec;

const SCENE: &str = r#"name = "tiny"

[geometry]
type = "bodies"
reference_length = 1.0
domain = { min = [0.0, 0.0], max = [1.0, 1.0], periodic = [true, true] }

[[geometry.bodies]]
name = "box"
role = "fluid"
shape = { type = "rectangle", min = [0.0, 0.0], max = [1.0, 1.0] }

[discretisation]
resolution = 10
h_over_dx = 1.3
kernel = "gaussian"

[fluid]
rho0 = 1.0
c0 = 10.0

[scheme]
effects = ["viscosity"]
params = { nu = 0.01 }

[run]
end_time = 0.1
output_interval = 0.05
"#;

fn line_of(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .expect("needle in text")
        + 1
}

#[test]
fn the_test_scene_builds() {
    let scene = build_scene(SCENE, "tiny.toml").expect("valid scene");
    assert_eq!(scene.spec.name, "tiny");
}

#[test]
fn every_builtin_scene_parses() {
    for (name, text) in BUILTIN {
        let spec = parse_scene(text, name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(spec.name, name);
    }
    assert!(parse_scene(builtin("dam_break").unwrap(), "dam_break").is_ok());
}

#[test]
fn unknown_key_is_named_with_its_line() {
    let text = SCENE.replace("resolution = 10", "resolutoin = 10");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    let line = line_of(&text, "resolutoin");
    assert_eq!(e.location, Some((line, 1)), "{e}");
    assert_eq!(e.key.as_deref(), Some("discretisation.resolutoin"));
    let shown = e.to_string();
    assert!(shown.starts_with(&format!("x.toml:{line}:1: ")), "{shown}");
    assert!(shown.contains("resolutoin"), "{shown}");
}

#[test]
fn unknown_key_in_the_geometry_is_found_inside_the_table() {
    let text = SCENE.replace("reference_length = 1.0", "reference_lenght = 1.0");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    assert_eq!(
        e.location,
        Some((line_of(&text, "reference_lenght"), 1)),
        "{e}"
    );
    assert_eq!(e.key.as_deref(), Some("geometry.reference_lenght"), "{e}");
}

#[test]
fn negative_c0_names_the_key_and_its_line() {
    let text = SCENE.replace("c0 = 10.0", "c0 = -1");
    let spec = parse_scene(&text, "x.toml").expect("parses");
    let e = build_parsed(&spec, &text, "x.toml")
        .err()
        .expect("c0 < 0 is refused");
    assert_eq!(e.key.as_deref(), Some("fluid.c0"));
    assert_eq!(e.location, Some((line_of(&text, "c0 = -1"), 1)));
    assert_eq!(
        e.to_string(),
        format!(
            "x.toml:{}:1: key `fluid.c0`: must be a positive number, got -1",
            line_of(&text, "c0 = -1")
        )
    );
}

/// The values the spacing and the smoothing length come from are refused with their key and
/// line before a kernel is built from them (a zero, negative or NaN reference length made the
/// kernel's constructor panic).
#[test]
fn a_spacing_that_is_not_a_positive_length_names_its_key() {
    for (from, to, key) in [
        (
            "reference_length = 1.0",
            "reference_length = 0.0",
            "geometry.reference_length",
        ),
        (
            "reference_length = 1.0",
            "reference_length = -1.0",
            "geometry.reference_length",
        ),
        (
            "reference_length = 1.0",
            "reference_length = nan",
            "geometry.reference_length",
        ),
        (
            "resolution = 10",
            "resolution = 0",
            "discretisation.resolution",
        ),
        (
            "h_over_dx = 1.3",
            "h_over_dx = 0.0",
            "discretisation.h_over_dx",
        ),
    ] {
        let text = SCENE.replace(from, to);
        let spec = parse_scene(&text, "x.toml").expect("parses");
        let e = build_parsed(&spec, &text, "x.toml")
            .err()
            .unwrap_or_else(|| panic!("`{to}` is refused"));
        assert_eq!(e.key.as_deref(), Some(key), "{to}: {e}");
        assert_eq!(e.location, Some((line_of(&text, to), 1)), "{to}: {e}");
    }
}

/// A smoothing length whose kernel does not reach the next particle is refused (it ran a
/// whole simulation with no pairs); one beyond the usual range, and a CFL number above 0.5,
/// are warnings with their key and line.
#[test]
fn no_neighbours_is_an_error_and_unusual_values_are_warnings() {
    // The Gaussian of the test scene reaches 3 h: h_over_dx = 0.3 gives 0.9 dx.
    let text = SCENE.replace("h_over_dx = 1.3", "h_over_dx = 0.3");
    let spec = parse_scene(&text, "x.toml").expect("parses");
    let e = build_parsed(&spec, &text, "x.toml")
        .err()
        .expect("no neighbours is refused");
    assert_eq!(e.key.as_deref(), Some("discretisation.h_over_dx"), "{e}");
    assert!(e.to_string().contains("gives no neighbours"), "{e}");
    let text = SCENE.replace("h_over_dx = 1.3", "h_over_dx = 0.34");
    let spec = parse_scene(&text, "x.toml").expect("parses");
    assert!(
        build_parsed(&spec, &text, "x.toml").is_ok(),
        "1.02 dx reaches the next particle"
    );

    let text = SCENE
        .replace("h_over_dx = 1.3", "h_over_dx = 3.5")
        .replace("resolution = 10", "resolution = 40")
        .replace("[run]", "[integrator]\ncfl = 0.8\n\n[run]");
    let spec = parse_scene(&text, "x.toml").expect("parses");
    let scene = build_parsed(&spec, &text, "x.toml").expect("builds");
    let warnings = located_warnings(&scene, &text, "x.toml");
    let keys: Vec<Option<&str>> = warnings.iter().map(|w| w.key.as_deref()).collect();
    assert_eq!(
        keys,
        [Some("discretisation.h_over_dx"), Some("integrator.cfl")],
        "{warnings:?}"
    );
    assert_eq!(warnings[1].location, Some((line_of(&text, "cfl = 0.8"), 1)));
}

#[test]
fn a_key_in_an_inline_table_is_found() {
    let text = SCENE.replace("nu = 0.01", "nu = -0.01");
    let e = build_scene(&text, "x.toml")
        .err()
        .expect("nu < 0 is refused");
    assert_eq!(e.key.as_deref(), Some("scheme.params.nu"));
    let line = line_of(&text, "nu = -0.01");
    let col = text.lines().nth(line - 1).unwrap().find("nu =").unwrap() + 1;
    assert_eq!(e.location, Some((line, col)), "{e}");
}

#[test]
fn a_missing_key_points_at_its_table_and_says_so() {
    let text = SCENE.replace("[run]\n", "[integrator]\ncfl = 0.25\n\n[run]\n");
    let mut spec = parse_scene(&text, "x.toml").expect("parses");
    spec.integrator.force = 0.0;
    let e = build_parsed(&spec, &text, "x.toml")
        .err()
        .expect("force = 0 is refused");
    assert_eq!(e.key.as_deref(), Some("integrator.force"));
    assert_eq!(e.location, Some((line_of(&text, "[integrator]"), 1)), "{e}");
    assert!(e.message.contains("not in the file"), "{e}");
}

#[test]
fn wrong_type_gives_the_line_and_key() {
    let text = SCENE.replace("rho0 = 1.0", "rho0 = \"water\"");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    let line = line_of(&text, "rho0 =");
    assert_eq!(e.location.map(|l| l.0), Some(line), "{e}");
    assert_eq!(e.key.as_deref(), Some("fluid.rho0"), "{e}");
    assert!(e.to_string().starts_with(&format!("x.toml:{line}:")), "{e}");
}

#[test]
fn wrong_type_in_the_geometry_gives_the_line_and_key() {
    let text = SCENE.replace("reference_length = 1.0", "reference_length = \"one\"");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    let line = line_of(&text, "reference_length =");
    assert_eq!(e.location, Some((line, 20)), "{e}");
    assert_eq!(e.key.as_deref(), Some("geometry.reference_length"), "{e}");
}

#[test]
fn a_missing_geometry_key_is_named() {
    let text = SCENE.replace("reference_length = 1.0\n", "");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    assert_eq!(e.key.as_deref(), Some("geometry.reference_length"), "{e}");
    assert_eq!(
        e.location.map(|l| l.0),
        Some(line_of(&text, "[geometry]")),
        "{e}"
    );
    assert!(
        e.message.contains("missing field `reference_length`"),
        "{e}"
    );
}

#[test]
fn a_misspelt_geometry_type_is_found() {
    // The built-in geometries of before are gone: their name is refused at its place.
    let text = SCENE.replace("type = \"bodies\"", "type = \"taylor_green\"");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    assert!(
        e.message.contains("taylor_green") && e.message.contains("bodies"),
        "{e}"
    );
    assert_eq!(e.location, Some((line_of(&text, "taylor_green"), 8)), "{e}");
    assert_eq!(e.key.as_deref(), Some("geometry.type"), "{e}");
}

#[test]
fn syntax_error_gives_the_line() {
    let text = SCENE.replace("c0 = 10.0", "c0 = = 10.0");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    assert_eq!(
        e.location.map(|l| l.0),
        Some(line_of(&text, "c0 = =")),
        "{e}"
    );
    assert!(!e.to_string().contains('\n'), "{e}");
}

#[test]
fn missing_table_is_named() {
    let text = SCENE.replace("[run]\nend_time = 0.1\noutput_interval = 0.05\n", "");
    let e = parse_scene(&text, "x.toml").unwrap_err();
    assert!(e.to_string().contains("run"), "{e}");
}

#[test]
fn an_unknown_effect_lists_the_valid_ones_and_suggests_a_near_miss() {
    let text = SCENE.replace("effects = [\"viscosity\"]", "effects = [\"viscosty\"]");
    let e = build_scene(&text, "x.toml").err().expect("refused");
    assert_eq!(e.key.as_deref(), Some("scheme.effects"));
    assert_eq!(e.location, Some((line_of(&text, "viscosty"), 1)), "{e}");
    assert!(
        e.message
            .contains("unknown effect `viscosty`; did you mean `viscosity`?"),
        "{e}"
    );
    assert!(
        e.message.contains("continuity, diffusion, diffusion_fluid, pressure, viscosity, viscosity_morris, gravity"),
        "{e}"
    );
}

#[test]
fn alternatives_of_one_term_contradict() {
    let text = SCENE.replace(
        "effects = [\"viscosity\"]",
        "effects = [\"viscosity\", \"viscosity_morris\"]",
    );
    let e = build_scene(&text, "x.toml").err().expect("refused");
    assert_eq!(e.key.as_deref(), Some("scheme.effects"));
    assert!(
        e.message
            .contains("`viscosity` and `viscosity_morris` contradict each other"),
        "{e}"
    );
}

#[test]
fn a_missing_parameter_names_it_and_its_effect() {
    let text = SCENE.replace(
        "effects = [\"viscosity\"]",
        "effects = [\"viscosity\", \"diffusion\"]",
    );
    let e = build_scene(&text, "x.toml").err().expect("refused");
    assert_eq!(e.key.as_deref(), Some("scheme.params"));
    assert_eq!(e.location, Some((line_of(&text, "params ="), 1)), "{e}");
    assert!(
        e.message
            .contains("the effect `diffusion` needs the parameter `delta`"),
        "{e}"
    );
    let text = SCENE.replace("effects = [\"viscosity\"]", "effects = [\"gravity\"]");
    let e = build_scene(&text, "x.toml").err().expect("refused");
    assert!(e.message.contains("`gravity` needs a body force"), "{e}");
}

#[test]
fn an_unknown_parameter_is_refused_with_a_suggestion() {
    let text = SCENE.replace("nu = 0.01", "nuu = 0.01");
    let e = build_scene(&text, "x.toml").err().expect("refused");
    assert_eq!(e.key.as_deref(), Some("scheme.params.nuu"));
    assert!(
        e.message.contains("no parameter `nuu`; did you mean `nu`?"),
        "{e}"
    );
}

#[test]
fn a_parameter_of_an_inactive_effect_is_a_warning_at_its_line() {
    let text = SCENE
        .replace("effects = [\"viscosity\"]", "effects = []")
        .replace("c0 = 10.0", "c0 = 10.0\ngravity = [0.0, -1.0]");
    let scene = build_scene(&text, "x.toml").expect("a warning does not stop the scene");
    let w = located_warnings(&scene, &text, "x.toml");
    assert_eq!(w.len(), 2, "{w:?}");
    assert_eq!(w[0].key.as_deref(), Some("scheme.params.nu"));
    assert_eq!(
        w[0].location.map(|l| l.0),
        Some(line_of(&text, "nu = 0.01"))
    );
    assert!(
        w[0].message.contains("`nu` is read only by `viscosity`, `viscosity_morris`, which this scene does not switch on"),
        "{}",
        w[0]
    );
    assert_eq!(w[1].key.as_deref(), Some("fluid.gravity"));
    assert!(w[1].message.contains("switch on `gravity`"), "{}", w[1]);
    // The body force is not applied.
    assert_eq!(scene.sim.config.body_force.g.norm(), 0.0);
}

#[test]
fn line_column_counts_characters() {
    let text = "a\nbé = 1\n";
    assert_eq!(line_column(text, 0), (1, 1));
    assert_eq!(line_column(text, 2), (2, 1));
    assert_eq!(line_column(text, text.find('=').unwrap()), (2, 4));
}

/// A scene far beyond the machine is refused at its resolution, before any lattice is
/// filled, naming the estimate and the limit (`resolution = 100000` aborted on a 160 GB
/// allocation).
#[test]
fn a_scene_too_large_for_the_machine_is_refused_before_it_is_built() {
    let text = builtin("dam_break")
        .unwrap()
        .replace("resolution = 40", "resolution = 100000");
    assert_ne!(
        text,
        builtin("dam_break").unwrap(),
        "the scene's resolution line"
    );
    let spec = parse_scene(&text, "x.toml").expect("parses");
    let started = std::time::Instant::now();
    let e = build_parsed(&spec, &text, "x.toml")
        .err()
        .expect("1e10 particles are refused");
    // Refused from the shapes, not after filling a lattice of 1e10 points.
    assert!(started.elapsed().as_secs_f64() < 1.0);
    assert_eq!(e.key.as_deref(), Some("discretisation.resolution"), "{e}");
    assert_eq!(
        e.location.map(|l| l.0),
        Some(line_of(&text, "resolution = 100000"))
    );
    let message = e.to_string();
    assert!(
        message.contains("about 1.0") && message.contains("e10 particles"),
        "{message}"
    );
    assert!(message.contains("half of this machine's"), "{message}");
}

/// The estimate the limit is checked against is at most 1% below the count the bodies give
/// (a lattice fill of a circle rounds) and
/// at most 1.5 times above it (overlaps, and the open sides of shapes other than boxes, are not subtracted), for
/// every built-in scene made of bodies (read back from the refusal at a limit of one).
#[test]
fn the_size_estimate_is_at_most_one_percent_below_the_particle_count_and_half_again_above() {
    for (name, text) in BUILTIN {
        let mut spec = parse_scene(text, name).expect("parses");
        if !spec.geometry.particles.is_empty() {
            continue; // particles from files are not estimated
        }
        let count = particle_count(&spec, text, name).expect("builds") as f64;
        spec.run.max_particles = Some(1);
        let e = particle_count(&spec, text, name).expect_err("refused at 1");
        let message = e.to_string();
        let estimate: f64 = message
            .split("about ")
            .nth(1)
            .and_then(|s| s.split(' ').next())
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("{name}: {message}"));
        let ratio = estimate / count;
        println!("{name}: estimate {estimate:.4e}, particles {count}, ratio {ratio:.3}");
        assert!((0.99..1.5).contains(&ratio), "{name}: {ratio}");
        spec.run.max_particles = Some(count as u64 * 2);
        assert!(particle_count(&spec, text, name).is_ok(), "{name}");
    }
}

/// The particle count of the scene `spec` builds, in the dimension it states.
fn particle_count(spec: &SceneSpec, text: &str, name: &str) -> Result<usize, SceneFileError> {
    Ok(match spec.dimension {
        3 => build_parsed_in::<3>(spec, text, name)?.sim.particles.len(),
        _ => build_parsed(spec, text, name)?.sim.particles.len(),
    })
}

/// The drawing rustc gives an error: the message, ` --> file:line:column`, the line with the
/// place underlined (the key through its value; a table header; one character inside an
/// expression).
#[test]
fn errors_are_drawn_as_rustc_draws_them_with_the_place_underlined() {
    use sph::scenes::SceneError;
    let text = "name = \"x\"\n\n[fluid]\nc0 = -1\nforce = [\"sin(q)\", \"0\"]\n";
    let value = locate_scene_error(
        text,
        "x.toml",
        &SceneError::new("fluid.c0", "must be positive"),
    );
    assert_eq!(
        value.render_error(),
        "error: key `fluid.c0`: must be positive\n --> x.toml:4:1\n  |\n4 | c0 = -1\n  | ^^^^^^^"
    );
    assert!(value
        .render_warning()
        .starts_with("warning: key `fluid.c0`"));
    // A key that is not in the file points at its table's header.
    let missing = locate_scene_error(text, "x.toml", &SceneError::new("fluid.rho0", "is needed"));
    assert_eq!(missing.location, Some((3, 1)));
    assert!(
        missing.render_error().ends_with("3 | [fluid]\n  | ^^^^^^^"),
        "{}",
        missing.render_error()
    );
    // An expression's error: the character `at_offset` names inside the string.
    let inside = SceneError::new("fluid.force.0", "unknown name `q`").at_offset(4);
    let e = locate_scene_error(text, "x.toml", &inside);
    assert_eq!(e.location, Some((5, 15)));
    assert!(
        e.render_error()
            .ends_with("5 | force = [\"sin(q)\", \"0\"]\n  |               ^"),
        "{}",
        e.render_error()
    );
    // The one-line form, for logs and library users.
    assert_eq!(
        value.to_string(),
        "x.toml:4:1: key `fluid.c0`: must be positive"
    );
}
