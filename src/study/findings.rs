//! The README's findings, computed from `study.csv`: what the Gaussian's 3h cut-off costs
//! and buys against 2h, what shifting costs and buys in Taylor–Green, each scheme's
//! convergence order, and the cheapest configuration reaching 1% on the cases that ask for
//! it. [`markdown`] writes them as the README shows them; a test compares the README's
//! section with it, so no number there is typed by hand.
//!
//! Comparisons are between *matched* runs: two rows of one case at one resolution whose
//! axes are equal but for the one compared. The 3D cases (a `3d` study's rows) appear in the
//! same tables under their own names, never matched with a 2D case; a study without them
//! writes exactly what it wrote before they existed.

use super::analysis::{recommend, Convergence};
use super::case::case;
use super::record::Row;
use super::summary::{by_case, convergences};
use crate::format::{percent, seconds, sig3};
use std::fmt::Write as _;

/// Pairs `(row with axis = a, row with axis = b)` of `rows` at equal resolution and with
/// every other axis equal, finished, coarse to fine.
pub fn matched<'a>(rows: &[&'a Row], axis: &str, a: &str, b: &str) -> Vec<(&'a Row, &'a Row)> {
    let others_equal = |x: &Row, y: &Row| {
        x.axes
            .iter()
            .all(|(k, v)| k == axis || y.axes.get(k) == Some(v))
    };
    let mut pairs: Vec<(&Row, &Row)> = rows
        .iter()
        .filter(|r| r.ok() && r.axis(axis) == a)
        .filter_map(|&ra| {
            rows.iter()
                .find(|rb| {
                    rb.ok()
                        && rb.axis(axis) == b
                        && rb.resolution == ra.resolution
                        && others_equal(ra, rb)
                })
                .map(|&rb| (ra, rb))
        })
        .collect();
    pairs.sort_by_key(|(r, _)| r.resolution);
    pairs
}

/// A signed error as a percentage with its sign (`+1.20%`, `-0.50%`).
fn signed_percent(v: Option<f64>) -> String {
    match v {
        Some(e) if e > 0.0 => format!("+{}", percent(Some(e))),
        other => percent(other),
    }
}

fn ratio(a: Option<f64>, b: Option<f64>) -> String {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => format!("{}×", sig3(a / b)),
        _ => "–".into(),
    }
}

/// A table comparing `axis = a` with `axis = b` in every case that has matched runs.
fn comparison(out: &mut String, rows: &[Row], axis: &str, a: &str, b: &str) -> usize {
    let mut n = 0;
    let _ = writeln!(
        out,
        "| case | resolution | error, {axis} = {a} | error, {axis} = {b} | time, {a} | time, {b} | time {b} / {a} |"
    );
    let _ = writeln!(out, "| --- | ---: | ---: | ---: | ---: | ---: | ---: |");
    for (name, of) in by_case(rows) {
        for (ra, rb) in matched(&of, axis, a, b) {
            let _ = writeln!(
                out,
                "| {name} | {} | {} | {} | {} | {} | {} |",
                ra.resolution,
                percent(ra.error),
                percent(rb.error),
                seconds(ra.time()),
                seconds(rb.time()),
                ratio(rb.time(), ra.time()),
            );
            n += 1;
        }
    }
    out.push('\n');
    n
}

/// The cases whose configurations' orders the findings list (a case the study has no rows
/// of is left out, so a 2D study's findings list only the 2D cases).
const ORDER_CASES: [&str; 4] = [
    "taylor_green",
    "poiseuille",
    "taylor_green_3d",
    "poiseuille_3d",
];

/// The cases the 1% question is asked of.
const TARGET_CASES: [&str; 6] = [
    "taylor_green",
    "poiseuille",
    "hydrostatic_tank",
    "taylor_green_3d",
    "poiseuille_3d",
    "hydrostatic_tank_3d",
];

/// The cases whose runs with shifting off and on the findings compare.
const SHIFTING_CASES: [&str; 2] = ["taylor_green", "taylor_green_3d"];

/// The error the cheapest-configuration question asks for.
pub const TARGET: f64 = 0.01;

