//! Work that would take minutes or gigabytes says so before it starts: an estimate from
//! the rollouts it will run (nodes × horizon, samples × horizon, per decision) and the
//! values it will hold. Rough on purpose, within a small factor; it never refuses work.

use crate::engine::params::{ControllerKind, Params};

/// Rollout steps one thread runs per second (a release build on this project's machines;
/// the cart-pole step with its trigonometry and division).
const STEPS_PER_SECOND: f64 = 25e6;
/// Bytes held per node: its value, [l, S], its coefficient, and copies on the way.
const BYTES_PER_NODE: f64 = 48.0;
/// Bytes held per random life value beyond its digits (the value, [l, S], the job).
const BYTES_PER_SAMPLE: f64 = 96.0;
/// From here on an estimate is said aloud.
const HEAVY_SECONDS: f64 = 60.0;
const HEAVY_BYTES: f64 = 2e9;

/// What a run will cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Rollout steps, all threads together.
    pub steps: f64,
    /// Peak bytes of the values held.
    pub bytes: f64,
}

impl Estimate {
    /// One curve: S at every node and at every sample.
    pub fn curve(params: &Params) -> Self {
        let nodes = nodes(params);
        let samples = params.samples as f64;
        let horizon = params.horizon as f64;
        Self {
            steps: (nodes + samples) * horizon,
            bytes: nodes * BYTES_PER_NODE + samples * (BYTES_PER_SAMPLE + horizon),
        }
    }

    /// `steps` controller steps, then the curve where they end.
    pub fn run(params: &Params, steps: usize) -> Self {
        let curve = Self::curve(params);
        let horizon = params.horizon as f64;
        let steps = steps as f64;
        let episode = match params.controller {
            ControllerKind::Exact => Self {
                steps: (steps / params.replan.max(1) as f64).ceil() * nodes(params) * horizon,
                bytes: nodes(params) * BYTES_PER_NODE,
            },
            ControllerKind::Approx => {
                let lives = f64::from(params.base()) * params.samples as f64;
                Self {
                    steps: steps * lives * horizon,
                    bytes: lives * (BYTES_PER_SAMPLE + horizon),
                }
            }
        };
        Self {
            steps: curve.steps + episode.steps,
            bytes: curve.bytes.max(episode.bytes),
        }
    }

    pub fn seconds(&self) -> f64 {
        self.steps / (STEPS_PER_SECOND * rayon::current_num_threads() as f64)
    }

    /// Whether it takes a minute or more, or gigabytes.
    pub fn is_heavy(&self) -> bool {
        self.seconds() >= HEAVY_SECONDS || self.bytes >= HEAVY_BYTES
    }

    /// "about 1.7e9 rollout steps (about 34 s on 2 threads) and 0.8 GB of memory".
    pub fn describe(&self) -> String {
        format!(
            "about {:.1e} rollout steps (about {} on {} threads) and {:.1} GB of memory",
            self.steps,
            duration(self.seconds()),
            rayon::current_num_threads(),
            self.bytes / 1e9
        )
    }
}

fn nodes(params: &Params) -> f64 {
    f64::from(params.base()).powi(params.order as i32) + 1.0
}

/// Seconds as a person says them: 34 s, 12 min, 9.3 h, 2.1 days.
fn duration(seconds: f64) -> String {
    match seconds {
        s if s < 90.0 => format!("{s:.0} s"),
        s if s < 5400.0 => format!("{:.0} min", s / 60.0),
        s if s < 172_800.0 => format!("{:.1} h", s / 3600.0),
        s => format!("{:.1} days", s / 86_400.0),
    }
}

/// The stderr line a headless run prints before heavy work; None for light work.
pub fn note(params: &Params, steps: usize) -> Option<String> {
    let estimate = Estimate::run(params, steps);
    estimate
        .is_heavy()
        .then(|| format!("note: this run needs {}", estimate.describe()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::params::Preset;

    #[test]
    fn heavy_work_is_named_and_light_work_is_not() {
        let light = Preset::ApproxPaper.params();
        assert!(note(&light, 0).is_none());
        // the half a day: order 24 at horizon 100000
        let mut huge = Preset::ApproxPaper.params();
        huge.order = 24;
        huge.horizon = 100_000;
        let estimate = Estimate::curve(&huge);
        assert!(estimate.steps > 1e12);
        assert!(estimate.seconds() > 3600.0);
        assert!(
            note(&huge, 0)
                .unwrap()
                .starts_with("note: this run needs about 1.7e12")
        );
        // ten million samples: gigabytes
        let mut many = Preset::ApproxPaper.params();
        many.samples = 10_000_000;
        assert!(Estimate::run(&many, 5).bytes > 2e9);
        assert!(note(&many, 5).is_some());
    }

    #[test]
    fn durations_read_naturally() {
        assert_eq!(duration(34.2), "34 s");
        assert_eq!(duration(720.0), "12 min");
        assert_eq!(duration(33_480.0), "9.3 h");
        assert_eq!(duration(3.0 * 86_400.0), "3.0 days");
    }
}
