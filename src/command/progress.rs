//! A progress bar on stderr for long headless runs: drawn only when stderr is a terminal,
//! and only once the run has taken a second, so quick runs and pipes see nothing.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How long a run goes before its bar appears.
const DELAY: Duration = Duration::from_secs(1);

pub struct Progress {
    bar: Option<ProgressBar>,
    start: Instant,
    shown: AtomicBool,
}

impl Progress {
    /// A bar counting `unit` (e.g. "cells", "steps"); hidden unless stderr is a terminal.
    pub fn new(unit: &str) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
            let template =
                format!("{{bar:40}} {{pos}}/{{len}} {unit} · {{elapsed}} · ETA {{mean_eta}}");
            if let Ok(style) = ProgressStyle::with_template(&template) {
                bar.set_style(style.progress_chars("█▌ ").with_key("mean_eta", mean_eta));
            }
            bar
        });
        Self {
            bar,
            start: Instant::now(),
            shown: AtomicBool::new(false),
        }
    }

    /// `done` of `total`; callable from any thread.
    pub fn update(&self, done: usize, total: usize) {
        let Some(bar) = &self.bar else {
            return;
        };
        if bar.length() != Some(total as u64) {
            bar.set_length(total as u64);
        }
        bar.set_position(done as u64);
        if self.start.elapsed() >= DELAY && !self.shown.swap(true, Ordering::Relaxed) {
            bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    }

    /// Removes the bar (before the result or an error is printed).
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// The time left at the run's mean rate so far: indicatif's own `{eta}` follows the last
/// few updates, and a basin map's cells differ by hundreds of times in cost (an episode
/// failing at once, one balancing 500 steps), so it said 1 s with 6 s to go.
fn mean_eta(state: &ProgressState, out: &mut dyn std::fmt::Write) {
    let _ = write!(
        out,
        "{}",
        eta_text(state.elapsed(), state.pos(), state.len())
    );
}

/// `elapsed` for `done` of `total`: what the rest takes at the same mean rate, as `4s`,
/// `2m05s` (`-` before anything is done).
fn eta_text(elapsed: Duration, done: u64, total: Option<u64>) -> String {
    let Some(total) = total.filter(|_| done > 0) else {
        return "-".into();
    };
    let left = elapsed.as_secs_f64() * total.saturating_sub(done) as f64 / done as f64;
    let secs = left.ceil() as u64;
    if secs < 60 {
        format!("{secs}s")
    } else {
        format!("{}m{:02}s", secs / 60, secs % 60)
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_eta_is_the_mean_rate_over_the_whole_run() {
        // 299 of 450 cells in 12 s: 151 more at 12/299 s each
        assert_eq!(eta_text(Duration::from_secs(12), 299, Some(450)), "7s");
        assert_eq!(eta_text(Duration::from_secs(100), 10, Some(30)), "3m20s");
        assert_eq!(eta_text(Duration::from_secs(5), 0, Some(30)), "-");
        assert_eq!(eta_text(Duration::from_secs(5), 30, Some(30)), "0s");
    }
}
