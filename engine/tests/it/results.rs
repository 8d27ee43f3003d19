//! The README's results table as a regression test. The `global` rows use no random
//! numbers, so their episode lengths are exact; the approximate controller must balance the
//! full 500 steps from at least 16 of the seeds 0..19 (issue 2).

use scorelife_engine::control::Optimizer;
use scorelife_engine::params::{Params, Preset};
use scorelife_engine::systems::cartpole;

fn lengths(base: &Params) -> Vec<usize> {
    (0..20)
        .map(|seed| {
            let params = Params {
                seed,
                ..base.clone()
            };
            let episode = params.run_episode(usize::MAX).expect("episode");
            episode.steps()
        })
        .collect()
}

fn global(replan: usize) -> Params {
    Params {
        optimizer: Optimizer::Global,
        replan,
        ..Preset::ExactPaper.params()
    }
}

#[test]
fn exact_global_replan_10_lengths_are_the_tables() {
    let expected = [
        50, 200, 106, 94, 92, 277, 174, 209, 237, 82, 82, 214, 80, 207, 81, 220, 65, 170, 241, 500,
    ];
    assert_eq!(lengths(&global(10)), expected);
}

#[test]
fn exact_global_replan_1_lengths_are_the_tables() {
    let expected = [
        52, 89, 109, 108, 62, 316, 284, 77, 111, 116, 134, 243, 83, 67, 208, 128, 67, 178, 118, 114,
    ];
    assert_eq!(lengths(&global(1)), expected);
}

/// The paper's four forces under the exact controller with the true minimum: the presets'
/// order for M = 4 (5) and replanning every 5 steps; no random numbers, so exact lengths.
#[test]
fn exact_global_four_forces_lengths_are_the_tables() {
    let four = cartpole::forces(&[-10.0, -5.0, 5.0, 10.0]).expect("the paper's forces");
    let params = Params {
        optimizer: Optimizer::Global,
        ..Preset::ExactPaper.params().with_actions(four)
    };
    assert_eq!((params.order, params.replan), (5, 5));
    let expected = [
        42, 63, 104, 125, 87, 94, 66, 102, 80, 76, 135, 79, 52, 92, 192, 57, 45, 64, 56, 58,
    ];
    assert_eq!(lengths(&params), expected);
}

#[test]
fn approx_paper_balances_500_steps_from_at_least_16_of_20_seeds() {
    let lengths = lengths(&Preset::ApproxPaper.params());
    let full = lengths.iter().filter(|&&n| n == 500).count();
    assert!(full >= 16, "{full}/20 reach 500: {lengths:?}");
}
