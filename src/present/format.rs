//! Numbers as text, for every medium: a few significant digits without trailing zeros, and
//! an exponent only far from everyday magnitudes. The screen and the figures differ only in
//! where "far" starts and in what stands for a number that is not finite, so each has a
//! [`Style`] rather than a formatter of its own.

/// How one medium writes numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Style {
    /// The decimal exponents written in plain digits: `10^lo <= |v| < 10^(hi + 1)`.
    pub plain: (i32, i32),
    /// What stands for NaN and the infinities (None: Rust's own `NaN`, `inf`, `-inf`).
    pub not_finite: Option<&'static str>,
}

/// The terminal: plain digits from 0.0001 to below 10 million, where a reward of 500 or an
/// S of -0.0003 reads better without an exponent.
pub const SCREEN: Style = Style {
    plain: (-4, 6),
    not_finite: None,
};

/// Figures (SVG): plain digits from 0.001 to below 100 000, so labels stay short.
pub const FIGURE: Style = Style {
    plain: (-3, 4),
    not_finite: Some("–"),
};

/// `v` in at most `significant` digits, trailing zeros dropped, in exponent form outside
/// the style's plain range (with `significant` digits too).
pub fn number(v: f64, significant: usize, style: Style) -> String {
    if !v.is_finite() {
        return style
            .not_finite
            .map_or_else(|| v.to_string(), str::to_string);
    }
    if v == 0.0 {
        return "0".into();
    }
    let magnitude = v.abs().log10().floor() as i32;
    let (lo, hi) = style.plain;
    if !(lo..=hi).contains(&magnitude) {
        return format!("{v:.*e}", significant.saturating_sub(1));
    }
    let decimals = (significant as i32 - 1 - magnitude).max(0) as usize;
    let text = format!("{v:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text == "-0" { "0".into() } else { text }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_digits_then_exponents_where_each_medium_wants_them() {
        assert_eq!(number(-4.72512345, 6, SCREEN), "-4.72512");
        assert_eq!(number(0.5, 4, FIGURE), "0.5");
        assert_eq!(number(200.0, 4, FIGURE), "200");
        assert_eq!(number(0.0004, 4, SCREEN), "0.0004");
        assert_eq!(number(0.0004, 4, FIGURE), "4.000e-4");
        assert_eq!(number(123456.0, 4, SCREEN), "123456");
        assert_eq!(number(123456.0, 4, FIGURE), "1.235e5");
        assert_eq!(number(1.5e7, 3, SCREEN), "1.50e7");
        assert_eq!(number(f64::NAN, 4, SCREEN), "NaN");
        assert_eq!(number(f64::NEG_INFINITY, 4, FIGURE), "–");
        assert_eq!(number(-0.0, 4, FIGURE), "0");
    }
}
