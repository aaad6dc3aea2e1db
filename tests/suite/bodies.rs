//! Scenes built from bodies (`geometry.type = "bodies"`): the shapes fill the lattice as the
//! built-in geometries do, initial fields follow their expressions, probes read the analytic
//! hydrostatic pressure, and bad input is refused with its file, line, column and key.

use crate::common;
use sph::scenes::builtin::builtin;
use sph::scenes::load::build_scene;
use sph_runtime::kernel::SmoothingKernel;
use sph_runtime::Vector2;

/// The built-in scene `name` with `from` replaced by `to` (which must occur).
fn edited(name: &str, from: &str, to: &str) -> String {
    let text = builtin(name).expect("built-in scene");
    assert!(text.contains(from), "`{from}` is not in {name}");
    text.replacen(from, to, 1)
}

/// Sorted positions, rounded to 1e-9 so that equal lattices compare equal.
fn sorted(points: impl Iterator<Item = Vector2>) -> Vec<(i64, i64)> {
    let mut v: Vec<(i64, i64)> = points
        .map(|x| ((x.x * 1e9).round() as i64, (x.y * 1e9).round() as i64))
        .collect();
    v.sort_unstable();
    v
}

#[test]
fn an_outside_wall_with_an_open_top_is_a_tank_with_filled_corners() {
    // The tank (W = 2, H = 1, 1.2 high) at H/dx = 20: the fluid is the lattice inside
    // [0, 2] x [0, 1]; the walls are the three rows of lattice points around [0, 2] x [0, 1.2]
    // below its top (corners included), written out here point by point.
    let scene = common::scene("hydrostatic_probes").build().unwrap();
    let p = &scene.sim.particles;
    let dx = 0.05;
    let at = |i: i64, j: i64| Vector2::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
    let fluid: Vec<Vector2> = (0..40)
        .flat_map(|i| (0..20).map(move |j| at(i, j)))
        .collect();
    let walls: Vec<Vector2> = (-3..43)
        .flat_map(|i| (-3..24).map(move |j| (i, j)))
        .filter(|&(i, j)| !(0..40).contains(&i) || j < 0)
        .map(|(i, j)| at(i, j))
        .collect();
    assert_eq!(walls.len(), 46 * 3 + 2 * 3 * 24);
    assert_eq!(sorted(p.fluid().map(|i| p.x[i])), sorted(fluid.into_iter()));
    assert_eq!(
        sorted(p.walls().map(|i| p.x[i])),
        sorted(walls.into_iter()),
        "the container's layers (corners filled, top open)"
    );
    // The built-in tank is the same tank at H/dx = 40.
    let tank = common::scene("hydrostatic_tank").build().unwrap();
    let q = &tank.sim.particles;
    assert_eq!((q.n_fluid(), q.walls().len()), (3200, 86 * 3 + 2 * 3 * 48));
}

#[test]
fn pressure_probes_read_rho_g_depth_at_t_sqrt_g_over_h_20() {
    let mut scene = common::scene("hydrostatic_probes").build().unwrap();
    let end = scene.spec.run.end_time;
    scene.sim.run_until(end, |_, _| {}).unwrap();
    let names = scene.probes.names();
    let values = scene.probes.values(&scene.sim);
    let (rho0, g, depth) = (1000.0, 9.81, 1.0);
    for spec in scene
        .probes
        .probes
        .iter()
        .map(|p| &p.spec)
        .filter(|s| s.name.starts_with("p_") && s.at.is_some())
    {
        let k = names.iter().position(|n| *n == spec.name).unwrap();
        let y = spec.at.as_ref().unwrap()[1];
        let exact = rho0 * g * (depth - y);
        let error = (values[k] - exact) / exact;
        println!(
            "probe {} at y = {y}: p = {:.1}, rho g (H - y) = {exact:.1}, error {:+.3}%",
            spec.name,
            values[k],
            100.0 * error
        );
        assert!(error.abs() < 0.01, "{}: {:.3}%", spec.name, 100.0 * error);
    }
    // The fluid is at rest: the velocity probe reads well under 1% of sqrt(g H).
    let value = |name: &str| values[names.iter().position(|n| n == name).unwrap()];
    let u = Vector2::new(value("u_centre_u"), value("u_centre_v"));
    assert!(u.norm() < 0.01 * (g * depth).sqrt(), "{u:?}");
    // The elevation gauge finds the surface at H (within a tenth of a spacing), and the line
    // probe is the hydrostatic profile within 1% of rho g H at its points deeper than the
    // kernel's reach (2h) below the surface; nearer, the interpolant sees only the deeper
    // particles and reads high (printed).
    let surface = value("surface");
    println!("elevation gauge: {surface:.4} (H = {depth})");
    assert!((surface - depth).abs() < 0.1 * scene.dx, "{surface}");
    let reach = scene.sim.kernel().support();
    for i in 0..10 {
        let y = 0.05 + 0.1 * i as f64;
        let p = value(&format!("p_profile_{i}"));
        let exact = rho0 * g * (depth - y);
        let error = (p - exact) / (rho0 * g * depth);
        println!(
            "line probe at y = {y:.2}: error {:+.3}% of rho g H",
            100.0 * error
        );
        if depth - y > reach {
            assert!(error.abs() < 0.01, "y = {y}: {p} vs {exact}");
        }
    }
}

