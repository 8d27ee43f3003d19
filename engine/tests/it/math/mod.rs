//! The numerical building blocks against independent references: the Faber–Schauder
//! expansion, the polynomial fit and its minimum, life values, thread-count determinism
//! and the real arithmetic's fast paths. Here the models and states they share.

mod determinism;
mod faber;
mod life;
mod poly;
mod real;

use scorelife_engine::cost::{Cost, PAPER_Q};
use scorelife_engine::score::ScoreLife;
use scorelife_engine::systems::cartpole::{CartPole, State};

fn quadratic() -> ScoreLife<CartPole> {
    ScoreLife::new(Cost::Quadratic { q: PAPER_Q }, 0.5, 100)
}

fn alive() -> ScoreLife<CartPole> {
    ScoreLife::new(Cost::Alive, 0.8, 200)
}

/// A few states: two gymnasium resets, a moving one, and one close to falling (the alive
/// cost then has many distinct values).
fn states() -> Vec<State> {
    vec![
        CartPole::reset(0),
        CartPole::reset(7),
        [0.3, -0.8, 0.05, 0.6],
        [-0.1, 0.4, 0.18, 1.2],
    ]
}

fn models() -> Vec<ScoreLife<CartPole>> {
    vec![quadratic(), alive()]
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

/// 2^e for a normal exponent, built from its bits.
fn pow2(e: i32) -> f64 {
    assert!((-1022..=1023).contains(&e));
    f64::from_bits(((e + 1023) as u64) << 52)
}
