//! The lens on [0, 1]: zoom, window and the l cursor, and what the cursor reads.

use super::{App, CURSOR_STEPS, MAX_FINE_ORDER, MAX_SHOWN_DIGITS};
use crate::engine::life::Life;
use crate::engine::params::largest_order;
use crate::present::figure::Window;

impl App {
    /// The level whose nodes fill the window: as many nodes in it as the order gives [0, 1].
    pub fn fine_order(&self) -> u32 {
        (self.params.order + self.lens.zoom).min(self.max_fine_order())
    }

    /// The deepest level the zoom reaches for this action set.
    fn max_fine_order(&self) -> u32 {
        largest_order(self.params.base(), MAX_FINE_ORDER)
    }

    /// M^zoom: how much the window is magnified.
    pub fn magnification(&self) -> u64 {
        u64::from(self.params.base()).pow(self.lens.zoom)
    }

    pub(super) fn move_cursor(&mut self, dir: f64) {
        let width = self.lens.window.hi - self.lens.window.lo;
        let step = width / CURSOR_STEPS;
        // snap to the window's grid so the shown l stays a short dyadic number
        let k = ((self.lens.cursor - self.lens.window.lo) / step).round() + dir;
        self.lens.cursor =
            (self.lens.window.lo + k * step).clamp(self.lens.window.lo, self.lens.window.hi);
    }

    pub(super) fn zoom_in(&mut self) {
        let deepest = self.max_fine_order();
        if self.params.order + self.lens.zoom >= deepest {
            self.complain(format!("zoom: at the deepest level ({deepest})"));
            return;
        }
        self.lens.zoom += 1;
        self.set_window();
        self.request_fine();
        self.say(format!(
            "zoom ×{} · level {} nodes",
            self.magnification(),
            self.fine_order()
        ));
    }

    pub(super) fn zoom_out(&mut self) {
        if self.lens.zoom == 0 {
            self.complain("zoom: already the whole of [0, 1]");
            return;
        }
        self.lens.zoom -= 1;
        self.set_window();
        self.request_fine();
        self.say(if self.lens.zoom == 0 {
            "zoom: all of [0, 1]".to_string()
        } else {
            format!("zoom ×{}", self.magnification())
        });
    }

    /// The window M^-zoom wide around the cursor, kept inside [0, 1] and on the grid of its
    /// own width / M (so its ends are short M-adic numbers).
    fn set_window(&mut self) {
        let width = 1.0 / self.magnification() as f64;
        let grid = width / f64::from(self.params.base());
        let lo = ((self.lens.cursor - width / 2.0) / grid).round() * grid;
        let lo = lo.clamp(0.0, 1.0 - width);
        self.lens.window = Window { lo, hi: lo + width };
        self.lens.cursor = self
            .lens
            .cursor
            .clamp(self.lens.window.lo, self.lens.window.hi);
    }

    /// Puts the l cursor on l*, the certified search's minimiser, moving the window to it
    /// where it lies outside.
    pub(super) fn cursor_to_min(&mut self) {
        let Some(view) = &self.chart.searched else {
            self.complain("min S: the search has not answered yet");
            return;
        };
        let (l, value, certified) = (view.min.l, view.min.value, view.min.certified);
        self.lens.cursor = l;
        if !self.lens.window.contains(l) {
            self.set_window();
            self.request_fine();
        }
        self.say(format!(
            "cursor at l* {l}: S {value}{}",
            if certified {
                ", certified"
            } else {
                ", the best life found (not certified)"
            }
        ));
    }

    /// Puts the l cursor on `l`, kept in the window (a click on the chart).
    pub fn set_cursor_at(&mut self, l: f64) {
        if l.is_finite() {
            self.lens.cursor = l.clamp(self.lens.window.lo, self.lens.window.hi);
        }
    }

    /// S at the cursor from the finest expansion at hand: the zoomed window's nodes
    /// (linear between them: the finer expansion) or else the curve's own. With its order.
    pub fn cursor_value(&self) -> Option<(f64, u32)> {
        let l = self.lens.cursor;
        if let Some(fine) = &self.chart.fine_shown.fine
            && let (Some(first), Some(last)) = (fine.nodes.first(), fine.nodes.last())
            && (first[0]..=last[0]).contains(&l)
        {
            let i = fine.nodes.partition_point(|p| p[0] <= l).max(1);
            let value = match fine.nodes.get(i) {
                Some(b) => {
                    let a = fine.nodes[i - 1];
                    a[1] + (b[1] - a[1]) * (l - a[0]) / (b[0] - a[0])
                }
                None => last[1],
            };
            return Some((value, fine.order));
        }
        let (curve, params) = self.chart.shown.curve.as_ref()?;
        Some((curve.faber.eval(l), params.order))
    }

    /// The first digits of the cursor's l (as many as the finest level shown has).
    pub fn cursor_digits(&self) -> Vec<u8> {
        let m = self.params.base();
        let n = ((self.params.order + self.lens.zoom) as usize).min(MAX_SHOWN_DIGITS);
        if !m.is_power_of_two() {
            // l = k / M^n is not exact in an f64: a cursor on a node (within rounding) reads
            // that node's digits, not those of the f64 just below it
            let n = n.min(largest_order(m, 50) as usize);
            let count = u64::from(m).pow(n as u32);
            let scaled = self.lens.cursor * count as f64;
            if (scaled - scaled.round()).abs() < 1e-6 {
                let k = (scaled.round().max(0.0) as u64).min(count);
                return Life::node(m, k, n as u32).prefix(n);
            }
        }
        Life::from_f64(m, self.lens.cursor, n).prefix(n)
    }
}
