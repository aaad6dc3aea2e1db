//! How numbers are written: in CSV files (exact, short) and in tables and plots (three
//! significant figures).

/// A number for a CSV file: the shortest form that reads back exactly, in exponent form
/// when that is shorter than a long plain form.
pub fn csv_number(v: f64) -> String {
    let plain = format!("{v}");
    if plain.len() > 12 && v != 0.0 && v.is_finite() {
        let exp = format!("{v:e}");
        if exp.len() < plain.len() {
            return exp;
        }
    }
    plain
}

/// A number in three significant figures (exponent form below 10⁻³ and from 10⁵).
pub fn sig3(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".into();
    }
    if v.abs() >= 1e5 || v.abs() < 1e-3 {
        return format!("{v:.2e}");
    }
    let digits = (2 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.digits$}")
}

/// A time in seconds as tables write it (`–` when absent).
pub fn seconds(v: Option<f64>) -> String {
    v.map_or("–".into(), |s| format!("{} s", sig3(s)))
}

/// A relative error as a percentage (`–` when absent).
pub fn percent(v: Option<f64>) -> String {
    v.map_or("–".into(), |e| format!("{}%", sig3(100.0 * e)))
}

/// A tick label: at most three significant figures, without trailing zeros.
pub fn tick(v: f64) -> String {
    let s = sig3(v);
    match s.split_once('e') {
        Some((m, e)) => format!("{}e{e}", trim_zeros(m)),
        None => trim_zeros(&s).to_string(),
    }
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}
