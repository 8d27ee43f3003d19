//! The certified minimum of S against exhaustive enumeration on every system: the bracket
//! holds the true minimum, the best value is a lone rollout's bits, the lower bound of a
//! prefix is below every value under it bit for bit, dominance changes nothing but the
//! work, threads change nothing at all, and on the finite systems the minimum is the
//! horizon's dynamic-programming optimum.

use crate::common::rng;
use rand_core::Rng;
use scorelife_engine::bound::{ScoreMin, Search};
use scorelife_engine::cost::{Cost, PAPER_Q};
use scorelife_engine::dp;
use scorelife_engine::life::Life;
use scorelife_engine::score::ScoreLife;
use scorelife_engine::system::System;
use scorelife_engine::systems::acrobot::Acrobot;
use scorelife_engine::systems::cartpole::{self, CartPole};
use scorelife_engine::systems::mountaincar::MountainCar;
use scorelife_engine::systems::pendulum::{self, Pendulum};
use scorelife_engine::systems::{cliffwalking, taxi};

/// The longest horizon whose M^H sequences number at most 2^16.
fn enumerable_horizon(m: u8) -> usize {
    (1..)
        .take_while(|&h| u64::from(m).pow(h) <= 1 << 16)
        .last()
        .unwrap_or(1) as usize
}

/// A search certain to finish: a budget beyond the M^H prefixes there are.
fn generous(tolerance: f64) -> Search {
    Search::new(tolerance, 1 << 24)
}

/// Checks the search on `model` (its horizon cut to an enumerable one) from each state.
pub fn check_against_enumeration<S: System>(model: ScoreLife<S>, states: &[S::State]) {
    let m = model.actions();
    let model = model.with_horizon(enumerable_horizon(m));
    let h = model.horizon;
    let mut noise = rng(77);
    for state in states {
        // the M^H nodes of order H are every H-digit sequence (then zeros, which S no
        // longer reads); the last node, M - 1 forever, is the sequence of M - 1s
        let values = model.node_values(state, h as u32);
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let tolerance = 1e-9;
        let found = model.min_score(state, generous(tolerance));
        let what = format!(
            "{} from {state:?}: {found:?}, min {min}",
            model.system.spec().id
        );
        assert!(found.certified, "{what}");
        assert!(found.lower <= min && min <= found.upper, "{what}");
        assert!(found.upper - min <= tolerance, "{what}");
        assert_eq!(found.value, found.upper);
        // the value is the lone rollout's bits at the digits reported
        let life = Life::new(m, &found.digits, 0);
        assert_eq!(
            model.score(&life, state).to_bits(),
            found.upper.to_bits(),
            "{what}"
        );
        assert_eq!(found.l, life.value());
        // with a tolerance below every gap both searches, with and without dominance, end
        // on the minimum itself
        let tight = generous(f64::MIN_POSITIVE);
        let plain = Search {
            dominance: false,
            ..tight
        };
        let (a, b) = (model.min_score(state, tight), model.min_score(state, plain));
        for r in [&a, &b] {
            assert!(r.certified, "{what}: {r:?}");
            assert_eq!(r.upper.to_bits(), min.to_bits(), "{what}: {r:?}");
            assert!(r.lower <= min, "{what}: {r:?}");
        }
        assert_eq!(
            (a.lower.to_bits(), a.upper.to_bits()),
            (b.lower.to_bits(), b.upper.to_bits())
        );
        assert!(
            a.expanded <= b.expanded,
            "dominance only saves work: {a:?} {b:?}"
        );
        // LB of l*'s prefixes below its value, and LB of random prefixes below every
        // value under them, bit for bit
        let full: Vec<u8> = (0..h).map(|k| life.digit(k)).collect();
        for depth in 0..=h {
            let bound = model.prefix_lower_bound(state, &full[..depth]);
            assert!(
                bound <= found.upper,
                "{what}: LB {bound} of l*'s first {depth} digits"
            );
        }
        for _ in 0..200 {
            let depth = (noise.next_u64() % (h as u64 + 1)) as usize;
            let digits: Vec<u8> = (0..h)
                .map(|_| (noise.next_u64() % u64::from(m)) as u8)
                .collect();
            let bound = model.prefix_lower_bound(state, &digits[..depth]);
            let value = model.score(&Life::new(m, &digits, 0), state);
            assert!(
                bound <= value,
                "{what}: LB {bound} above {value} under {:?}",
                &digits[..depth]
            );
        }
    }
}

