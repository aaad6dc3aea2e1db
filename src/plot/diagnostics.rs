//! `diagnostics.png`: a scene's measure over time against what it should be — one panel per
//! [`Panel`] the scene's measure lists (the surge front beside Martin & Moyce's points, the
//! decay beside the analytic curve, the pressure error, ...), drawn from the same rows as
//! `diagnostics.csv`.

use super::{category_colour, linear_range, log_axis, log_range, register_fonts, text};
use crate::format::tick;
use crate::scenes::{Panel, Reference};
use anyhow::{anyhow, Result};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

const PANEL: (u32, u32) = (760, 340);

/// Draws `panels` from the table `rows` (columns named by `header`) into the PNG `path`,
/// titled `title`. A panel whose columns are missing is an error naming them.
pub fn draw_diagnostics(
    path: &Path,
    title: &str,
    header: &[String],
    rows: &[Vec<f64>],
    panels: &[Panel],
) -> Result<()> {
    register_fonts();
    let column = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| anyhow!("diagnostics: no column `{name}`"))
    };
    let n = panels.len().max(1) as u32;
    let root = BitMapBackend::new(path, (PANEL.0, 40 + n * PANEL.1)).into_drawing_area();
    root.fill(&WHITE)?;
    let body = root.titled(title, text(20))?;
    let areas = body.split_evenly((n as usize, 1));
    for (panel, area) in panels.iter().zip(areas) {
        let (xc, yc) = (column(&panel.x.0)?, column(&panel.y.0)?);
        let data: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| (r[xc], r[yc]))
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .collect();
        draw_panel(&area, panel, &data)?;
    }
    root.present()?;
    Ok(())
}

/// The reference's points over the data's `x` range (a curve sampled at 200 points).
fn reference_points(reference: &Reference, x: &std::ops::Range<f64>) -> Vec<(f64, f64)> {
    match reference {
        Reference::Points { points, .. } => points.clone(),
        Reference::Curve { y, .. } => (0..=200)
            .map(|k| {
                let t = x.start + (x.end - x.start) * k as f64 / 200.0;
                (t, y(t))
            })
            .collect(),
    }
}

fn draw_panel(
    area: &DrawingArea<BitMapBackend, Shift>,
    panel: &Panel,
    data: &[(f64, f64)],
) -> Result<()> {
    let xr = linear_range(data.iter().map(|p| p.0), 0.0);
    let reference = panel
        .reference
        .as_ref()
        .map(|r| reference_points(r, &xr))
        .unwrap_or_default();
    // The reference's points outside the run's time are left out of the y range.
    let in_x = |p: &&(f64, f64)| p.0 >= xr.start && p.0 <= xr.end;
    let ys = data
        .iter()
        .chain(reference.iter().filter(in_x))
        .map(|p| p.1);
    let measured = ShapeStyle::from(&category_colour(0)).stroke_width(2);
    let expected = category_colour(1);
    macro_rules! draw {
        ($yr:expr) => {{
            let mut chart = ChartBuilder::on(area)
                .caption(&panel.title, text(16))
                .margin(10)
                .x_label_area_size(45)
                .y_label_area_size(75)
                .build_cartesian_2d(xr.clone(), $yr)?;
            chart
                .configure_mesh()
                .x_desc(&panel.x.1)
                .y_desc(&panel.y.1)
                .label_style(text(13))
                .axis_desc_style(text(14))
                .y_label_formatter(&|v| tick(*v))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()?;
            chart
                .draw_series(LineSeries::new(data.iter().copied(), measured))?
                .label("this run")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], measured));
            if let Some(r) = &panel.reference {
                match r {
                    Reference::Points { label, .. } => {
                        chart
                            .draw_series(
                                reference
                                    .iter()
                                    .filter(in_x)
                                    .map(|&p| Circle::new(p, 4, expected.filled())),
                            )?
                            .label(label.as_str())
                            .legend(move |(x, y)| Circle::new((x + 10, y), 4, expected.filled()));
                    }
                    Reference::Curve { label, .. } => {
                        let style = ShapeStyle::from(&expected).stroke_width(2);
                        chart
                            .draw_series(DashedLineSeries::new(
                                reference.iter().copied(),
                                8,
                                5,
                                style,
                            ))?
                            .label(label.as_str())
                            .legend(move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 20, y)], style)
                            });
                    }
                }
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .label_font(text(13))
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(200, 200, 200))
                .draw()?;
        }};
    }
    if panel.log_y {
        draw!(log_axis(log_range(ys, 1.3)));
    } else {
        draw!(linear_range(ys, 0.05));
    }
    Ok(())
}
