//! `sph plan [SCENE]`: what a scene's run will compute, before running it — the active
//! effects, the passes over the pair list with the pair terms and gathered fields of each, an
//! estimate of flops and bytes per pair and per step, and the time-step limits that apply.

use super::run::{print_warnings, scene_source, DEFAULT_SCENE};
use crate::scenes::load::{build_parsed_in, parse_scene};
use crate::scenes::spec::SceneSpec;
use clap::Args;
use std::process::ExitCode;

/// Arguments of `sph plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    /// A scene file (`.toml`) or the name of a built-in scene (default: `dam_break`).
    pub scene: Option<String>,
    /// Also print the whole compiled plan (every node of every pass).
    #[arg(long)]
    pub full: bool,
}

/// Runs `sph plan`: exit code 0, or an error when the scene is invalid.
pub fn plan(args: &PlanArgs) -> Result<ExitCode, crate::Error> {
    let arg = args.scene.as_deref().unwrap_or(DEFAULT_SCENE);
    let (text, origin) = scene_source(arg)?;
    let spec = parse_scene(&text, &origin)?;
    match spec.dimension {
        3 => plan_in::<3>(args, &spec, &text, &origin),
        _ => plan_in::<2>(args, &spec, &text, &origin),
    }
}

/// [`plan`] for a scene of `D` dimensions.
fn plan_in<const D: usize>(
    args: &PlanArgs,
    spec: &SceneSpec,
    text: &str,
    origin: &str,
) -> Result<ExitCode, crate::Error> {
    let (text, origin) = (text.to_owned(), origin.to_owned());
    let scene = build_parsed_in::<D>(spec, &text, &origin)?;
    print_warnings(&scene, &text, &origin);
    let sim = &scene.sim;
    let p = &sim.particles;
    println!("scene: {} ({origin}), {D}D", scene.spec.name);
    println!(
        "particles: {} fluid, {} wall; pairs now: {}",
        p.n_fluid(),
        p.walls().len(),
        sim.pairs.len()
    );
    for b in &scene.bodies {
        let velocity = |u: &[String]| {
            let c: Vec<String> = (u.iter().zip(["u", "v", "w"]))
                .map(|(e, c)| format!("{c} = {e}"))
                .collect();
            c.join(", ")
        };
        let motion = match &b.velocity {
            Some(u) if b.sliding => {
                format!(", sliding at {} (particles fixed)", velocity(u))
            }
            Some(u) => format!(", moving at {}", velocity(u)),
            None => String::new(),
        };
        println!(
            "  body `{}` ({:?}): {} particles{motion}",
            b.name, b.role, b.particles
        );
    }
    for probe in &scene.probes.probes {
        let s = &probe.spec;
        let place = match (&s.at, &s.from, &s.to, &s.body) {
            (Some(at), _, _, _) => format!("at {at:?}"),
            (_, Some(a), Some(b), _) => format!("from {a:?} to {b:?}"),
            (_, _, _, Some(body)) => format!("on the wall body `{body}`"),
            _ => String::new(),
        };
        println!("  probe `{}`: {:?} {place}", s.name, s.quantity);
    }
    for m in &scene.spec.measures {
        println!("  measure {}", m.describe());
    }
    if !p.walls().is_empty() && sim.config.moving_walls.is_empty() {
        println!("  walls: at rest");
    }
    let Some(info) = sim.scheme().plan() else {
        println!(
            "scheme: {} (hand-written: no compiled plan to show)",
            sim.scheme().name()
        );
        return Ok(ExitCode::SUCCESS);
    };
    println!("{info}");
    let pairs = sim.pairs.len() as f64;
    let (flops, bytes) = info.passes.iter().fold((0.0, 0.0), |(f, b), pass| {
        (f + info.flops(pass) as f64, b + pass.bytes as f64)
    });
    println!(
        "per step (kick-drift-kick: every pass once, at today's {pairs} pairs): {:.2} Mflop, {:.2} MB gathered",
        flops * pairs / 1e6,
        bytes * pairs / 1e6
    );
    if let Some(s) = &sim.config.shifting {
        let clumping = if s.anti_clumping {
            format!("R = {}, n = {}", s.anti_clumping_r, s.anti_clumping_n)
        } else {
            "off".into()
        };
        let surface = if s.free_surface.is_some() {
            "detection on (particles it finds on a surface stay, those near one slide along it)"
        } else {
            "detection off (every particle shifts fully)"
        };
        let passes = if s.correct_density {
            "three more pair passes (the shift and the density correction's two)"
        } else {
            "one more pair pass"
        };
        println!(
            "shifting after each step: δ⁺ (Sun et al. 2017), beta {}, anti-clumping {clumping}, free-surface {surface}; {passes} and a pair-list update per step",
            s.beta
        );
    }
    let limits = sim.dt_limits();
    let viscous = if limits.viscous.is_finite() {
        format!("{:.3e} s", limits.viscous)
    } else {
        "not applied (no active effect has a viscosity)".into()
    };
    println!(
        "time-step limits now: acoustic {:.3e} s, force {:.3e} s, viscous {viscous}",
        limits.acoustic, limits.force
    );
    if args.full {
        println!("\n{}", info.text);
    }
    Ok(ExitCode::SUCCESS)
}
