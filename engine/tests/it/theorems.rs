//! The paper's Theorems 1 and 2 for the Score-life function as docs/design.md §3 defines it,
//! on random states, life values, discounts, horizons, both stage costs and action sets of
//! M = 2, 3 and 4 cart forces.

use crate::common;

use proptest::prelude::*;
use scorelife_engine::cost::Cost;
use scorelife_engine::life::Life;
use scorelife_engine::rng::numpy_pcg64;
use scorelife_engine::score::ScoreLife;
use scorelife_engine::systems::cartpole;
use scorelife_engine::systems::cartpole::{CartPole, State};

/// States in a box around upright; |theta| > 12 degrees (0.209) already terminates, so some
/// of these start absorbed under the alive cost.
fn state() -> impl Strategy<Value = State> {
    (-0.3..0.3f64, -2.0..2.0f64, -0.25..0.25f64, -2.0..2.0f64)
        .prop_map(|(x, xd, th, thd)| [x, xd, th, thd])
}

fn cost() -> impl Strategy<Value = Cost> {
    prop_oneof![
        Just(Cost::Alive),
        Just(Cost::Reward),
        prop::array::uniform4(0.0..10.0f64).prop_map(|q| Cost::Quadratic { q: q.into() }),
    ]
}

/// The action sets: gymnasium's two forces, three with a zero push, the paper's four.
fn system(m: u8) -> CartPole {
    let forces: &[f64] = match m {
        2 => &[-10.0, 10.0],
        3 => &[-10.0, 0.0, 10.0],
        _ => &[-10.0, -5.0, 5.0, 10.0],
    };
    CartPole::new(cartpole::forces(forces).expect("forces"))
}

/// A life value of base M: explicit random digits with a random tail (so horizons past the
/// digits read the tail), or `Life::random` from a seed.
fn life(m: u8) -> impl Strategy<Value = Life> {
    prop_oneof![
        (prop::collection::vec(0..m, 0..=300), 0..m)
            .prop_map(move |(digits, tail)| Life::new(m, &digits, tail)),
        (any::<u64>(), 1usize..=300).prop_map(move |(seed, horizon)| Life::random(
            m,
            horizon,
            &mut numpy_pcg64(seed, &[])
        )),
    ]
}

/// M in {2, 3, 4}, a model of that many actions and a life value of base M.
fn model_and_life() -> impl Strategy<Value = (ScoreLife<CartPole>, Life)> {
    (2u8..=4).prop_flat_map(|m| {
        (cost(), 0.05..0.99f64, 2usize..=300, life(m)).prop_map(
            move |(cost, gamma, horizon, life)| {
                (ScoreLife::of(system(m), cost, gamma, horizon), life)
            },
        )
    })
}

