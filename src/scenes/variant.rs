//! A scene run with another library scheme: what `sph run --scheme NAME` and the variant
//! table (the test suite's `variants`) use to put every scheme on the same built-in scenes.
//!
//! The scene's effects are kept where the scheme has them, under its names:
//!
//! | scene asks for | scheme without it gets |
//! | --- | --- |
//! | `viscosity_morris` | `viscosity` (its own viscous term) |
//! | `diffusion`, `diffusion_fluid` | `damping` for EDAC (pressure damping takes its place) |
//! | a `[shifting]` table | the `shifting` effect, for a block that writes shifting itself (`shifting_surface` where the table respects a free surface and the block has that effect) |
//!
//! and effects the scheme does not have are dropped. Parameters: `nu` becomes an artificial
//! viscosity `alpha = 8 nu / (h c0)` for a scheme that takes `alpha` instead (Monaghan's
//! `alpha h c0 / 8` equals `nu` in 2D); the printed diffusion's unit of length `ell` is the
//! particle spacing (lengths in particle spacings, where the printed term is stable);
//! EDAC's `edac_alpha` is the paper's 0.5; the summation's clamp `rho_floor` is `rho0` where
//! the scene has a free surface and 0 elsewhere. Parameters the scheme does not read are
//! dropped.

use super::spec::SceneSpec;
use crate::schemes::LibraryScheme;

/// `spec` with the library scheme `scheme` (see the module docs).
pub fn with_scheme(spec: &SceneSpec, scheme: &LibraryScheme) -> SceneSpec {
    let mut spec = spec.clone();
    spec.scheme.name = scheme.name.to_string();
    let has = |e: &str| scheme.effects.index(e).is_some();
    let mut effects: Vec<String> = Vec::new();
    for e in &spec.scheme.effects {
        let e = match e.as_str() {
            "viscosity_morris" if !has(e) => "viscosity",
            "diffusion" | "diffusion_fluid" if has("damping") => "damping",
            other => other,
        };
        if has(e) && !effects.iter().any(|x| x == e) {
            effects.push(e.to_string());
        }
    }
    if has("shifting") {
        if let Some(table) = spec.shifting.take() {
            // The block's own surface-aware shift where the table's would respect the surface.
            let aware = table.free_surface.unwrap_or(spec.has_free_surface());
            let effect = if aware && has("shifting_surface") {
                "shifting_surface"
            } else {
                "shifting"
            };
            effects.push(effect.into());
        }
    }
    spec.scheme.effects = effects;
    let (dx, rho0, c0) = (spec.dx(), spec.fluid.rho0, spec.fluid.c0);
    let h = spec.discretisation.h_over_dx * dx;
    let free_surface = spec.has_free_surface();
    let takes = |p: &str| scheme.params.contains(&p);
    let params = &mut spec.scheme.params;
    if takes("alpha") && !takes("nu") {
        if let Some(nu) = params.remove("nu") {
            params.insert(
                "alpha".into(),
                sph_runtime::viscosity_alpha::alpha_from_nu(nu, h, c0, 2),
            );
        }
    }
    if takes("ell") {
        params.insert("ell".into(), dx);
    }
    if takes("edac_alpha") {
        params.insert("edac_alpha".into(), 0.5);
    }
    if takes("rho_floor") {
        let floor = if free_surface { rho0 } else { 0.0 };
        params.insert("rho_floor".into(), floor);
    }
    // `alpha` stays for schemes with `nu`: the scene turns it into nu = alpha h c0 / 8.
    params.retain(|k, _| takes(k) || (k == "alpha" && takes("nu")));
    spec
}