/// A disc and an ellipse of fluid with an initial velocity field, no walls.
const DROP: &str = r#"
name = "drop"
[geometry]
type = "bodies"
reference_length = 1.0
constants = { A0 = 2.0 }
[[geometry.bodies]]
name = "disc"
role = "fluid"
shape = { type = "circle", centre = [0.0, 0.0], radius = 1.0 }
velocity = ["-A0*x", "A0*y"]
pressure = "rho0 * A0^2 * (1 - x^2 - y^2) / 2"
[[geometry.bodies]]
name = "ellipse"
role = "fluid"
shape = { type = "ellipse", centre = [4.0, 0.0], semi_axes = [2.0, 0.5] }
[discretisation]
resolution = 40
h_over_dx = 1.3
kernel = "wendland_c2"
[fluid]
rho0 = 1000.0
c0 = 20.0
[scheme]
effects = []
[run]
end_time = 1.0
output_interval = 0.1
"#;

#[test]
fn circles_and_ellipses_fill_their_area_and_fields_follow_their_expressions() {
    let scene = build_scene(DROP, "drop.toml").unwrap_or_else(|e| panic!("{e}"));
    let p = &scene.sim.particles;
    let dx = scene.dx;
    let (mut disc, mut ellipse) = (0usize, 0usize);
    for i in p.fluid() {
        let x = p.x[i];
        if x.x < 2.0 {
            disc += 1;
            assert!(x.norm() < 1.0);
            assert!((p.u[i] - Vector2::new(-2.0 * x.x, 2.0 * x.y)).norm() < 1e-12);
            let expected = 1000.0 * 4.0 * (1.0 - x.norm_squared()) / 2.0;
            assert!((p.p[i] - expected).abs() < 1e-9 * 2000.0);
        } else {
            ellipse += 1;
            assert_eq!(p.u[i], Vector2::zeros());
        }
    }
    // The lattice covers the area to within the boundary's strip: |N dx^2 - A| < perimeter dx.
    let pi = std::f64::consts::PI;
    let disc_area = disc as f64 * dx * dx;
    assert!((disc_area - pi).abs() < 2.0 * pi * dx, "{disc_area}");
    let ellipse_area = ellipse as f64 * dx * dx;
    // Ramanujan's perimeter of the ellipse with a = 2, b = 0.5.
    let ellipse_perimeter = pi * (3.0 * 2.5 - (6.5f64 * 3.5).sqrt());
    assert!(
        (ellipse_area - pi).abs() < ellipse_perimeter * dx,
        "{ellipse_area}"
    );
}

/// The error for `text`, with its rendered `file:line:col: key ...` line.
fn refused(text: &str) -> (sph::scenes::load::SceneFileError, String) {
    match build_scene(text, "case.toml") {
        Ok(_) => panic!("the scene was accepted"),
        Err(e) => {
            let line = e.to_string();
            (e, line)
        }
    }
}

/// The 1-based line and column of the first occurrence of `needle` in `text`.
fn place(text: &str, needle: &str) -> (usize, usize) {
    let at = text.find(needle).unwrap_or_else(|| panic!("no `{needle}`"));
    let line = text[..at].matches('\n').count() + 1;
    let col = at - text[..at].rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, col)
}

