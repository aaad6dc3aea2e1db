//! Reference data the program compares with, built into the binary from `data/`.
//!
//! Each file names its source in its first lines (`#` comments), then has a header row and
//! rows of numbers:
//!
//! | file | what |
//! | --- | --- |
//! | `martin_moyce_square_column_surge_front.csv` | Martin & Moyce (1952), square column: surge front `x/a` against `T = t sqrt(g/a)` |
//! | `martin_moyce_square_column_height.csv` | the same experiment: residual column height `h/H` against `T` |
//! | `poiseuille_morris1997_series.csv` | the series solution of Morris, Fox & Zhu (1997), computed independently |
//! | `tgv_re100_decay_analytic.csv` | the analytic Taylor–Green decay at Re = 100 |
//! | `buchner_2002_pressure_P1_jaxsph.csv` | Buchner's (2002) dam-break experiment, pressure at sensor P1 (far wall, y = 0.2 H) as `p/(rho g H)` against `t sqrt(g/H)`, as digitised in jax-sph's validation data |
//!
//! ```
//! let front = sph::data::table("martin_moyce_square_column_surge_front.csv").unwrap();
//! assert_eq!(front.columns, ["T_dimless", "x_front_over_a"]);
//! assert!(front.rows.len() > 10);
//! ```

/// The files of `data/`, by name.
pub const FILES: &[(&str, &str)] = &[
    (
        "martin_moyce_square_column_surge_front.csv",
        include_str!("../data/martin_moyce_square_column_surge_front.csv"),
    ),
    (
        "martin_moyce_square_column_height.csv",
        include_str!("../data/martin_moyce_square_column_height.csv"),
    ),
    (
        "poiseuille_morris1997_series.csv",
        include_str!("../data/poiseuille_morris1997_series.csv"),
    ),
    (
        "tgv_re100_decay_analytic.csv",
        include_str!("../data/tgv_re100_decay_analytic.csv"),
    ),
    (
        "buchner_2002_pressure_P1_jaxsph.csv",
        include_str!("../data/buchner_2002_pressure_P1_jaxsph.csv"),
    ),
];

/// A reference table: its source lines, column names and rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The `#` lines at the top, without the `#`.
    pub source: Vec<String>,
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// The rows' values in columns `x` and `y` as points.
    pub fn points(&self, x: usize, y: usize) -> Vec<(f64, f64)> {
        self.rows.iter().map(|r| (r[x], r[y])).collect()
    }
}

/// The table in `data/name`, or `None` when there is no such file. The files are part of
/// the program, so a malformed one is a bug and panics.
pub fn table(name: &str) -> Option<Table> {
    let (_, text) = FILES.iter().find(|(n, _)| *n == name)?;
    let mut source = Vec::new();
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header = loop {
        let line = lines.next().unwrap_or_else(|| panic!("{name}: no header"));
        match line.strip_prefix('#') {
            Some(comment) => source.push(comment.trim().to_string()),
            None => break line,
        }
    };
    let columns = header.split(',').map(|c| c.trim().to_string()).collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|v| {
                    v.trim()
                        .parse()
                        .unwrap_or_else(|e| panic!("{name}: `{v}`: {e}"))
                })
                .collect()
        })
        .collect();
    Some(Table {
        source,
        columns,
        rows,
    })
}

/// Martin & Moyce's surge front `(T, x/a)` for the square column.
pub fn martin_moyce_surge_front() -> Vec<(f64, f64)> {
    table("martin_moyce_square_column_surge_front.csv")
        .expect("built in")
        .points(0, 1)
}

/// Martin & Moyce's residual column height `(T, h/H)` for the square column.
pub fn martin_moyce_height() -> Vec<(f64, f64)> {
    table("martin_moyce_square_column_height.csv")
        .expect("built in")
        .points(0, 1)
}

/// Linear interpolation in `(x, y)` points sorted by `x`; constant extrapolation of the end
/// segments' lines (the first and last segment are extended).
pub fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    match points.len() {
        0 => f64::NAN,
        1 => points[0].1,
        n => {
            let k = points.partition_point(|&(px, _)| px < x).clamp(1, n - 1);
            let ((x0, y0), (x1, y1)) = (points[k - 1], points[k]);
            if x1 == x0 {
                y1
            } else {
                y0 + (y1 - y0) * (x - x0) / (x1 - x0)
            }
        }
    }
}
