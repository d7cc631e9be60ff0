//! The report's tables as text: Markdown rows, fixed decimals, and significant digits in the
//! style of C's and Python's `%g` (the format the figure scripts wrote before this module,
//! so that the tables regenerate byte for byte).

/// `x` to `digits` significant digits, `%g` style (also the repose tables', spec/repose.md): fixed notation when the decimal
/// exponent e of the rounded value satisfies −4 ≤ e < digits, else `d.ddde±XX`; trailing
/// zeros of the fraction (and a bare point) removed. Rounding is Rust's correctly rounded
/// `{:e}`, the same as C's and Python's on IEEE doubles.
pub fn significant(x: f64, digits: usize) -> String {
    let digits = digits.max(1);
    if !x.is_finite() {
        let word = if x.is_nan() {
            "nan"
        } else if x > 0.0 {
            "inf"
        } else {
            "-inf"
        };
        return word.to_string();
    }
    let sci = format!("{:.*e}", digits - 1, x);
    let (mantissa, exponent) = sci.split_once('e').expect("{:e} always writes an exponent");
    let e: i32 = exponent.parse().expect("{:e} writes an integer exponent");
    if -4 <= e && e < digits as i32 {
        let decimals = (digits as i32 - 1 - e) as usize;
        trim_fraction(&format!("{x:.decimals$}")).to_string()
    } else {
        let sign = if e < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", trim_fraction(mantissa), e.abs())
    }
}

/// `s` without the trailing zeros of its fraction, and without the point if nothing is left
/// after it.
fn trim_fraction(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

/// The cell written where a value is missing.
pub const MISSING: &str = "—";

/// A Markdown table: the head, the `|---|` line, then a line per row.
pub fn markdown_table(header: &[String], rows: &[Vec<String>]) -> String {
    let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
    let mut out = line(header) + "|" + &"---|".repeat(header.len()) + "\n";
    for row in rows {
        out.push_str(&line(row));
    }
    out
}

/// `x` with `decimals` digits after the point (correctly rounded).
pub fn fixed(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}")
}

/// `m ± c (n)` with `decimals` fixed decimals, `m (n)` without a half-width (one run).
pub fn mean_ci_n(mean: f64, ci95: Option<f64>, n: usize, decimals: usize) -> String {
    match ci95 {
        Some(c) => format!("{} ± {} ({n})", fixed(mean, decimals), fixed(c, decimals)),
        None => format!("{} ({n})", fixed(mean, decimals)),
    }
}

/// `x` rounded to `decimals` decimals as `round(x · 10^d) / 10^d` (half away from zero),
/// written in the shortest form that reads back the same double, trailing zeros dropped:
/// jq's `. * 1e4 | round / 1e4` and its number printing, which the figure scripts used.
pub fn rounded(x: f64, decimals: i32) -> String {
    let k = 10f64.powi(decimals);
    format!("{}", (x * k).round() / k)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Python's `format(x, ".Ng")` of each value, printed by Python 3.11 on this machine.
    #[test]
    fn significant_matches_percent_g() {
        let cases: &[(f64, usize, &str)] = &[
            (0.8383_f64, 4, "0.8383"),
            (0.050_735, 2, "0.051"),
            (0.847_04, 4, "0.847"),
            (1.0612, 4, "1.061"),
            (0.044_18, 4, "0.04418"),
            (0.003_71, 2, "0.0037"),
            (0.000_012_34, 2, "1.2e-05"),
            (123_456.0, 4, "1.235e+05"),
            (1234.0, 4, "1234"),
            (1.0, 4, "1"),
            (0.0, 4, "0"),
            (-0.2224, 2, "-0.22"),
            (9.9996, 4, "10"),
            (0.000_1, 3, "0.0001"),
            (23.0, 6, "23"),
            (24.5, 6, "24.5"),
            (-0.0, 6, "-0"),
            (1e-5, 6, "1e-05"),
            (1.5e-4, 6, "0.00015"),
            (123_456.0, 6, "123456"),
            (1_234_567.0, 6, "1.23457e+06"),
            (999_999.5, 6, "1e+06"),
            (0.1 + 0.2, 6, "0.3"),
            (0.003_512, 2, "0.0035"),
            (0.0115, 2, "0.011"),
            (150.0, 2, "1.5e+02"),
            (f64::NAN, 4, "nan"),
            (f64::NEG_INFINITY, 4, "-inf"),
        ];
        for &(x, n, want) in cases {
            assert_eq!(significant(x, n), want, "{x} to {n} significant digits");
        }
    }

    #[test]
    fn markdown_tables_have_a_head_a_rule_and_rows() {
        let t = markdown_table(&["a".into(), "b".into()], &[vec!["1".into(), "2".into()]]);
        assert_eq!(t, "| a | b |\n|---|---|\n| 1 | 2 |\n");
    }

    /// jq 1.6's `. * k | round / k` of each value, printed by jq on this machine
    /// (`jq -n '18.157499116297725 | . * 100 | round / 100'` and so on).
    #[test]
    fn rounded_matches_jq() {
        assert_eq!(rounded(18.157499116297725, 2), "18.16");
        assert_eq!(rounded(5.999, 1), "6");
        assert_eq!(rounded(7.20424666985174, 2), "7.2");
        assert_eq!(rounded(0.75284, 4), "0.7528");
        assert_eq!(rounded(-2.5, 0), "-3");
        assert_eq!(rounded(1.2345, 3), "1.235");
    }

    #[test]
    fn mean_ci_n_writes_the_interval_only_with_one() {
        assert_eq!(
            mean_ci_n(0.09094, Some(0.00479), 3, 4),
            "0.0909 ± 0.0048 (3)"
        );
        assert_eq!(mean_ci_n(0.0114, None, 1, 4), "0.0114 (1)");
    }

    #[test]
    fn fixed_rounds_to_the_decimals() {
        // Python's f"{x:.Nf}": 1.0995 is 1.09949999… in binary, and exact ties go to even.
        assert_eq!(fixed(1.0995, 3), "1.099");
        assert_eq!(fixed(0.5, 0), "0");
        assert_eq!(fixed(2.5, 0), "2");
        assert_eq!(fixed(764.6, 0), "765");
    }
}