#[test]
fn bad_bodies_are_refused_at_their_place() {
    // An unknown shape names the shapes there are.
    let text = DROP.replacen("type = \"ellipse\"", "type = \"oval\"", 1);
    let (_, line) = refused(&text);
    assert!(line.contains("unknown variant `oval`"), "{line}");
    assert!(line.contains("`ellipse`"), "{line}");

    // A polygon of two vertices.
    let text = DROP.replacen(
        "{ type = \"ellipse\", centre = [4.0, 0.0], semi_axes = [2.0, 0.5] }",
        "{ type = \"polygon\", vertices = [[3.0, 0.0], [4.0, 0.0]] }",
        1,
    );
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("geometry.bodies.1.shape"), "{line}");
    assert_eq!(
        e.location,
        Some(place(&text, "shape = { type = \"polygon\""))
    );
    assert!(line.contains("at least three vertices"), "{line}");

    // A polygon whose edges cross.
    let text = DROP.replacen(
        "{ type = \"ellipse\", centre = [4.0, 0.0], semi_axes = [2.0, 0.5] }",
        "{ type = \"polygon\", vertices = [[3.0, 0.0], [4.0, 1.0], [4.0, 0.0], [3.0, 1.0]] }",
        1,
    );
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("geometry.bodies.1.shape"));
    assert!(line.contains("cross"), "{line}");

    // An expression naming an unknown symbol: the column is the symbol's.
    let text = DROP.replacen("\"A0*y\"", "\"A0*y + B1\"", 1);
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("geometry.bodies.0.velocity.1"));
    assert_eq!(e.location, Some(place(&text, "B1\"]")), "{line}");
    assert!(line.contains("unknown name `B1`"), "{line}");

    // An expression that does not parse.
    let text = DROP.replacen("\"-A0*x\"", "\"-A0*(x\"", 1);
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("geometry.bodies.0.velocity.0"));
    assert!(line.contains("is not an expression"), "{line}");
    assert_eq!(e.location.map(|l| l.0), Some(place(&text, "\"-A0*(x\"").0));
}

#[test]
fn bodies_outside_the_domain_swallowed_by_walls_or_probes_outside_are_refused() {
    // A fluid body reaching outside the stated domain.
    let text = edited(
        "hydrostatic_probes",
        "max = [2.0, 1.0] }",
        "max = [2.5, 1.0] }",
    );
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("geometry.bodies.0.shape"), "{line}");
    assert!(line.contains("outside the domain"), "{line}");

    // A fluid body entirely inside a wall body.
    let text = edited(
        "hydrostatic_probes",
        "[[geometry.bodies]]\nname = \"tank\"",
        "[[geometry.bodies]]\nname = \"block\"\nrole = \"wall\"\nlayers = 40\nshape = { type = \"rectangle\", min = [-0.1, -0.1], max = [2.1, 1.1] }\n\n[[geometry.bodies]]\nname = \"tank\"",
    );
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("geometry.bodies.0.shape"), "{line}");
    assert!(
        line.contains("every particle of the fluid body `water`"),
        "{line}"
    );

    // A probe outside the domain.
    let text = edited("hydrostatic_probes", "at = [1.0, 0.25]", "at = [3.0, 0.25]");
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("probes.2.at"), "{line}");
    assert_eq!(e.location, Some(place(&text, "at = [3.0, 0.25]")));
    assert!(line.contains("outside the domain"), "{line}");
}

#[test]
fn a_wall_that_removes_part_of_a_fluid_body_is_reported() {
    let text = edited(
        "hydrostatic_probes",
        "[[geometry.bodies]]\nname = \"tank\"",
        "[[geometry.bodies]]\nname = \"post\"\nrole = \"wall\"\nshape = { type = \"circle\", centre = [1.0, 0.3], radius = 0.1 }\n\n[[geometry.bodies]]\nname = \"tank\"",
    );
    let scene = build_scene(&text, "case.toml").unwrap_or_else(|e| panic!("{e}"));
    let w = scene
        .warnings
        .iter()
        .find(|w| w.key == "geometry.bodies.0.shape")
        .expect("a warning about the fluid body");
    assert!(
        w.message
            .contains("of the 800 particles of the fluid body `water`"),
        "{}",
        w.message
    );
    // The post is solid (its layers reach its centre), and no fluid sits on a wall point.
    let p = &scene.sim.particles;
    let removed: usize = w.message.split(' ').next().unwrap().parse().unwrap();
    assert_eq!(p.n_fluid(), 800 - removed);
    assert!(p
        .fluid()
        .all(|i| (p.x[i] - Vector2::new(1.0, 0.3)).norm() > 0.1));
}

#[test]
fn a_moving_wall_whose_velocity_is_not_finite_at_t0_or_misspelt_is_refused() {
    let text = edited(
        "hydrostatic_probes",
        "side = \"outside\"        # the layers",
        "velocity = [\"sqrt(x - 10)\", \"0\"]\nside = \"outside\"        # the layers",
    );
    let (e, line) = refused(&text);
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.bodies.1.velocity"),
        "{line}"
    );
    assert!(line.contains("not finite"), "{line}");
    let text = edited(
        "hydrostatic_probes",
        "side = \"outside\"        # the layers",
        "velocity = [\"w*t\", \"0\"]\nside = \"outside\"        # the layers",
    );
    let (e, line) = refused(&text);
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.bodies.1.velocity.0"),
        "{line}"
    );
    assert_eq!(e.location, Some(place(&text, "w*t")));
    assert!(line.contains("unknown name `w`"), "{line}");
}