fn levels(c: &Convergence) -> String {
    c.points
        .iter()
        .map(|p| p.0.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The findings as the README shows them.
pub fn markdown(rows: &[Row]) -> String {
    let mut out = String::new();
    let time_note = "Times are the median wall time of the steps on all threads; errors are \
                     each case's headline error (see the columns of `study.csv`).";
    let _ = writeln!(out, "{time_note}\n");
    let configurations: std::collections::BTreeSet<(&str, &str)> = rows
        .iter()
        .map(|r| (r.case.as_str(), r.config.as_str()))
        .collect();
    let timed: f64 = rows
        .iter()
        .flat_map(|r| r.wall_s_1_runs.iter().chain(&r.wall_s_all_runs))
        .sum();
    let _ = writeln!(
        out,
        "The study: {} runs of {} configurations over {} cases; its timed runs add up to {} \
         ({} h), which is the study's run time less building and measuring the scenes.\n",
        rows.len(),
        configurations.len(),
        by_case(rows).len(),
        seconds(Some(timed)),
        sig3(timed / 3600.0),
    );

    let _ = writeln!(
        out,
        "**The Gaussian's cut-off: 3h against 2h.** The same runs with the kernel cut at 2h \
         and at 3h:\n"
    );
    comparison(&mut out, rows, "kernel", "gaussian_2h", "gaussian_3h");

    let _ = writeln!(
        out,
        "**δ⁺ shifting in Taylor–Green.** The same runs with the runtime's shifting off and \
         on:\n"
    );
    let tg: Vec<Row> = rows
        .iter()
        .filter(|r| SHIFTING_CASES.contains(&r.case.as_str()))
        .cloned()
        .collect();
    comparison(&mut out, &tg, "shifting", "off", "on");

    let _ = writeln!(
        out,
        "**Convergence order of each scheme** (the least-squares order `p` of the headline \
         error against `dx`, the order between the two finest resolutions, the finest error \
         and, for Taylor–Green, the decay-rate error there; \"stalls\" where the finest \
         order is below a third of `p` or below 0.3):\n"
    );
    let _ = writeln!(
        out,
        "| case | scheme | resolutions | order p | finest order | finest error | decay-rate error | stalls |"
    );
    let _ = writeln!(out, "| --- | --- | --- | ---: | ---: | ---: | ---: | --- |");
    for name in ORDER_CASES {
        let of: Vec<&Row> = rows.iter().filter(|r| r.case == name).collect();
        for (config, conv) in convergences(&of) {
            let scheme = if config == "baseline" {
                of.iter()
                    .find(|r| r.config == config)
                    .map_or(String::new(), |r| r.axis("scheme").to_string())
            } else if let Some(s) = config.strip_prefix("scheme=") {
                s.to_string()
            } else {
                continue;
            };
            let decay = conv.finest().and_then(|(n, _)| {
                of.iter()
                    .find(|r| r.config == config && r.resolution == n)
                    .and_then(|r| r.errors.get("decay_rate_error").copied())
            });
            let _ = writeln!(
                out,
                "| {name} | {scheme} | {} | {} | {} | {} | {} | {} |",
                levels(&conv),
                conv.order.map_or("–".into(), sig3),
                conv.local.last().map_or("–".into(), |p| sig3(*p)),
                percent(conv.finest().map(|f| f.1)),
                signed_percent(decay),
                if conv.stalls() { "yes" } else { "no" },
            );
        }
    }
    out.push('\n');
    let baseline: Vec<&Row> = rows
        .iter()
        .filter(|r| r.case == "taylor_green" && r.config == "baseline" && r.ok())
        .collect();
    if !baseline.is_empty() {
        let mut by_level: Vec<&Row> = baseline;
        by_level.sort_by_key(|r| r.resolution);
        let cells: Vec<String> = by_level
            .iter()
            .map(|r| {
                format!(
                    "{}²: {} (decay rate {})",
                    r.resolution,
                    percent(r.error),
                    signed_percent(r.errors.get("decay_rate_error").copied())
                )
            })
            .collect();
        let _ = writeln!(
            out,
            "Taylor–Green's baseline by resolution, headline error and decay-rate error \
             (positive: the vortex decays too fast): {}.\n",
            cells.join("; ")
        );
    }

    let _ = writeln!(
        out,
        "**The cheapest configuration reaching {}** (by wall time; the next cheaper run, \
         which missed it; where none reached it, the most accurate run):\n",
        percent(Some(TARGET))
    );
    let _ = writeln!(
        out,
        "| case | error | cheapest reaching it | its error | its time | next cheaper (missed) | its error | its time |"
    );
    let _ = writeln!(out, "| --- | --- | --- | ---: | ---: | --- | ---: | ---: |");
    for name in TARGET_CASES {
        let of: Vec<&Row> = rows.iter().filter(|r| r.case == name).collect();
        if of.is_empty() {
            continue;
        }
        let headline = case(name).map_or("error", |c| c.headline);
        let rec = recommend(&of, TARGET);
        let cell = |r: Option<&Row>| match r {
            Some(r) => (
                format!("{} @ {}", r.config, r.resolution),
                percent(r.error),
                seconds(r.time()),
            ),
            None => ("–".into(), "–".into(), "–".into()),
        };
        let (c, ce, ct) = match rec.cheapest {
            Some(_) => cell(rec.cheapest),
            None => {
                let (b, be, bt) = cell(rec.best);
                (format!("none; best: {b}"), be, bt)
            }
        };
        let (n, ne, nt) = cell(rec.next_cheaper);
        let _ = writeln!(
            out,
            "| {name} | `{headline}` | {c} | {ce} | {ct} | {n} | {ne} | {nt} |"
        );
    }
    out
}