/// |a - b| within 1e-9 of `scale` (the sum of the magnitudes of the terms).
fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * scale + 1e-300
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    /// Theorem 1: S_H(l, x) = g(x, u_0) + gamma S_{H-1}({M l}, f(x, u_0)), u_0 = digit 0.
    #[test]
    fn theorem_1_one_step_recursion((model, life) in model_and_life(), x in state()) {
        let lhs = model.score(&life, &x);
        if model.absorbed(&x) {
            // a terminated state under the alive or reward cost contributes nothing
            prop_assert!(matches!(model.cost, Cost::Alive | Cost::Reward));
            prop_assert_eq!(lhs, 0.0);
            return Ok(());
        }
        let (g, next) = model.step(&x, life.digit(0));
        let rest = model.with_horizon(model.horizon - 1).score(&life.shifted(1), &next);
        let rhs = g + model.gamma * rest;
        prop_assert!(
            close(lhs, rhs, g.abs() + model.gamma * rest.abs() + lhs.abs()),
            "S_H = {lhs} but g + gamma S_(H-1) = {g} + {} * {rest} = {rhs}", model.gamma
        );
        // every cost has one sign (the cart-pole's reward is +1 a step), so nothing cancels
        match model.cost {
            Cost::Alive | Cost::Reward => prop_assert!(lhs <= -1.0 && rhs <= -1.0),
            Cost::Quadratic { .. } => prop_assert!(lhs >= 0.0 && g >= 0.0 && rest >= 0.0),
        }
    }

    /// Theorem 2: S_H(l, x_0) = psi_N + gamma^N S_{H-N}({M^N l}, x_N) for N < H, with
    /// (phi_N, psi_N, x_N) = prefix(l, x_0, N).
    #[test]
    fn theorem_2_n_step_decomposition((model, life) in model_and_life(), x0 in state(), fraction in 0.0..1.0f64) {
        let n = ((fraction * model.horizon as f64) as usize).min(model.horizon - 1);
        let (phi, psi, xn) = model.prefix(&life, &x0, n);
        prop_assert_eq!(phi.to_bits(), life.prefix_value(n).to_bits());
        prop_assert_eq!(phi.to_bits(), common::exact_value(model.actions(), &life.prefix(n), 0).to_bits());
        // phi_N is the left end of the window [phi_N, phi_N + M^-N] that holds l
        let width = f64::from(model.actions()).powi(-(n as i32));
        // (rounding is monotone, so phi_N <= l holds exactly; the upper end may be off by one
        // unit in the last place of phi_N when the window is narrower than that)
        prop_assert!(phi <= life.value());
        prop_assert!(life.value() <= phi + width * (1.0 + 1e-13) + f64::EPSILON * phi);

        // psi_N and x_N are the first N steps of the rollout (fewer if it is absorbed)
        let steps = model.rollout(&life, &x0, n);
        let mut discount = 1.0;
        let mut expected_psi = 0.0;
        for step in &steps {
            expected_psi += discount * step.cost;
            discount *= model.gamma;
        }
        prop_assert_eq!(psi.to_bits(), expected_psi.to_bits());
        prop_assert_eq!(xn.map(f64::to_bits), steps.last().map_or(x0, |s| s.next).map(f64::to_bits));
        if steps.len() < n {
            prop_assert!(model.absorbed(&xn), "the rollout stopped early without being absorbed");
        }

        let total = model.score(&life, &x0);
        let gamma_n = model.gamma.powi(n as i32);
        let rest = model.with_horizon(model.horizon - n).score(&life.shifted(n), &xn);
        let rhs = psi + gamma_n * rest;
        prop_assert!(
            close(total, rhs, total.abs() + psi.abs() + gamma_n * rest.abs()),
            "N = {n}: S_H = {total} but psi + gamma^N S_(H-N) = {psi} + {gamma_n} * {rest} = {rhs}"
        );
    }

    /// Theorem 2 inverted: S_{H-N}(l', x_N) = (S_H(phi_N + l' / M^N, x_0) - psi_N) / gamma^N,
    /// where phi_N + l' / M^N is the life of l's first N digits followed by the digits of l'.
    #[test]
    fn theorem_2_inverse_form(
        (model, life) in model_and_life(),
        later_digits in prop::collection::vec(0u8..16, 0..=300),
        later_tail in 0u8..16,
        x0 in state(),
        fraction in 0.0..1.0f64,
    ) {
        let m = model.actions();
        let tail_digits: Vec<u8> = later_digits.iter().map(|d| d % m).collect();
        let tail = later_tail % m;
        // keep gamma^N >= 1e-6 so that dividing by it leaves digits to compare
        let cap = (1e-6f64.ln() / model.gamma.ln()).floor() as usize;
        let n = ((fraction * model.horizon as f64) as usize).min(model.horizon - 1).min(cap);
        let later = Life::new(m, &tail_digits, tail);
        let (phi, psi, xn) = model.prefix(&life, &x0, n);

        let mut digits = life.prefix(n);
        digits.extend(&tail_digits);
        let joined = Life::new(m, &digits, tail);
        prop_assert_eq!(joined.prefix(n), life.prefix(n));
        prop_assert_eq!(joined.shifted(n), later.clone());
        // its value is phi_N + l' M^-N, up to the roundings of the numbers
        let sum = phi + later.value() * f64::from(m).powi(-(n as i32));
        // (M^-N is exact for M = 2 and 4, a few units in the last place off for M = 3)
        let ulps = if m.is_power_of_two() { 4.0 } else { 16.0 };
        prop_assert!((joined.value() - sum).abs() <= ulps * f64::EPSILON * joined.value().max(f64::MIN_POSITIVE));
        // the joined life takes the same first N steps
        let (phi_joined, psi_joined, xn_joined) = model.prefix(&joined, &x0, n);
        prop_assert_eq!(phi_joined.to_bits(), phi.to_bits());
        prop_assert_eq!(psi_joined.to_bits(), psi.to_bits());
        prop_assert_eq!(xn_joined.map(f64::to_bits), xn.map(f64::to_bits));

        let gamma_n = model.gamma.powi(n as i32);
        let total = model.score(&joined, &x0);
        let lhs = model.with_horizon(model.horizon - n).score(&later, &xn);
        let rhs = (total - psi) / gamma_n;
        // the error of the subtraction, magnified by 1 / gamma^N
        let scale = lhs.abs() + (total.abs() + psi.abs()) / gamma_n;
        prop_assert!(
            close(lhs, rhs, scale),
            "N = {n}: S_(H-N)(l', x_N) = {lhs} but (S_H - psi) / gamma^N = ({total} - {psi}) / {gamma_n} = {rhs}"
        );
    }
}

/// The same identities on a fixed example, so a failure reads plainly.
#[test]
fn theorems_on_a_fixed_example() {
    let model = ScoreLife::new(
        Cost::Quadratic {
            q: [2.0, 1.0, 8.0, 1.0].into(),
        },
        0.9,
        150,
    );
    let life = Life::random(2, 150, &mut numpy_pcg64(5, &[]));
    let x0 = [0.01, -0.02, 0.03, 0.04];
    let total = model.score(&life, &x0);
    for n in [0, 1, 10, 75, 149] {
        let (_, psi, xn) = model.prefix(&life, &x0, n);
        let rest = model.with_horizon(150 - n).score(&life.shifted(n), &xn);
        let rhs = psi + 0.9f64.powi(n as i32) * rest;
        assert!(
            (total - rhs).abs() <= 1e-12 * total,
            "N = {n}: {total} != {rhs}"
        );
    }
    // the absorbing alive cost: a terminated start scores 0 at any horizon
    let alive = ScoreLife::new(Cost::Alive, 0.8, 200);
    let fallen = [0.0, 0.0, 0.3, 0.0];
    assert!(alive.absorbed(&fallen));
    assert_eq!(alive.score(&life, &fallen), 0.0);
    assert_eq!(alive.prefix(&life, &fallen, 50).1, 0.0);
}