/// A scene of one fluid body read from `points.csv` beside it, and the folder.
fn scene_with_particle_file(tag: &str, csv: &str, columns: &str) -> (std::path::PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("sph-bodies-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("points.csv"), csv).unwrap();
    let text = DROP
        .split("[[geometry.bodies]]")
        .next()
        .unwrap()
        .to_string()
        + &format!(
            "[[geometry.particles]]\nname = \"from file\"\nrole = \"fluid\"\npath = \"points.csv\"\ncolumns = {columns}\n"
        )
        + &DROP[DROP.find("[discretisation]").unwrap()..];
    let path = dir.join("case.toml");
    std::fs::write(&path, &text).unwrap();
    (path, text)
}

#[test]
fn particles_are_read_from_a_csv_beside_the_scene_and_a_missing_column_is_named() {
    let csv = "# written by hand\nx,y,speed_x,pressure\n0.0,0.0,1.5,10\n0.025,0.0,2.5,20\n0.0,0.025,3.5,30\n";
    let columns = "{ x = \"x\", y = \"y\", u = \"speed_x\", p = \"pressure\" }";
    let (path, _) = scene_with_particle_file("csv", csv, columns);
    let scene = sph::scenes::load::build_scene_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let p = &scene.sim.particles;
    assert_eq!(p.n_fluid(), 3);
    let mut read: Vec<(f64, f64, f64)> = p.fluid().map(|i| (p.x[i].x, p.u[i].x, p.p[i])).collect();
    read.sort_by(|a, b| a.1.total_cmp(&b.1));
    // (The pressure goes through the equation of state and back: equal to rounding.)
    let same = |a: (f64, f64, f64), b: (f64, f64, f64)| {
        a.0 == b.0 && a.1 == b.1 && (a.2 - b.2).abs() < 1e-9 * b.2
    };
    assert!(same(read[0], (0.0, 1.5, 10.0)), "{:?}", read[0]);
    assert!(same(read[2], (0.0, 3.5, 30.0)), "{:?}", read[2]);
    assert_eq!(scene.bodies[0].name, "from file");

    // A column the scene names but the file lacks.
    let columns = "{ x = \"x\", y = \"y\", v = \"speed_y\" }";
    let (path, text) = scene_with_particle_file("missing", csv, columns);
    let e = sph::scenes::load::build_scene_file(&path)
        .err()
        .expect("refused");
    let line = e.to_string();
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.particles.0.columns.v"),
        "{line}"
    );
    assert!(
        line.contains("no column `speed_y`") && line.contains("x, y, speed_x, pressure"),
        "{line}"
    );
    assert_eq!(e.location.map(|l| l.0), Some(place(&text, "columns = {").0));
    // A value that is not a number names its row and column.
    let (path, _) = scene_with_particle_file("nan", "x,y\n0.0,zero\n", "{ x = \"x\", y = \"y\" }");
    let line = sph::scenes::load::build_scene_file(&path)
        .err()
        .expect("refused")
        .to_string();
    assert!(line.contains("data row 1: `zero` in column `y`"), "{line}");
}

#[test]
fn a_body_force_expression_with_an_unknown_name_is_refused_at_the_name() {
    let text = edited(
        "central_force_drop",
        "force = [\"-k*x\", \"-k*y\"]",
        "force = [\"-k*x\", \"-q*y\"]",
    );
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("fluid.force.1"), "{line}");
    assert_eq!(e.location, Some(place(&text, "q*y")));
    assert!(line.contains("unknown name `q`"), "{line}");
}

