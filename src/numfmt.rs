//! Deterministic, platform-independent number formatting for reports and snapshots
//! (Rust's float formatting is exact and does not depend on the C library or locale).

/// `x` rounded to `digits` significant digits, in plain or scientific notation.
pub fn sig(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return if x.is_nan() {
            "NaN".into()
        } else if x > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    if x == 0.0 {
        return "0".into();
    }
    let digits = digits.max(1);
    let exponent = x.abs().log10().floor() as i32;
    if (-4..7).contains(&exponent) {
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        let s = format!("{x:.decimals$}");
        // Rounding may carry to the next power of ten; re-round once if so.
        if s.trim_start_matches('-')
            .replace('.', "")
            .trim_start_matches('0')
            .len()
            > digits
            && decimals > 0
        {
            let d = decimals - 1;
            return format!("{x:.d$}");
        }
        s
    } else {
        format!("{:.*e}", digits - 1, x)
    }
}

/// A percentage with two decimals, e.g. `-0.70 %`.
pub fn percent(fraction: f64) -> String {
    if fraction.is_finite() {
        format!("{:.2} %", fraction * 100.0)
    } else {
        "—".into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(sig(2747.31, 4), "2747");
        assert_eq!(sig(0.0123456, 3), "0.0123");
        assert_eq!(sig(-1.5e-9, 3), "-1.50e-9");
        assert_eq!(sig(9.9996, 4), "10.00");
        assert_eq!(sig(0.0, 4), "0");
        assert_eq!(sig(1.0e7, 3), "1.00e7");
    }
}
