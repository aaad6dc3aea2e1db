//! What the rows say: the Pareto front of error against time, convergence orders, and the
//! cheapest configuration that reaches an error.
//!
//! **Pareto front.** A run is on the front of its case when no other run of the case is both
//! faster and more accurate: sorted by time, each run that beats the lowest error of every
//! faster run.
//!
//! **Convergence order.** For one configuration measured at resolutions `n_k` (spacing
//! `dx_k = L / n_k`) with errors `e_k`, the order `p` is the least-squares slope of
//! `ln e_k` against `ln dx_k` (so `e ~ dx^p`), and the local orders are
//! `p_k = ln(e_k / e_{k+1}) / ln(dx_k / dx_{k+1})` between neighbouring resolutions. A
//! configuration *stalls* when its finest local order is below a third of the fitted order
//! (or below 0.3): refining no longer buys accuracy there.

use super::record::Row;

/// The indices of `rows` (of one case, finished) on the Pareto front, fastest first.
pub fn pareto_front(rows: &[&Row]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..rows.len())
        .filter(|&k| rows[k].ok() && rows[k].error.is_some() && rows[k].time().is_some())
        .collect();
    order.sort_by(|&a, &b| {
        let (ra, rb) = (rows[a], rows[b]);
        ra.time()
            .unwrap()
            .total_cmp(&rb.time().unwrap())
            .then(ra.error.unwrap().total_cmp(&rb.error.unwrap()))
    });
    let mut best = f64::INFINITY;
    order
        .into_iter()
        .filter(|&k| {
            let e = rows[k].error.unwrap();
            let on = e < best;
            best = best.min(e);
            on
        })
        .collect()
}

/// A configuration's errors against resolution and the fitted order.
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    /// `(resolution, dx, error)`, coarse to fine.
    pub points: Vec<(usize, f64, f64)>,
    /// The least-squares order over every point (`None` with fewer than two).
    pub order: Option<f64>,
    /// Orders between neighbouring resolutions.
    pub local: Vec<f64>,
}

impl Convergence {
    /// From one configuration's finished rows (any order); rows without an error are left
    /// out.
    pub fn of(rows: &[&Row]) -> Self {
        let mut points: Vec<(usize, f64, f64)> = rows
            .iter()
            .filter(|r| r.ok())
            .filter_map(|r| r.error.map(|e| (r.resolution, r.dx, e)))
            .filter(|p| p.2 > 0.0 && p.1 > 0.0)
            .collect();
        points.sort_by_key(|p| p.0);
        points.dedup_by_key(|p| p.0);
        let logs: Vec<(f64, f64)> = points.iter().map(|p| (p.1.ln(), p.2.ln())).collect();
        let order = super::case::least_squares_slope(&logs);
        let local = logs
            .windows(2)
            .map(|w| (w[0].1 - w[1].1) / (w[0].0 - w[1].0))
            .collect();
        Self {
            points,
            order,
            local,
        }
    }

    /// True when the finest local order is below a third of the fitted order, or below 0.3.
    pub fn stalls(&self) -> bool {
        match (self.order, self.local.last()) {
            (Some(p), Some(&last)) => last < 0.3 || last < p / 3.0,
            _ => false,
        }
    }

    /// The error at the finest resolution.
    pub fn finest(&self) -> Option<(usize, f64)> {
        self.points.last().map(|p| (p.0, p.2))
    }
}

/// What `sph study recommend` answers.
#[derive(Clone, Debug, PartialEq)]
pub struct Recommendation<'a> {
    /// The cheapest run that reached the error.
    pub cheapest: Option<&'a Row>,
    /// The most expensive run cheaper than that which did not reach it.
    pub next_cheaper: Option<&'a Row>,
    /// With no run reaching it: the most accurate run measured.
    pub best: Option<&'a Row>,
}

/// The cheapest finished run of `rows` with its headline error at most `target` (by the
/// study's time, see [`Row::time`]), the next cheaper run that missed it, and the most
/// accurate run.
pub fn recommend<'a>(rows: &[&'a Row], target: f64) -> Recommendation<'a> {
    let timed: Vec<&Row> = rows
        .iter()
        .copied()
        .filter(|r| r.ok() && r.error.is_some() && r.time().is_some())
        .collect();
    let by_time = |a: &&Row, b: &&Row| a.time().unwrap().total_cmp(&b.time().unwrap());
    let cheapest = timed
        .iter()
        .copied()
        .filter(|r| r.error.unwrap() <= target)
        .min_by(by_time);
    let next_cheaper = cheapest.and_then(|c| {
        timed
            .iter()
            .copied()
            .filter(|r| r.error.unwrap() > target && r.time() < c.time())
            .max_by(by_time)
    });
    let best = timed
        .iter()
        .copied()
        .min_by(|a, b| a.error.unwrap().total_cmp(&b.error.unwrap()));
    Recommendation {
        cheapest,
        next_cheaper,
        best,
    }
}