/// An empty folder `sph-bodies-{tag}-PID` in the temporary directory.
fn fresh_dir(tag: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("sph-bodies-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The scene `base` with its `[[geometry.bodies]]` replaced by `entries`.
fn with_entries(base: &str, entries: &str) -> String {
    let start = base.find("[[geometry.bodies]]").expect("a body");
    let end = base.find("[discretisation]").expect("[discretisation]");
    format!("{}{entries}\n{}", &base[..start], &base[end..])
}

/// Writes `text` as `case.toml` into `dir` and builds it.
fn build_in(
    dir: &std::path::Path,
    text: &str,
) -> Result<sph::scenes::Scene, sph::scenes::load::SceneFileError> {
    let path = dir.join("case.toml");
    std::fs::write(&path, text).unwrap();
    sph::scenes::load::build_scene_file(&path)
}

/// One `[[geometry.particles]]` entry reading `path`, with `extra` lines.
fn entry(name: &str, role: &str, path: &str, extra: &str) -> String {
    format!("[[geometry.particles]]\nname = \"{name}\"\nrole = \"{role}\"\npath = \"{path}\"\n{extra}\n")
}

#[test]
fn a_vtu_frame_of_a_run_is_read_back_as_its_fluid_and_walls() {
    // A tank some steps into its run (moving, densities off rho0), written as a frame. Its
    // masses are made unlike rho0 dx^2 (as a run at another resolution has them) and its
    // walls given a velocity, so that a reader resetting either is caught.
    let mut first = common::scene("hydrostatic_probes").build().unwrap();
    for _ in 0..20 {
        first.sim.step().unwrap();
    }
    let mut frame = first.sim.particles.clone();
    for i in frame.owned() {
        frame.m[i] *= 1.0 + 1e-3 * (i % 7) as f64;
    }
    for w in frame.walls() {
        frame.u[w] = Vector2::new(0.5, -0.25);
    }
    let old = &frame;
    assert!(old
        .fluid()
        .any(|i| old.u[i].norm() > 0.0 && old.rho[i] != 1000.0));
    assert!(old.walls().any(|w| old.rho[w] != 1000.0));
    let dir = fresh_dir("vtu-round-trip");
    sph_runtime::output::vtu::write_vtu(&dir.join("frame.vtu"), old).unwrap();

    // A scene whose fluid and wall are the frame's.
    let entries =
        entry("water", "fluid", "frame.vtu", "") + &entry("tank", "wall", "frame.vtu", "");
    let text = with_entries(builtin("hydrostatic_probes").unwrap(), &entries);
    let scene = build_in(&dir, &text).unwrap_or_else(|e| panic!("{e}"));
    let new = &scene.sim.particles;
    assert_eq!(new.n_fluid(), old.n_fluid());
    assert_eq!(new.walls().len(), old.walls().len());
    let counts: Vec<(&str, usize)> = scene
        .bodies
        .iter()
        .map(|b| (b.name.as_str(), b.particles))
        .collect();
    assert_eq!(
        counts,
        [("water", old.n_fluid()), ("tank", old.walls().len())]
    );
    // Positions, velocities and masses as written, in the frame's order; walls at rest (a
    // wall's velocity comes from the wall model or a moving body, not from the file).
    for (a, b) in new.owned().zip(old.owned()) {
        assert_eq!((new.x[a], new.m[a]), (old.x[b], old.m[b]), "particle {b}");
    }
    for (a, b) in new.fluid().zip(old.fluid()) {
        assert_eq!(new.u[a], old.u[b], "particle {b}");
    }
    assert!(new.walls().all(|w| new.u[w] == Vector2::zeros()));
    // The scene build keeps each fluid density as written, for the linear equation of state
    // and for Tait's (crespo2015), whose inverse of the linear pressure would not give it
    // back. (Adami's walls recompute their density from the fluid's: compared below, as
    // read.)
    for (a, b) in new.fluid().zip(old.fluid()) {
        assert_eq!(new.rho[a], old.rho[b], "particle {b}");
    }
    let tait = text.replace("[scheme]\n", "[scheme]\nname = \"crespo2015\"\n");
    assert_ne!(tait, text);
    let tait = build_in(&dir, &tait).unwrap_or_else(|e| panic!("{e}"));
    let q = &tait.sim.particles;
    for (a, b) in q.fluid().zip(old.fluid()) {
        assert_eq!(q.rho[a], old.rho[b], "particle {b} (Tait)");
    }

    // The reader itself gives the written densities exactly, for walls too, and pressures
    // that agree with them.
    let g = &scene.spec.geometry;
    let params = sph::reference::PaperWcsph {
        kernel: *scene.sim.kernel(),
        rho0: scene.spec.fluid.rho0,
        c0: scene.spec.fluid.c0,
        diffusion: sph::reference::Diffusion::None,
        diffusion_with_walls: true,
        viscosity: sph::reference::Viscosity::None,
    };
    for (k, range) in [(0, old.fluid()), (1, old.walls())] {
        let key = format!("geometry.particles.{k}");
        let read = sph::scenes::particle_files::read(
            &scene.spec,
            &g.particles[k],
            &key,
            &params,
            scene.dx,
        )
        .unwrap();
        assert_eq!(read.len(), range.len());
        for (p, i) in read.iter().zip(range) {
            assert_eq!(
                (p.x, p.rho, p.m),
                (old.x[i], old.rho[i], old.m[i]),
                "particle {i}"
            );
            assert_eq!(p.p, params.pressure(p.rho), "particle {i}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A 3D run's frame, written as `sph run` writes frames, is a 3D scene's fluid and walls
/// again, every coordinate (z included) and velocity as written.
#[test]
fn a_3d_frame_is_read_back_as_a_3d_scenes_fluid_and_walls() {
    let text = builtin("dam_break_3d")
        .unwrap()
        .replace("resolution = 20", "resolution = 6");
    let mut first = sph::scenes::load::build_parsed_in::<3>(
        &sph::scenes::load::parse_scene(&text, "dam_break_3d").unwrap(),
        &text,
        "dam_break_3d",
    )
    .unwrap();
    for _ in 0..5 {
        first.sim.step().unwrap();
    }
    let old = &first.sim.particles;
    assert!(old.fluid().any(|i| old.u[i][2] != 0.0 && old.x[i][2] > 0.0));
    let dir = fresh_dir("vtu-3d");
    sph_runtime::output::vtu::write_vtu(&dir.join("frame.vtu"), old).unwrap();

    let entries =
        entry("column", "fluid", "frame.vtu", "") + &entry("tank", "wall", "frame.vtu", "");
    let case = with_entries(&text, &entries);
    let path = dir.join("case.toml");
    std::fs::write(&path, &case).unwrap();
    let spec = sph::scenes::load::load_scene(&path).unwrap();
    let scene = sph::scenes::load::build_parsed_in::<3>(&spec, &case, "case.toml")
        .unwrap_or_else(|e| panic!("{e}"));
    let new = &scene.sim.particles;
    assert_eq!(
        (new.n_fluid(), new.walls().len()),
        (old.n_fluid(), old.walls().len())
    );
    for (a, b) in new.owned().zip(old.owned()) {
        assert_eq!((new.x[a], new.m[a]), (old.x[b], old.m[b]), "particle {b}");
    }
    for (a, b) in new.fluid().zip(old.fluid()) {
        assert_eq!(
            (new.u[a], new.rho[a]),
            (old.u[b], old.rho[b]),
            "particle {b}"
        );
    }
    // The same frame is not a 2D scene's: its particles have a z.
    let flat = with_entries(builtin("dam_break").unwrap(), &entries);
    let e = build_in(&dir, &flat)
        .err()
        .expect("a 3D frame in a 2D scene is refused");
    assert_eq!(e.key.as_deref(), Some("geometry.particles.0.path"), "{e}");
}

#[test]
fn bad_particle_file_entries_are_refused_at_their_key() {
    let dir = fresh_dir("vtu-refused");
    let drop = build_scene(DROP, "drop.toml").unwrap_or_else(|e| panic!("{e}"));
    let frame = dir.join("frame.vtu");
    sph_runtime::output::vtu::write_vtu(&frame, &drop.sim.particles).unwrap();
    std::fs::write(dir.join("points.csv"), "x,y\n0.0,0.0\n").unwrap();
    let refused_in = |entries: &str| {
        let text = with_entries(DROP, entries);
        let e = build_in(&dir, &text).err().expect("refused");
        let line = e.to_string();
        (e, line, text)
    };

    // `columns` for a .vtu.
    let (e, line, text) = refused_in(&entry(
        "frame",
        "fluid",
        "frame.vtu",
        "columns = { x = \"x\", y = \"y\" }",
    ));
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.particles.0.columns"),
        "{line}"
    );
    assert!(line.contains("a .vtu names its own arrays"), "{line}");
    assert_eq!(e.location.map(|l| l.0), Some(place(&text, "columns = {").0));

    // An extension that is neither.
    let (e, line, text) = refused_in(&entry("frame", "fluid", "frame.vtk", ""));
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.particles.0.path"),
        "{line}"
    );
    assert!(
        line.contains("`.vtk`") && line.contains("`.csv` or a `.vtu`"),
        "{line}"
    );
    assert_eq!(e.location.map(|l| l.0), Some(place(&text, "path = ").0));

    // A CSV without `columns`.
    let (e, line, _) = refused_in(&entry("points", "fluid", "points.csv", ""));
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.particles.0.columns"),
        "{line}"
    );
    assert!(
        line.contains("a CSV particle file needs `columns = { x = ..., y = ... }`"),
        "{line}"
    );

    // A frame without walls read as a wall.
    let (e, line, _) = refused_in(
        &(entry("frame", "fluid", "frame.vtu", "") + &entry("walls", "wall", "frame.vtu", "")),
    );
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.particles.1.path"),
        "{line}"
    );
    assert!(line.contains("has no wall particles"), "{line}");

    // A frame without `density`: the array and the file are named.
    let mut vtk = sph_runtime::output::vtu::frame_to_vtk(&drop.sim.particles);
    let vtkio::model::DataSet::UnstructuredGrid { pieces, .. } = &mut vtk.data else {
        panic!("not an unstructured grid")
    };
    let vtkio::model::Piece::Inline(piece) = &mut pieces[0] else {
        panic!("piece not inline")
    };
    piece.data.point.retain(|a| a.name() != "density");
    let mut bytes = Vec::new();
    vtk.write_xml(&mut bytes).unwrap();
    std::fs::write(dir.join("no_density.vtu"), bytes).unwrap();
    let (e, line, _) = refused_in(&entry("frame", "fluid", "no_density.vtu", ""));
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.particles.0.path"),
        "{line}"
    );
    assert!(
        line.contains("no_density.vtu has no point-data array `density`"),
        "{line}"
    );

    // A density that is not finite: the particle and the array are named.
    let mut particles = drop.sim.particles.clone();
    particles.rho[7] = f64::NAN;
    sph_runtime::output::vtu::write_vtu(&dir.join("nan.vtu"), &particles).unwrap();
    let (e, line, _) = refused_in(&entry("frame", "fluid", "nan.vtu", ""));
    assert_eq!(
        e.key.as_deref(),
        Some("geometry.particles.0.path"),
        "{line}"
    );
    assert!(
        line.contains("particle 7's `density` is NaN, not a finite number"),
        "{line}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_force_potential_that_is_not_the_forces_is_refused_at_its_key() {
    // phi = k (x^2 + 2 y^2) / 2 has -grad phi = (-k x, -2 k y), not the scene's (-k x, -k y).
    let text = edited(
        "central_force_drop",
        "force_potential = \"k * (x^2 + y^2) / 2\"",
        "force_potential = \"k * (x^2 + 2*y^2) / 2\"",
    );
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("fluid.force_potential"), "{line}");
    assert!(
        line.contains("is not the potential of `fluid.force`"),
        "{line}"
    );
    // An unknown name in it is refused at the name; a potential without a force, at the key.
    let text = edited(
        "central_force_drop",
        "force_potential = \"k * (x^2 + y^2) / 2\"",
        "force_potential = \"k * (x^2 + z^2) / 2\"",
    );
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("fluid.force_potential"), "{line}");
    assert_eq!(e.location, Some(place(&text, "z^2")));
    let text = edited("central_force_drop", "force = [\"-k*x\", \"-k*y\"]\n", "");
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("fluid.force_potential"), "{line}");
    assert!(line.contains("without a `fluid.force`"), "{line}");
}

