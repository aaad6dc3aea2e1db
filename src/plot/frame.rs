//! `frame.png`: the particles of one frame, fluid coloured by a field on the viridis map,
//! walls grey, with the scene's name, the field, its unit and the time in the title, axes in
//! metres and a colour bar.
//!
//! The axes have equal scales; a scene more than three times as tall as it is wide is drawn
//! narrower rather than taller. Each particle is a disc of diameter `dx`. The shipped scenes
//! are in SI units, which the labels assume.

use super::{register_fonts, text, viridis};
use anyhow::Result;
use plotters::prelude::*;
use sph_runtime::Particles;
use std::path::Path;

/// A particle field a frame can be coloured by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FrameField {
    /// `|u|` in m/s, from 0.
    Speed,
    /// `p` in Pa.
    Pressure,
    /// `rho` in kg/m³.
    Density,
}

impl FrameField {
    /// The name and unit, as the title and the colour bar write them.
    pub fn label(self) -> (&'static str, &'static str) {
        match self {
            FrameField::Speed => ("speed |u|", "m/s"),
            FrameField::Pressure => ("pressure p", "Pa"),
            FrameField::Density => ("density ρ", "kg/m³"),
        }
    }

    fn value<const D: usize>(self, p: &Particles<D>, i: usize) -> f64 {
        match self {
            FrameField::Speed => p.u[i].norm(),
            FrameField::Pressure => p.p[i],
            FrameField::Density => p.rho[i],
        }
    }
}

/// What the picture says besides the particles.
#[derive(Clone, Debug)]
pub struct FrameLabel<'a> {
    /// The scene's name.
    pub scene: &'a str,
    /// Simulated time, in seconds.
    pub time: f64,
    pub field: FrameField,
}

/// Width of the particle area in pixels (for a scene at most three times as tall as wide).
const PLOT_WIDTH: f64 = 760.0;
const LEFT: u32 = 75;
const BOTTOM: u32 = 50;
const TITLE: u32 = 40;
const BAR: u32 = 150;

/// Draws `particles` (spacing `dx`) into the PNG `path`: the plane in 2D; in 3D the side
/// view along y (x against z, every particle projected, the fluid drawn over the walls).
pub fn draw_frame<const D: usize>(
    path: &Path,
    particles: &Particles<D>,
    dx: f64,
    label: &FrameLabel,
) -> Result<()> {
    register_fonts();
    // The picture's axes: x, and the vertical (y in 2D, z in 3D).
    let axes = [0, D - 1];
    let at = |i: usize| (particles.x[i][axes[0]], particles.x[i][axes[1]]);
    let finite = |i: &usize| particles.x[*i].iter().all(|c| c.is_finite());
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for i in particles.owned().filter(finite) {
        for (c, &a) in axes.iter().enumerate() {
            lo[c] = lo[c].min(particles.x[i][a]);
            hi[c] = hi[c].max(particles.x[i][a]);
        }
    }
    if lo[0] > hi[0] {
        (lo, hi) = ([0.0; 2], [1.0; 2]);
    }
    let pad = dx.max(1e-12);
    for c in 0..2 {
        lo[c] -= pad;
        hi[c] += pad;
    }
    let (w, h) = (hi[0] - lo[0], hi[1] - lo[1]);
    let scale = (PLOT_WIDTH / w).min(3.0 * PLOT_WIDTH / h);
    let (plot_w, plot_h) = (
        (w * scale).round() as u32,
        (h * scale).round().max(40.0) as u32,
    );
    let size = (LEFT + plot_w + BAR + 10, TITLE + plot_h + BOTTOM + 10);

    let values: Vec<f64> = particles
        .fluid()
        .filter(finite)
        .map(|i| label.field.value(particles, i))
        .filter(|v| v.is_finite())
        .collect();
    let (mut vmin, mut vmax) = values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if label.field == FrameField::Speed || vmin > vmax {
        vmin = 0.0;
    }
    if vmax <= vmin {
        vmax = vmin + 1.0;
    }

    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)?;
    let (name, unit) = label.field.label();
    let body = root.titled(
        &format!("{}: {name} at t = {:.4} s", label.scene, label.time),
        text(20),
    )?;
    let (left, right) = body.split_horizontally(LEFT + plot_w + 10);

    let mut chart = ChartBuilder::on(&left)
        .margin_top(TITLE - 30)
        .margin_right(10)
        .x_label_area_size(BOTTOM)
        .y_label_area_size(LEFT)
        .build_cartesian_2d(lo[0]..hi[0], lo[1]..hi[1])?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x [m]")
        .y_desc(if D == 3 { "z [m]" } else { "y [m]" })
        .label_style(text(13))
        .axis_desc_style(text(15))
        .draw()?;
    let radius = ((0.5 * dx * scale).round() as u32).max(1);
    let grey = RGBColor(160, 160, 160).filled();
    chart.draw_series(
        particles
            .walls()
            .filter(finite)
            .map(|i| Circle::new(at(i), radius, grey)),
    )?;
    chart.draw_series(particles.fluid().filter(finite).map(|i| {
        let v = label.field.value(particles, i);
        let colour = viridis((v - vmin) / (vmax - vmin));
        Circle::new(at(i), radius, colour.filled())
    }))?;

    let mut bar = ChartBuilder::on(&right)
        .margin_top(TITLE - 30)
        .margin_left(5)
        .x_label_area_size(BOTTOM)
        .right_y_label_area_size(BAR - 75)
        .build_cartesian_2d(0.0..1.0, vmin..vmax)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .label_style(text(13))
        .draw()?;
    let (_, h) = right.dim_in_pixel();
    right.draw(&Text::new(
        unit.to_string(),
        (8, h as i32 - BOTTOM as i32 + 12),
        text(15),
    ))?;
    let steps = 200;
    bar.draw_series((0..steps).map(|k| {
        let (a, b) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
        let (ya, yb) = (vmin + a * (vmax - vmin), vmin + b * (vmax - vmin));
        Rectangle::new([(0.0, ya), (1.0, yb)], viridis(0.5 * (a + b)).filled())
    }))?;
    root.present()?;
    Ok(())
}
