//! The study's pictures and the table of its Pareto fronts, all drawn from `study.csv`:
//!
//! - `pareto_<case>.png`: the headline error against the wall time (all threads) of every
//!   finished run, coloured by the axis its configuration varies, the Pareto front joined
//!   and each of its runs labelled;
//! - `convergence_<case>.png`: the headline error against resolution for each configuration
//!   measured at two or more resolutions, with its fitted order `p`
//!   ([`Convergence`](super::analysis::Convergence));
//! - `time_per_particle_step.png`: the wall time per particle and step against the number
//!   of particles, for every case, on one thread and on all (the 2D and the 3D cases in
//!   panels side by side when the study has both);
//! - `pareto_front.md`: the front of every case as a markdown table.

use super::analysis::pareto_front;
use super::case::case;
use super::metric::metric;
use super::record::Row;
use super::summary::{by_case, convergences, family, front_markdown, run_label};
use crate::format::tick;
use crate::plot::{category_colour, log_axis, log_range, register_fonts, text};
use anyhow::Result;
use plotters::coord::combinators::WithKeyPoints;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

fn headline_label(case_name: &str) -> String {
    case(case_name)
        .and_then(|c| metric(c.headline).map(|m| format!("{} ({})", c.headline, m.about)))
        .unwrap_or_else(|| "error".into())
}

/// Draws every picture and writes `pareto_front.md` into `dir`; returns the files written.
pub fn draw_all(dir: &Path, rows: &[Row]) -> Result<Vec<PathBuf>> {
    register_fonts();
    let mut written = Vec::new();
    for (name, rows) in by_case(rows) {
        let path = dir.join(format!("pareto_{name}.png"));
        draw_pareto(&path, name, &rows)?;
        written.push(path);
        let path = dir.join(format!("convergence_{name}.png"));
        draw_convergence(&path, name, &rows)?;
        written.push(path);
    }
    let path = dir.join("time_per_particle_step.png");
    draw_cost(&path, rows)?;
    written.push(path);
    let path = dir.join("pareto_front.md");
    std::fs::write(&path, front_markdown(rows))?;
    written.push(path);
    Ok(written)
}

/// A chart on `area` with log axes over `xr` and `yr`, titled and labelled in the study's
/// style.
type LogLog<'a> = ChartContext<
    'a,
    BitMapBackend<'a>,
    Cartesian2d<WithKeyPoints<LogCoord<f64>>, WithKeyPoints<LogCoord<f64>>>,
>;

fn log_log<'a>(
    area: &DrawingArea<BitMapBackend<'a>, Shift>,
    title: &str,
    (x_desc, xr): (&str, std::ops::Range<f64>),
    (y_desc, yr): (&str, std::ops::Range<f64>),
) -> Result<LogLog<'a>> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, text(20))
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(log_axis(xr), log_axis(yr))?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(text(13))
        .axis_desc_style(text(14))
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    Ok(chart)
}

/// The series labels of `chart`, upper right, in the study's style.
fn legend(chart: &mut LogLog) -> Result<()> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font(text(12))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(200, 200, 200))
        .draw()?;
    Ok(())
}

fn draw_pareto(path: &Path, name: &str, rows: &[&Row]) -> Result<()> {
    let done: Vec<&Row> = rows
        .iter()
        .copied()
        .filter(|r| r.ok() && r.error.is_some() && r.time().is_some())
        .collect();
    let front = pareto_front(&done);
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let xr = log_range(done.iter().filter_map(|r| r.time()), 1.4);
    let yr = log_range(done.iter().filter_map(|r| r.error), 1.4);
    let mut chart = log_log(
        &root,
        &format!("{name}: error against wall time (Pareto front joined)"),
        (
            "wall time of the steps [s], all threads, median of the repeats",
            xr,
        ),
        (&headline_label(name), yr),
    )?;
    let mut families: Vec<&str> = Vec::new();
    for r in &done {
        let f = family(&r.config);
        if !families.contains(&f) {
            families.push(f);
        }
    }
    for (k, f) in families.iter().enumerate() {
        let colour = category_colour(k);
        chart
            .draw_series(
                done.iter().filter(|r| family(&r.config) == *f).map(|r| {
                    Circle::new((r.time().unwrap(), r.error.unwrap()), 4, colour.filled())
                }),
            )?
            .label(*f)
            .legend(move |(x, y)| Circle::new((x + 8, y), 4, colour.filled()));
    }
    let points: Vec<(f64, f64)> = front
        .iter()
        .map(|&k| (done[k].time().unwrap(), done[k].error.unwrap()))
        .collect();
    chart
        .draw_series(LineSeries::new(points.clone(), BLACK.stroke_width(1)))?
        .label("Pareto front")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK));
    for (j, &k) in front.iter().enumerate() {
        let (x, y) = points[j];
        let offset = if j % 2 == 0 { (6, -14) } else { (6, 4) };
        chart.draw_series(std::iter::once(
            EmptyElement::at((x, y))
                + Circle::new((0, 0), 6, BLACK.stroke_width(1))
                + Text::new(run_label(done[k]), offset, text(11)),
        ))?;
    }
    legend(&mut chart)?;
    root.present()?;
    Ok(())
}