/// The hydrostatic tank with its walls as three bodies: the fluid's pressure on the floor is
/// its weight `rho g H W` (downwards) and on each side `rho g H^2 / 2` (outwards), per unit
/// depth, once it has settled (t sqrt(g/H) = 10).
#[test]
fn wall_force_probes_weigh_the_tank_and_its_side_thrust() {
    let tank = "[[geometry.bodies]]\nname = \"tank\"\nrole = \"wall\"\nside = \"outside\"        # the layers surround the rectangle: it is the tank's inside\nopen = [\"top\"]\nshape = { type = \"rectangle\", min = [0.0, 0.0], max = [2.0, 1.2] }\n";
    let split = "[[geometry.bodies]]\nname = \"floor\"\nrole = \"wall\"\nshape = { type = \"rectangle\", min = [-0.15, -0.15], max = [2.15, 0.0] }\n\n[[geometry.bodies]]\nname = \"left\"\nrole = \"wall\"\nshape = { type = \"rectangle\", min = [-0.15, 0.0], max = [0.0, 1.2] }\n\n[[geometry.bodies]]\nname = \"right\"\nrole = \"wall\"\nshape = { type = \"rectangle\", min = [2.0, 0.0], max = [2.15, 1.2] }\n";
    let mut text = edited("hydrostatic_probes", tank, split);
    for body in ["floor", "left", "right"] {
        text += &format!(
            "\n[[probes]]\nname = \"on_{body}\"\nquantity = \"force\"\nbody = \"{body}\"\n"
        );
    }
    let mut scene = build_scene(&text, "split.toml").unwrap_or_else(|e| panic!("{e}"));
    let names = scene.probes.names();
    assert_eq!(
        names[names.len() - 6..],
        [
            "on_floor_x",
            "on_floor_y",
            "on_left_x",
            "on_left_y",
            "on_right_x",
            "on_right_y"
        ]
    );
    let end = 10.0 * (1.0f64 / 9.81).sqrt();
    scene.sim.run_to(end).unwrap();
    let v = scene.probes.values(&scene.sim);
    let f = &v[v.len() - 6..];
    let (rho, g, h, w) = (1000.0, 9.81, 1.0, 2.0);
    let (weight, thrust) = (rho * g * h * w, rho * g * h * h / 2.0);
    println!(
        "wall forces at t sqrt(g/H) = 10, H/dx = 20: floor ({:.1}, {:.1}) vs (0, -{weight}); left ({:.1}, {:.1}) vs (-{thrust}, 0); right ({:.1}, {:.1}) vs ({thrust}, 0): floor {:+.2}%, left {:+.2}%, right {:+.2}%",
        f[0], f[1], f[2], f[3], f[4], f[5],
        100.0 * (-f[1] / weight - 1.0),
        100.0 * (-f[2] / thrust - 1.0),
        100.0 * (f[4] / thrust - 1.0)
    );
    // Measured: floor +0.04%, sides -2.15% (the sum reaches the wall's top rows, where the
    // fluid ends in a free surface).
    assert!((-f[1] / weight - 1.0).abs() < 0.01, "floor {f:?}");
    assert!((-f[2] / thrust - 1.0).abs() < 0.03, "left {f:?}");
    assert!((f[4] / thrust - 1.0).abs() < 0.03, "right {f:?}");
    assert!(f[0].abs() < 0.02 * weight, "floor sideways {f:?}");
}