#[test]
fn the_cart_pole_s_minimum_is_bracketed_under_every_cost_and_action_set() {
    let states: Vec<[f64; 4]> = (0..3)
        .map(|s| CartPole::new(cartpole::GYMNASIUM_FORCES).reset(s))
        .collect();
    let two = CartPole::new(cartpole::GYMNASIUM_FORCES);
    check_against_enumeration(
        ScoreLife::of(two, Cost::Quadratic { q: PAPER_Q }, 0.8, 1),
        &states,
    );
    check_against_enumeration(ScoreLife::of(two, Cost::Alive, 0.8, 1), &states);
    check_against_enumeration(ScoreLife::of(two, Cost::Reward, 0.9, 1), &states);
    let four = CartPole::new(cartpole::forces(&[-10.0, -5.0, 5.0, 10.0]).unwrap());
    check_against_enumeration(
        ScoreLife::of(four, Cost::Quadratic { q: PAPER_Q }, 0.7, 1),
        &states,
    );
    // at rest with a zero force the cart-pole stays at rest: min S is 0 exactly, and a
    // lower bound above the cost so far by any amount is caught there
    let three = CartPole::new(cartpole::forces(&[-10.0, 0.0, 10.0]).unwrap());
    check_against_enumeration(
        ScoreLife::of(three, Cost::Quadratic { q: PAPER_Q }, 0.8, 1),
        &[[0.0; 4]],
    );
    // a state near the edge, where many sequences end the episode (the alive cost's ties)
    let edge = [[2.3, 0.5, 0.15, 0.3]];
    check_against_enumeration(ScoreLife::of(two, Cost::Alive, 0.95, 1), &edge);
}

#[test]
fn the_classic_control_minima_are_bracketed() {
    let pendulum = Pendulum::new(pendulum::EXTREME_TORQUES);
    let states: Vec<[f64; 2]> = (0..3).map(|s| pendulum.reset(s)).collect();
    check_against_enumeration(ScoreLife::of(pendulum, Cost::Reward, 0.9, 1), &states);
    let states: Vec<[f64; 2]> = (0..3).map(|s| MountainCar.reset(s)).collect();
    check_against_enumeration(ScoreLife::of(MountainCar, Cost::Reward, 0.99, 1), &states);
    // near the flag, where some sequences reach it within the horizon
    check_against_enumeration(
        ScoreLife::of(MountainCar, Cost::Reward, 0.99, 1),
        &[[0.45, 0.05]],
    );
    let states: Vec<[f64; 4]> = (0..3).map(|s| Acrobot.reset(s)).collect();
    check_against_enumeration(ScoreLife::of(Acrobot, Cost::Reward, 0.9, 1), &states);
    check_against_enumeration(
        ScoreLife::of(Acrobot, Cost::Quadratic { q: [1.0; 4].into() }, 0.9, 1),
        &states,
    );
}

#[test]
fn the_finite_minima_are_bracketed() {
    let cliff = cliffwalking::system();
    let states: Vec<[f64; 1]> = (0..48).map(|s| [f64::from(s)]).collect();
    check_against_enumeration(ScoreLife::of(cliff, Cost::Reward, 0.9, 1), &states);
    check_against_enumeration(ScoreLife::of(cliff, Cost::Alive, 0.9, 1), &states[..12]);
    let taxi = taxi::system();
    let states: Vec<[f64; 1]> = (0..8).map(|s| taxi.reset(s)).collect();
    check_against_enumeration(ScoreLife::of(taxi, Cost::Reward, 0.9, 1), &states);
}