fn draw_convergence(path: &Path, name: &str, rows: &[&Row]) -> Result<()> {
    let lines = convergences(rows);
    let root = BitMapBackend::new(path, (1200, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let (plot, side) = root.split_horizontally(860);
    let xr = log_range(
        lines
            .iter()
            .flat_map(|(_, c)| c.points.iter().map(|p| p.0 as f64)),
        1.15,
    );
    let yr = log_range(
        lines.iter().flat_map(|(_, c)| c.points.iter().map(|p| p.2)),
        1.4,
    );
    let mut chart = log_log(
        &plot,
        &format!("{name}: error against resolution"),
        ("resolution (particles across the reference length)", xr),
        (&headline_label(name), yr),
    )?;
    let side = side.margin(60, 10, 10, 10);
    side.draw(&Text::new(
        "configuration (fitted order p)",
        (0, 0),
        text(14),
    ))?;
    for (k, (label, conv)) in lines.iter().enumerate() {
        let colour = category_colour(k);
        let style = ShapeStyle::from(&colour).stroke_width(if k < 10 { 2 } else { 1 });
        let pts: Vec<(f64, f64)> = conv.points.iter().map(|p| (p.0 as f64, p.2)).collect();
        chart.draw_series(LineSeries::new(pts.clone(), style))?;
        let marker = k / 10;
        chart.draw_series(
            pts.iter()
                .map(|&p| -> DynElement<BitMapBackend, (f64, f64)> {
                    match marker {
                        0 => Circle::new(p, 4, colour.filled()).into_dyn(),
                        1 => TriangleMarker::new(p, 5, colour.filled()).into_dyn(),
                        _ => Cross::new(p, 4, colour.stroke_width(2)).into_dyn(),
                    }
                }),
        )?;
        let y = 24 + 20 * k as i32;
        side.draw(&PathElement::new(vec![(0, y + 7), (22, y + 7)], style))?;
        let order = conv.order.map_or("–".to_string(), |p| format!("{p:.2}"));
        side.draw(&Text::new(
            format!("{label} (p = {order})"),
            (28, y),
            text(12),
        ))?;
    }
    root.present()?;
    Ok(())
}

/// The time per particle-step: one panel, or a 2D and a 3D panel side by side (on one
/// time axis) when the rows have both. A 3D particle has other neighbour counts
/// (`(4/3) pi r³` against `pi r²` within the kernel's reach of `r` spacings) and other
/// shares of wall particles than a 2D one, so the two are not drawn as one cloud.
fn draw_cost(path: &Path, rows: &[Row]) -> Result<()> {
    let per = |r: &Row, wall: Option<f64>| {
        let work = r.particles as f64 * r.steps as f64;
        wall.filter(|_| work > 0.0 && r.ok()).map(|w| w / work)
    };
    let mut dims: Vec<usize> = [2, 3]
        .into_iter()
        .filter(|&d| rows.iter().any(|r| r.dimension() == d))
        .collect();
    if dims.is_empty() {
        dims.push(2);
    }
    let width = 1000 * dims.len() as u32;
    let root = BitMapBackend::new(path, (width, 650)).into_drawing_area();
    root.fill(&WHITE)?;
    let yr = log_range(
        rows.iter()
            .flat_map(|r| [per(r, r.wall_s_1), per(r, r.wall_s_all)])
            .flatten(),
        1.5,
    );
    let threads = rows.iter().map(|r| r.threads_all).max().unwrap_or(1);
    let areas = root.split_evenly((1, dims.len()));
    for (area, &d) in areas.iter().zip(&dims) {
        let of: Vec<Row> = rows
            .iter()
            .filter(|r| dims.len() == 1 || r.dimension() == d)
            .cloned()
            .collect();
        let title = match (dims.len(), d) {
            (1, 2) => "wall time per particle and step".to_string(),
            _ => format!("wall time per particle and step, {d}D cases"),
        };
        let xr = log_range(of.iter().map(|r| r.particles as f64), 1.3);
        let mut chart = log_log(
            area,
            &title,
            ("particles (fluid and wall)", xr),
            ("seconds per particle-step", yr.clone()),
        )?;
        for (k, (name, of)) in by_case(&of).into_iter().enumerate() {
            let colour = category_colour(k);
            chart
                .draw_series(of.iter().filter_map(|r| {
                    per(r, r.wall_s_1)
                        .map(|y| Circle::new((r.particles as f64, y), 4, colour.filled()))
                }))?
                .label(format!("{name}, 1 thread"))
                .legend(move |(x, y)| Circle::new((x + 8, y), 4, colour.filled()));
            chart
                .draw_series(of.iter().filter_map(|r| {
                    per(r, r.wall_s_all)
                        .map(|y| Circle::new((r.particles as f64, y), 4, colour.stroke_width(1)))
                }))?
                .label(format!("{name}, {threads} threads"))
                .legend(move |(x, y)| Circle::new((x + 8, y), 4, colour.stroke_width(1)));
        }
        legend(&mut chart)?;
    }
    root.present()?;
    Ok(())
}
