//! The scene files shipped in `scenes/`, embedded in the binary.

/// `(name, TOML text)` of every built-in scene; the first is the default.
pub const BUILTIN: [(&str, &str); 16] = [
    ("dam_break", include_str!("../../scenes/dam_break.toml")),
    (
        "hydrostatic_tank",
        include_str!("../../scenes/hydrostatic_tank.toml"),
    ),
    (
        "taylor_green",
        include_str!("../../scenes/taylor_green.toml"),
    ),
    ("poiseuille", include_str!("../../scenes/poiseuille.toml")),
    (
        "hydrostatic_probes",
        include_str!("../../scenes/hydrostatic_probes.toml"),
    ),
    ("couette", include_str!("../../scenes/couette.toml")),
    (
        "rotating_disc",
        include_str!("../../scenes/rotating_disc.toml"),
    ),
    (
        "elliptical_drop",
        include_str!("../../scenes/elliptical_drop.toml"),
    ),
    (
        "buchner_dam_break",
        include_str!("../../scenes/buchner_dam_break.toml"),
    ),
    (
        "central_force_drop",
        include_str!("../../scenes/central_force_drop.toml"),
    ),
    (
        "lid_driven_cavity",
        include_str!("../../scenes/lid_driven_cavity.toml"),
    ),
    (
        "rotating_free_disc",
        include_str!("../../scenes/rotating_free_disc.toml"),
    ),
    (
        "dam_break_3d",
        include_str!("../../scenes/dam_break_3d.toml"),
    ),
    (
        "poiseuille_3d",
        include_str!("../../scenes/poiseuille_3d.toml"),
    ),
    (
        "taylor_green_3d",
        include_str!("../../scenes/taylor_green_3d.toml"),
    ),
    (
        "hydrostatic_tank_3d",
        include_str!("../../scenes/hydrostatic_tank_3d.toml"),
    ),
];

/// The TOML text of the built-in scene `name`.
pub fn builtin(name: &str) -> Option<&'static str> {
    BUILTIN.iter().find(|(n, _)| *n == name).map(|(_, s)| *s)
}

/// Names of the built-in scenes.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|(n, _)| *n).collect()
}