/// The certified minimum over H steps of a finite system against V_H, H sweeps of value
/// iteration from V = 0: on a deterministic table the best open-loop sequence is the best
/// feedback policy's.
fn check_horizon_optimum(
    model: ScoreLife<scorelife_engine::systems::finite::Tabular>,
    states: &[usize],
) {
    let table = model.system.table;
    let v = dp::sweeps(table, model.cost, model.gamma, model.horizon);
    for &s in states {
        let found: ScoreMin = model.min_score(&[s as f64], Search::default());
        let optimum = v[model.horizon][s];
        assert!(found.certified, "state {s}: {found:?}");
        assert!(
            found.lower <= optimum + 1e-12 && optimum - 1e-12 <= found.upper,
            "state {s}: {found:?} against {optimum}"
        );
        assert!(
            (found.upper - optimum).abs() <= 1e-9,
            "state {s}: {found:?} against {optimum}"
        );
    }
}

#[test]
fn the_finite_minima_are_the_horizon_s_optimum() {
    let cliff = ScoreLife::of(cliffwalking::system(), Cost::Reward, 0.9, 100);
    let open: Vec<usize> = (0..48).filter(|&s| !cliff.absorbed(&[s as f64])).collect();
    check_horizon_optimum(cliff, &open);
    let taxi = ScoreLife::of(taxi::system(), Cost::Reward, 0.9, 60);
    let states: Vec<usize> = (0..500)
        .step_by(23)
        .filter(|&s| !taxi.absorbed(&[s as f64]))
        .collect();
    check_horizon_optimum(taxi, &states);
}

#[test]
fn the_search_is_the_same_on_any_number_of_threads() {
    let model = ScoreLife::of(
        CartPole::new(cartpole::GYMNASIUM_FORCES),
        Cost::Quadratic { q: PAPER_Q },
        0.7,
        100,
    );
    let state = [0.01, 0.02, 0.03, 0.04];
    let search = Search::new(1e-9, 5000);
    let runs: Vec<ScoreMin> = [1, 2, 7]
        .iter()
        .map(|&n| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap();
            pool.install(|| model.min_score(&state, search))
        })
        .collect();
    assert_eq!(runs[0], runs[1]);
    assert_eq!(runs[0], runs[2]);
}

#[test]
fn a_spent_budget_gives_a_bracket_not_a_certificate() {
    // gamma 0.9 from a reset state: far more than 10 expansions to certify
    let model = ScoreLife::of(
        CartPole::new(cartpole::GYMNASIUM_FORCES),
        Cost::Quadratic { q: PAPER_Q },
        0.9,
        100,
    );
    let state = CartPole::new(cartpole::GYMNASIUM_FORCES).reset(0);
    let found = model.min_score(&state, Search::new(1e-9, 10));
    assert!(!found.certified, "{found:?}");
    assert_eq!(found.expanded, 10);
    assert!(found.lower < found.upper);
    let life = Life::new(2, &found.digits, 0);
    assert_eq!(model.score(&life, &state).to_bits(), found.upper.to_bits());
    // a larger budget narrows the bracket: never a higher upper or a lower lower
    let more = model.min_score(&state, Search::new(1e-9, 1000));
    assert!(
        more.upper <= found.upper && more.lower >= found.lower,
        "{found:?} then {more:?}"
    );
}

#[test]
fn a_terminal_state_s_minimum_is_zero() {
    let cliff = ScoreLife::of(cliffwalking::system(), Cost::Reward, 0.9, 100);
    let found = cliff.min_score(&[47.0], Search::default());
    assert_eq!(
        (found.value, found.lower, found.certified, found.expanded),
        (0.0, 0.0, true, 0)
    );
    assert!(found.digits.is_empty());
}
