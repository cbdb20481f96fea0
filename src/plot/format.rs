//! Short, human-readable number formatting for figure labels.
//!
//! Two flavours exist because the inputs differ: axis ticks are "nice"
//! numbers (1-2-5 multiples, decades) that only need float noise removed,
//! while scale-bar values are arbitrary data values that must be rounded to a
//! few significant digits to stay short.

/// Formats an axis tick value as briefly as possible: `0`, `0.5`, `10`,
/// `1500`, `1e4`, `2.5e-3`.
///
/// Decimal notation is used for magnitudes in [0.01, 10000); anything else
/// uses a bare exponent (`1e4`, not `1e+04`) to keep tick labels narrow.
/// Up to six significant digits are kept, which removes accumulated float
/// noise such as `0.30000000000000004`.
pub fn format_tick(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".to_string();
    }
    let exp = v.abs().log10().floor() as i32;
    if (-2..4).contains(&exp) {
        let decimals = (5 - exp).max(0) as usize;
        trim_fraction(&format!("{v:.decimals$}")).to_string()
    } else {
        let sci = format!("{v:.5e}");
        match sci.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim_fraction(mantissa)),
            None => sci,
        }
    }
}

/// Formats an arbitrary value with three significant digits in the style of
/// C's `%.3g`: `0.0012`, `0.5`, `123`, `1.5e-05`, `1.23e+04`.
///
/// Used for colour-bar labels, where values are data extremes rather than
/// round numbers, so precision must be bounded explicitly.
pub fn format_compact(v: f64) -> String {
    const SIG: i32 = 3;
    if !v.is_finite() {
        return format!("{v}");
    }
    if v == 0.0 {
        return "0".to_string();
    }
    // Round to SIG digits first: the exponent after rounding decides the style.
    let sci = format!("{:.*e}", (SIG - 1) as usize, v);
    let Some((mantissa, exponent)) = sci.split_once('e') else {
        return sci;
    };
    let Ok(exp) = exponent.parse::<i32>() else {
        return sci;
    };
    if (-4..SIG).contains(&exp) {
        let decimals = (SIG - 1 - exp).max(0) as usize;
        trim_fraction(&format!("{v:.decimals$}")).to_string()
    } else {
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", trim_fraction(mantissa), exp.abs())
    }
}

/// Drops trailing zeros of a decimal fraction, and the point if nothing is left.
fn trim_fraction(s: &str) -> &str {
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
    fn tick_labels_are_short() {
        let cases = [
            (0.0, "0"),
            (-0.0, "0"),
            (0.5, "0.5"),
            (10.0, "10"),
            (1500.0, "1500"),
            (1e4, "1e4"),
            (2.5e-3, "2.5e-3"),
            (0.01, "0.01"),
            (-0.25, "-0.25"),
            (0.1 + 0.2, "0.3"),
            (1e-12, "1e-12"),
            (-3e7, "-3e7"),
            (123.456, "123.456"),
            (9999.0, "9999"),
        ];
        for (v, want) in cases {
            assert_eq!(format_tick(v), want, "format_tick({v})");
        }
    }

    #[test]
    fn compact_labels_follow_percent_g() {
        let cases = [
            (0.0, "0"),
            (0.0012, "0.0012"),
            (1.5e-5, "1.5e-05"),
            (0.5, "0.5"),
            (123.0, "123"),
            (12345.0, "1.23e+04"),
            (-0.000_123_456, "-0.000123"),
            (999.7, "1e+03"),
            (1.0 / 3.0, "0.333"),
            (-2.0, "-2"),
        ];
        for (v, want) in cases {
            assert_eq!(format_compact(v), want, "format_compact({v})");
        }
    }

    #[test]
    fn non_finite_values_do_not_panic() {
        assert_eq!(format_tick(f64::NAN), "NaN");
        assert_eq!(format_tick(f64::INFINITY), "inf");
        assert_eq!(format_compact(f64::NEG_INFINITY), "-inf");
        assert_eq!(format_tick(f64::MAX), "1.79769e308");
        assert_eq!(format_compact(f64::MIN_POSITIVE), "2.23e-308");
    }
}
