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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_numbers_stay_short_and_exact() {
        for v in [
            0.0,
            0.05,
            1.0,
            1234.5,
            1e-20,
            6.02e23,
            0.1 + 0.2,
            -3.5e-7,
            4.0269198444479607e-7,
        ] {
            let s = csv_number(v);
            assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        assert_eq!(csv_number(0.05), "0.05");
        assert_eq!(csv_number(1e-20), "1e-20");
    }

    #[test]
    fn three_significant_figures() {
        assert_eq!(sig3(0.012345), "0.0123");
        assert_eq!(sig3(1.2345), "1.23");
        assert_eq!(sig3(123.45), "123");
        assert_eq!(sig3(1234.5), "1234");
        assert_eq!(sig3(0.0001234), "1.23e-4");
        assert_eq!(percent(Some(0.01234)), "1.23%");
        assert_eq!(seconds(None), "–");
        assert_eq!(tick(20.0), "20");
        assert_eq!(tick(0.05), "0.05");
        assert_eq!(tick(2e-4), "2e-4");
    }
}
