//! Pictures, drawn with plotters into PNG files: a particle frame ([`frame`]), a scene's
//! measure against its reference over time ([`diagnostics`]), and the study's plots
//! (`crate::study::plots`).
//!
//! Text is set in DejaVu Sans, which the `dejavu` crate embeds, through plotters' `ab_glyph`
//! backend: no system fonts are needed. Colours of values are on the viridis map
//! (perceptually uniform, readable in grey and by most colour-blind readers); categories get
//! [`category_colour`].

pub mod diagnostics;
pub mod frame;

use plotters::coord::combinators::WithKeyPoints;
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};
use std::sync::Once;

/// The font family every picture uses.
pub const FONT: &str = "sans-serif";

/// Makes DejaVu Sans the `sans-serif` family (once per process). Every drawing function
/// calls it first.
pub fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded fonts are valid TrueType files; a failure would only lose text.
        let _ = register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

/// The text style of `size` pixels.
pub fn text(size: u32) -> TextStyle<'static> {
    (FONT, size).into_font().color(&BLACK)
}

/// The colour of `v` in `[0, 1]` on the viridis map (NaN and values outside are clamped,
/// NaN to the top).
pub fn viridis(v: f64) -> RGBColor {
    let v = if v.is_nan() { 1.0 } else { v.clamp(0.0, 1.0) };
    ViridisRGB.get_color(v)
}

/// A colour for the `k`-th category: ten well-separated colours (Tableau 10), then repeating.
pub fn category_colour(k: usize) -> RGBColor {
    const TABLEAU: [(u8, u8, u8); 10] = [
        (31, 119, 180),
        (255, 127, 14),
        (44, 160, 44),
        (214, 39, 40),
        (148, 103, 189),
        (140, 86, 75),
        (227, 119, 194),
        (127, 127, 127),
        (188, 189, 34),
        (23, 190, 207),
    ];
    let (r, g, b) = TABLEAU[k % TABLEAU.len()];
    RGBColor(r, g, b)
}

/// The range `[lo, hi]` of the finite positive values of `v`, widened by a factor `pad` at
/// both ends for a log axis (`[0.1, 1]` when there are none).
pub fn log_range(v: impl IntoIterator<Item = f64>, pad: f64) -> std::ops::Range<f64> {
    let (lo, hi) = v
        .into_iter()
        .filter(|x| x.is_finite() && *x > 0.0)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
    if lo > hi {
        return 0.1..1.0;
    }
    let (lo, hi) = if lo == hi {
        (lo / 2.0, hi * 2.0)
    } else {
        (lo, hi)
    };
    lo / pad..hi * pad
}

/// Tick values for a log axis over `r`: the sparsest of `1`, `1-2-5`, `1-2-3-5-7`, every
/// integer mantissa and every half-integer mantissa per decade that gives four ticks or more.
pub fn log_ticks(r: &std::ops::Range<f64>) -> Vec<f64> {
    const HALVES: [f64; 18] = [
        1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.0, 9.5,
    ];
    const MANTISSAS: [&[f64]; 5] = [
        &[1.0],
        &[1.0, 2.0, 5.0],
        &[1.0, 2.0, 3.0, 5.0, 7.0],
        &[1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
        &HALVES,
    ];
    let (lo, hi) = (r.start.log10().floor() as i32, r.end.log10().ceil() as i32);
    let mut ticks = Vec::new();
    for m in MANTISSAS {
        ticks = (lo..=hi)
            .flat_map(|k| m.iter().map(move |x| x * 10f64.powi(k)))
            .filter(|v| r.contains(v))
            .collect();
        if ticks.len() >= 4 {
            break;
        }
    }
    ticks
}

/// A log axis over `r` with the ticks of [`log_ticks`] (plotters' own log axis labels only
/// powers of ten, none at all on a range within one decade). Label it with
/// [`crate::format::tick`].
pub fn log_axis(r: std::ops::Range<f64>) -> WithKeyPoints<LogCoord<f64>> {
    let ticks = log_ticks(&r);
    r.log_scale().with_key_points(ticks)
}

/// The range of the finite values of `v` with `pad` of its width added at both ends
/// (`[0, 1]` when there are none).
pub fn linear_range(v: impl IntoIterator<Item = f64>, pad: f64) -> std::ops::Range<f64> {
    let (lo, hi) = v
        .into_iter()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
    if lo > hi {
        return 0.0..1.0;
    }
    let w = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
    lo - pad * w..hi + pad * w
}
