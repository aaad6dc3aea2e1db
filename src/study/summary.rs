//! Summaries of the study's rows that the pictures, the findings and `sph study` share: rows
//! by case, the axis a configuration varies, the configurations with a convergence order, the
//! Pareto fronts as markdown and the runs by status.

use super::analysis::{pareto_front, Convergence};
use super::case::case;
use super::record::Row;
use crate::format::{percent, seconds};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// The rows of each case that has any, in the order of the cases' registry.
pub fn by_case(rows: &[Row]) -> Vec<(&'static str, Vec<&Row>)> {
    super::case::CASES
        .iter()
        .map(|c| (c.name, rows.iter().filter(|r| r.case == c.name).collect()))
        .filter(|(_, r): &(_, Vec<&Row>)| !r.is_empty())
        .collect()
}

/// The axis a configuration varies (`baseline` for the baseline).
pub fn family(config: &str) -> &str {
    config.split(['=', '+']).next().unwrap_or(config)
}

/// `config` at `n` (`n²` for the square Taylor–Green box).
pub fn run_label(r: &Row) -> String {
    format!("{} @ {}", r.config, r.resolution)
}

/// The configurations of `rows` measured at two or more resolutions, in first-seen order.
pub fn convergences(rows: &[&Row]) -> Vec<(String, Convergence)> {
    let mut configs: Vec<String> = Vec::new();
    for r in rows {
        if !configs.contains(&r.config) {
            configs.push(r.config.clone());
        }
    }
    configs
        .into_iter()
        .map(|c| {
            let of: Vec<&Row> = rows.iter().copied().filter(|r| r.config == c).collect();
            (c, Convergence::of(&of))
        })
        .filter(|(_, conv)| conv.points.len() >= 2)
        .collect()
}

/// The Pareto front of every case as markdown tables.
pub fn front_markdown(rows: &[Row]) -> String {
    let mut out = String::new();
    for (name, rows) in by_case(rows) {
        let front = pareto_front(&rows);
        let headline = case(name).map_or("error", |c| c.headline);
        let _ = writeln!(out, "**{name}** (error: `{headline}`)\n");
        let _ = writeln!(
            out,
            "| configuration | resolution | particles | error | wall time, all threads | wall time, 1 thread |"
        );
        let _ = writeln!(out, "| --- | ---: | ---: | ---: | ---: | ---: |");
        for k in front {
            let r = rows[k];
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} | {} |",
                r.config,
                r.resolution,
                r.particles,
                percent(r.error),
                seconds(r.wall_s_all),
                seconds(r.wall_s_1)
            );
        }
        out.push('\n');
    }
    out
}

/// How many rows each case has of each status (`ok`, `stopped`, `invalid`).
pub fn status_counts(rows: &[Row]) -> BTreeMap<(String, String), usize> {
    let mut counts = BTreeMap::new();
    for r in rows {
        let status = r.status.split(':').next().unwrap_or("").to_string();
        *counts.entry((r.case.clone(), status)).or_insert(0) += 1;
    }
    counts
}