#[test]
fn a_wall_force_probe_needs_a_wall_body_of_the_scene() {
    let text = builtin("hydrostatic_probes").unwrap().to_string()
        + "\n[[probes]]\nname = \"on_lid\"\nquantity = \"force\"\nbody = \"lid\"\n";
    let (e, line) = refused(&text);
    assert!(
        e.key.as_deref().is_some_and(|k| k.ends_with(".body")),
        "{line}"
    );
    assert!(
        line.contains("no wall body `lid`") && line.contains("tank"),
        "{line}"
    );
    let text = builtin("hydrostatic_probes").unwrap().to_string()
        + "\n[[probes]]\nname = \"on_tank\"\nquantity = \"force\"\n";
    let (_, line) = refused(&text);
    assert!(line.contains("names its wall `body`"), "{line}");
}

#[test]
fn named_measures_are_checked_against_the_scene() {
    let measure = "\n[[measures]]\ntype = \"hydrostatic_pressure\"\nx = 1.0\ndepth = 0.0\n";
    let text = builtin("hydrostatic_probes").unwrap().to_string() + measure;
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("measures.0.depth"), "{line}");
    let text =
        builtin("hydrostatic_probes").unwrap().to_string() + "\n[[measures]]\ntype = \"surge\"\n";
    let (_, line) = refused(&text);
    assert!(line.contains("unknown variant `surge`"), "{line}");
    // A measure that needs what the scene lacks: the periodic Taylor–Green box has no gravity.
    let text = builtin("taylor_green").unwrap().to_string() + &measure.replace("0.0", "1.0");
    let (e, line) = refused(&text);
    assert_eq!(e.key.as_deref(), Some("fluid.gravity"), "{line}");
    assert!(line.contains("needs gravity pointing down"), "{line}");
}

