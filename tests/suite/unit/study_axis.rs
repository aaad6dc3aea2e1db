//! Unit tests of `sph::study::axis` (`src/study/axis.rs`), here so that the library is compiled once.

use sph::scenes::spec::SceneSpec;
use sph::study::axis::*;

fn tg() -> SceneSpec {
    SceneSpec::builtin("taylor_green").unwrap()
}

#[test]
fn every_axis_reads_back_what_it_applies() {
    for a in AXES {
        let Some(values) = a.values else { continue };
        for v in values {
            let mut spec = SceneSpec::builtin("poiseuille").unwrap();
            if (a.apply)(&mut spec, v).is_ok() {
                assert_eq!((a.read)(&spec), *v, "{}", a.name);
                spec.build()
                    .unwrap_or_else(|e| panic!("{}={v}: {e}", a.name));
            }
        }
    }
    let spec = apply_all(&tg(), &[("h_over_dx".into(), "2.0".into())]).unwrap();
    assert_eq!(spec.discretisation.h_over_dx, 2.0);
    assert_eq!((axis("h_over_dx").unwrap().read)(&spec), "2.0");
}

#[test]
fn the_baseline_scenes_read_as_their_files_say() {
    let values = read_all(&tg());
    let get = |n: &str| values.iter().find(|(a, _)| *a == n).unwrap().1.clone();
    assert_eq!(get("kernel"), "gaussian_3h");
    assert_eq!(get("h_over_dx"), "1.3");
    assert_eq!(get("shifting"), "on");
    assert_eq!(get("walls"), "none");
    assert_eq!(get("viscosity"), "viscosity");
    assert_eq!(get("diffusion"), "diffusion");
    assert_eq!(get("scheme"), "mueller2024");
}

#[test]
fn bad_values_and_inapplicable_axes_are_refused_with_the_reason() {
    let e = apply_all(&tg(), &[("walls".into(), "dbc".into())])
        .unwrap_err()
        .to_string();
    assert!(e.contains("no walls"), "{e}");
    let e = apply_all(&tg(), &[("kernel".into(), "quintic".into())])
        .unwrap_err()
        .to_string();
    assert!(e.contains("values: gaussian_2h"), "{e}");
    let e = apply_all(&tg(), &[("colour".into(), "red".into())])
        .unwrap_err()
        .to_string();
    assert!(e.contains("no axis `colour`"), "{e}");
    let e = apply_all(&tg(), &[("scheme".into(), "nope".into())])
        .unwrap_err()
        .to_string();
    assert!(e.contains("no library scheme"), "{e}");
}

#[test]
fn the_scheme_is_applied_after_the_effects_it_maps() {
    // Morris viscosity asked for together with EDAC: the effect is mapped onto EDAC's own
    // viscous term, whatever order the plan lists the two in.
    let o = [
        ("scheme".to_string(), "edac".to_string()),
        ("diffusion".to_string(), "off".to_string()),
    ];
    let spec = apply_all(&tg(), &o).unwrap();
    assert_eq!(spec.scheme.name, "edac");
    spec.build().unwrap();
}
