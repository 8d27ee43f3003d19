//! Axes: where ticks go and how they are labelled, and bounds with room to read.

use super::num;

pub(super) fn nice_step(raw: f64) -> f64 {
    let exp = raw.log10().floor();
    let base = 10f64.powf(exp);
    let f = raw / base;
    let nice = if f <= 1.0 {
        1.0
    } else if f <= 2.0 {
        2.0
    } else if f <= 2.5 {
        2.5
    } else if f <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * base
}

/// Round values inside `bounds` at a nice step, at most `max_ticks` of them, labelled
/// with as many decimals as the step needs. Each is drawn at its exact position.
pub fn ticks(bounds: [f64; 2], max_ticks: usize) -> Vec<(f64, String)> {
    let [lo, hi] = bounds;
    let max_ticks = max_ticks.max(2);
    if hi <= lo || !lo.is_finite() || !hi.is_finite() {
        return vec![(lo, num(lo, 4))];
    }
    let mut step = nice_step((hi - lo) / (max_ticks - 1) as f64);
    loop {
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        if last - first < max_ticks as i64 {
            let magnitude = step.log10().floor();
            let mantissa = step / 10f64.powf(magnitude);
            let decimals = (-magnitude).max(0.0) as usize
                + usize::from((mantissa - 2.5).abs() < 1e-9 && magnitude <= 0.0);
            let decimals = decimals.min(16);
            return (first..=last)
                .map(|k| {
                    let v = k as f64 * step;
                    (v, format!("{:.decimals$}", if k == 0 { 0.0 } else { v }))
                })
                .collect();
        }
        step = nice_step(step * 1.01);
    }
}

/// `ticks` with each of `limits` inside `bounds` ticked at its own value (the ±2.4 m a
/// trajectory is held to), in place of the round ticks crowding it.
pub(super) fn with_limits(
    ticks: Vec<(f64, String)>,
    limits: &[f64],
    bounds: [f64; 2],
) -> Vec<(f64, String)> {
    let keys = ticks.iter().map(|(v, _)| *v).collect();
    crate::present::figure::with_limits(keys, limits, bounds)
        .into_iter()
        .map(|v| {
            let label = ticks.iter().find(|(t, _)| *t == v).map(|(_, l)| l.clone());
            (v, label.unwrap_or_else(|| num(v, 4)))
        })
        .collect()
}

/// Ticks at multiples of a power of two inside `bounds` (life values are dyadic: 1/4, 3/8),
/// labelled exactly.
pub fn dyadic_ticks(bounds: [f64; 2], max_ticks: usize) -> Vec<(f64, String)> {
    let [lo, hi] = bounds;
    if hi <= lo || !lo.is_finite() || !hi.is_finite() {
        return vec![(lo, num(lo, 4))];
    }
    let mut k = ((max_ticks.max(2) - 1) as f64 / (hi - lo)).log2().floor() as i32;
    loop {
        let step = (-f64::from(k)).exp2();
        let first = (lo / step - 1e-9).ceil() as i64;
        let last = (hi / step + 1e-9).floor() as i64;
        if last - first < max_ticks.max(2) as i64 {
            let decimals = k.max(0) as usize;
            return (first..=last)
                .map(|i| {
                    let v = i as f64 * step;
                    let text = format!("{v:.decimals$}");
                    // 0.50 reads better as 0.5; exact digits kept otherwise
                    let text = if text.contains('.') {
                        text.trim_end_matches('0').trim_end_matches('.').to_string()
                    } else {
                        text
                    };
                    (v, text)
                })
                .collect();
        }
        k -= 1;
    }
}

/// Bounds with room to read: a (nearly) flat range, e.g. S = 0 everywhere at a terminated
/// state, gets a unit either side instead of ticks in the tenth decimal.
pub(super) fn readable(bounds: [f64; 2]) -> [f64; 2] {
    let [lo, hi] = bounds;
    let mid = (lo + hi) / 2.0;
    if hi - lo < 1e-9 * mid.abs().max(1.0) {
        [mid - 1.0, mid + 1.0]
    } else {
        bounds
    }
}

/// How a plot's axis is drawn: its bounds and its labelled ticks.
pub(super) struct AxisSpec {
    pub(super) bounds: [f64; 2],
    pub(super) ticks: Vec<(f64, String)>,
}

/// Integer ticks (levels j) inside `bounds`, at a step of 1, 2, 5, 10...
pub(super) fn integer_ticks(bounds: [f64; 2], max_ticks: usize) -> Vec<(f64, String)> {
    let [lo, hi] = bounds;
    let mut step = 1i64;
    let mut k = 0;
    loop {
        let first = (lo / step as f64).ceil() as i64;
        let last = (hi / step as f64).floor() as i64;
        if last - first < max_ticks.max(2) as i64 {
            return (first..=last)
                .map(|i| ((i * step) as f64, (i * step).to_string()))
                .collect();
        }
        step = [2, 5, 10][k % 3] * 10i64.pow((k / 3) as u32);
        k += 1;
    }
}
