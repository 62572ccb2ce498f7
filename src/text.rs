//! Numbers and values in error messages, in the page's words: a few significant digits
//! (`1e-300`, `0.3623`, `455070`, `1.40515e288`), `NaN` and `Infinity` as JavaScript writes
//! them, and a capped length, so that no message prints 300 digits or runs over a screen.

/// Longest error message, in characters (longer ones end in "…").
pub const MAX_MESSAGE_CHARS: usize = 400;

/// `v` with at most 6 significant digits, trailing zeros trimmed: fixed notation for
/// 1e-3 ≤ |v| < 1e6, exponent notation otherwise (`1e-300`, `-2.5e7`).
pub fn num(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "Infinity".into() } else { "-Infinity".into() };
    }
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if (1e-3..1e6).contains(&a) {
        // 6 significant digits in fixed notation
        let decimals = (5 - a.log10().floor() as i32).clamp(0, 8) as usize;
        let s = format!("{v:.decimals$}");
        let s = if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
        // rounding may carry into a 7th digit (999999.5 → 1000000): fall through to exponent form
        if s.trim_start_matches('-').replace('.', "").trim_start_matches('0').len() <= 6 {
            return s;
        }
    }
    let s = format!("{v:.5e}");
    match s.split_once('e') {
        Some((mant, exp)) => {
            let mant = if mant.contains('.') { mant.trim_end_matches('0').trim_end_matches('.') } else { mant };
            format!("{mant}e{exp}")
        }
        None => s,
    }
}

/// `v` as [`num`] writes it, with more significant digits (up to 17) while it would read the
/// same as one of `bounds` without being equal to it: a rejected 100.00001 against the bound 100
/// prints as `100.00001`, not `100`.
pub fn num_beside(v: f64, bounds: &[f64]) -> String {
    let s = num(v);
    if !v.is_finite() || !bounds.iter().any(|&b| b != v && num(b) == s) {
        return s;
    }
    for digits in 7..=17 {
        let t = format!("{v:.*e}", digits - 1);
        let back: f64 = t.parse().unwrap_or(v);
        if bounds.iter().all(|&b| b == v || format!("{b:.*e}", digits - 1) != t) || back == v {
            // plain notation when it is short
            let plain = format!("{back}");
            return if plain.len() <= 24 { plain } else { t };
        }
    }
    format!("{v:e}")
}

/// `[a, b]` with [`num`].
pub fn pair(a: f64, b: f64) -> String {
    format!("[{}, {}]", num(a), num(b))
}

/// `s` cut to at most `max` characters (a cut string ends in "…").
pub fn truncate(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        return s.to_string();
    }
    let mut out: String = s.chars().take(max.saturating_sub(1)).collect();
    out.push('…');
    out
}

/// A string value as quoted in a message: `"Up"`, cut to 40 characters.
pub fn quoted(s: &str) -> String {
    format!("\"{}\"", truncate(s, 40))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rejected_value_reads_unlike_its_bound() {
        assert_eq!(num(100.00001), "100");
        assert_eq!(num_beside(100.00001, &[0.001, 100.0]), "100.00001");
        assert_eq!(num_beside(1.5, &[0.001, 100.0]), "1.5");
        let t = num_beside(9.9999999e-7, &[1e-6, 100.0]);
        assert!(t != num(1e-6) && t.parse::<f64>().unwrap() == 9.9999999e-7, "{t}");
        assert_ne!(num_beside(1e-6 * (1.0 - 1e-15), &[1e-6]), num(1e-6));
    }

    #[test]
    fn few_significant_digits() {
        assert_eq!(num(1e-300), "1e-300");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(0.3623), "0.3623");
        assert_eq!(num(455069.89593223954), "455070");
        assert_eq!(num(-1.405153654851624e288), "-1.40515e288");
        assert_eq!(num(5e-324), "4.94066e-324");
        assert_eq!(num(20.0), "20");
        assert_eq!(num(-1.0), "-1");
        assert_eq!(num(1.5), "1.5");
        assert_eq!(num(0.001), "0.001");
        assert_eq!(num(999999.7), "1e6");
        assert_eq!(num(std::f64::consts::FRAC_PI_3), "1.0472");
        assert_eq!(num(f64::NAN), "NaN");
        assert_eq!(num(f64::NEG_INFINITY), "-Infinity");
        assert_eq!(num(-0.0), "0");
        for v in [1e-300, 3.7e-7, 0.36934, 12345.678, 9.99999e5, 1e6, 7.5e15, f64::MAX, f64::MIN_POSITIVE] {
            let s = num(v);
            let digits = s.split('e').next().unwrap().chars().filter(|c| c.is_ascii_digit()).collect::<String>();
            assert!(digits.trim_start_matches('0').len() <= 6, "{v}: {s}");
            let back: f64 = s.parse().unwrap();
            assert!((back - v).abs() <= 5e-6 * v.abs(), "{v}: {s}");
        }
    }

    #[test]
    fn truncation() {
        assert_eq!(truncate("abcdef", 4), "abc…");
        assert_eq!(truncate("abc", 4), "abc");
        assert_eq!(quoted("Up"), "\"Up\"");
    }
}
