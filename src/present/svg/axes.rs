//! A chart's axes: bounds safe to draw, where the ticks go (whole numbers on a whole-number
//! axis, the limits in place of the round numbers beside them) and how they are labelled.

use super::style::number;
use crate::present::dashes::DashedSvg;
use crate::present::figure::{self, Panel};
use plotters::prelude::*;

/// Tick labels: short numbers, and a zero that rounding left as 1e-17 shown as 0.
pub(super) fn tick_format(bounds: [f64; 2]) -> impl Fn(&f64) -> String {
    let span = (bounds[1] - bounds[0]).abs();
    move |v: &f64| {
        if v.abs() <= span * 1e-9 {
            "0".into()
        } else {
            number(*v)
        }
    }
}

/// Axis bounds safe to draw: finite and of positive width.
pub(super) fn range(bounds: [f64; 2]) -> std::ops::Range<f64> {
    let [lo, hi] = bounds;
    if !lo.is_finite() || !hi.is_finite() {
        return 0.0..1.0;
    }
    if hi > lo {
        lo..hi
    } else {
        let room = 0.5 * lo.abs().max(1e-9);
        (lo - room)..(hi + room)
    }
}

/// Whether every value a panel draws along coordinate `i` (0 for x, 1 for y) is a whole
/// number: a state index, an order, a step. Such an axis is ticked at whole numbers only.
pub(super) fn integral(panel: &Panel, i: usize) -> bool {
    let whole = |v: f64| v.fract() == 0.0;
    let cells = panel.heatmap.as_ref().map_or(&[][..], |h| match i {
        0 => &h.x[..],
        _ => &h.y[..],
    });
    let mut values = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(move |p| p[i]))
        .chain(cells.iter().copied())
        .peekable();
    values.peek().is_some() && values.all(whole)
}

/// An axis' ticks: plotters' own round numbers (at most `most`), whole numbers only on an
/// `integral` axis, and each of `limits` inside the range in place of the round ticks
/// crowding it.
pub(super) fn ticks(
    range: std::ops::Range<f64>,
    most: usize,
    integral: bool,
    limits: &[f64],
) -> Vec<f64> {
    use plotters::coord::ranged1d::Ranged;
    use plotters::coord::types::RangedCoordf64;
    let coord: RangedCoordf64 = range.clone().into();
    let whole = |keys: &Vec<f64>| keys.iter().all(|v| v.fract() == 0.0);
    // fewer ticks until plotters' round step is a whole one
    let mut keys = coord.key_points(most);
    let mut budget = most;
    while integral && !whole(&keys) && budget > 1 {
        budget -= 1;
        keys = coord.key_points(budget);
    }
    if integral {
        keys.retain(|v| v.fract() == 0.0);
    }
    figure::with_limits(keys, limits, [range.start, range.end])
}

pub(super) type Chart<'a, 'b> = ChartContext<'a, DashedSvg<'b>, Cartesian2d<Ticked, Ticked>>;

/// A chart coordinate: plotters' own linear map, ticked where [`ticks`] says.
pub(super) struct Ticked {
    linear: plotters::coord::types::RangedCoordf64,
    keys: Vec<f64>,
}

impl Ticked {
    pub(super) fn new(range: std::ops::Range<f64>, keys: Vec<f64>) -> Self {
        Self {
            linear: range.into(),
            keys,
        }
    }
}

impl plotters::coord::ranged1d::Ranged for Ticked {
    // the labels come from the panel's own formatter (tick_format)
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // light grid lines are not drawn: only the ticks
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.keys.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_number_axes_tick_whole_numbers() {
        // the order axis of the dp figure from order 1 to 3, padded: no 1.5 or 2.5
        for hi in [2.0, 3.0, 3.1, 4.0, 12.0] {
            let keys = ticks(0.9..hi, 11, true, &[]);
            assert!(!keys.is_empty(), "{keys:?}");
            assert!(keys.iter().all(|k| k.fract() == 0.0), "{keys:?}");
        }
        // a continuous axis keeps plotters' round numbers
        assert!(ticks(0.0..1.0, 11, false, &[]).contains(&0.5));
    }

    #[test]
    fn limits_are_ticked_in_place_of_the_round_numbers_beside_them() {
        let keys = ticks(-2.64..2.64, 5, false, &[2.4, -2.4]);
        assert!(keys.contains(&2.4) && keys.contains(&-2.4), "{keys:?}");
        assert!(!keys.contains(&2.0) && !keys.contains(&-2.0), "{keys:?}");
        // a limit outside the range adds no tick
        assert!(!ticks(0.0..1.0, 5, false, &[3.0]).contains(&3.0));
    }

    #[test]
    fn bad_bounds_become_drawable() {
        assert_eq!(range([f64::NAN, 1.0]), 0.0..1.0);
        let r = range([2.0, 2.0]);
        assert!(r.start < 2.0 && r.end > 2.0);
    }
}