#[test]
fn mass_density_gives_every_particle_the_volume_dx2() {
    // Taylor–Green's pressure field: with `mass = "density"` every volume m/rho is dx², the
    // masses follow the density; by default every mass is rho0 dx² and the volumes vary.
    let scene = common::scene("taylor_green").build().unwrap();
    let (p, dx2) = (&scene.sim.particles, scene.dx * scene.dx);
    let spread = |f: &dyn Fn(usize) -> f64| {
        let v: Vec<f64> = p.fluid().map(f).collect();
        v.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    assert!(p
        .fluid()
        .all(|i| (p.m[i] / p.rho[i] / dx2 - 1.0).abs() < 1e-12));
    assert!(
        spread(&|i| p.m[i]) > 1e-3 * dx2,
        "the masses follow the density"
    );
    let mut spec = common::scene("taylor_green");
    spec.geometry.bodies[0].mass = sph::scenes::spec::MassRule::Rho0;
    let scene = spec.build().unwrap();
    let p = &scene.sim.particles;
    assert!(p.fluid().all(|i| (p.m[i] / dx2 - 1.0).abs() < 1e-12));
    assert!(p
        .fluid()
        .any(|i| (p.m[i] / p.rho[i] / dx2 - 1.0).abs() > 1e-3));
    // A wall's masses are rho0 dx²: `mass` on a wall is refused at its key.
    let text = builtin("hydrostatic_probes")
        .unwrap()
        .replace("role = \"wall\"", "role = \"wall\"\nmass = \"density\"");
    let (e, line) = refused(&text);
    assert!(
        e.key.as_deref().is_some_and(|k| k.ends_with(".mass")),
        "{line}"
    );
    assert!(line.contains("only a fluid body"), "{line}");
}
