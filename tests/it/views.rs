//! The layout at the four sizes people use, on every system: 80×24, 100×30, 132×40 and
//! 200×50. A snapshot per system and size, and the rule every screen keeps: the numbers a
//! panel exists for are never cut (no digit runs into "…"), and a finite system's board is
//! drawn whole (its goal included).

use crate::common::{app, assert_snapshot, screen};
use scorelife::engine::params::{Params, Preset};
use scorelife::engine::systems::SystemId;
use scorelife::present::systems;

const SIZES: [(u16, u16); 4] = [(80, 24), (100, 30), (132, 40), (200, 50)];

/// Small settings on `system`, its first curve and search done.
fn small_on(system: SystemId) -> Params {
    let mut params = Preset::ApproxPaper.params_on(system);
    params.order = 5;
    params.replan = 5;
    params.samples = 40;
    params.horizon = 40;
    params
}

/// The places in `screen` where a number's tail was cut: a digit, then "…". A life's digits
/// after "actions" are an endless sequence, shown as its start and "…" on purpose.
fn cut_numbers(screen: &str) -> Vec<String> {
    screen
        .lines()
        .filter(|line| {
            line.split_whitespace()
                .collect::<Vec<_>>()
                .windows(2)
                .any(|w| w[0] != "actions" && cut(w[1]))
                || line.split_whitespace().next().is_some_and(cut)
        })
        .map(str::to_string)
        .collect()
}

/// Whether a word has a digit run into "…".
fn cut(word: &str) -> bool {
    let chars: Vec<char> = word.chars().collect();
    chars
        .windows(2)
        .any(|w| w[0].is_ascii_digit() && w[1] == '…')
}

fn check(system: SystemId, name: &str) {
    let app = app(small_on(system));
    for (width, height) in SIZES {
        let text = screen(&app, width, height);
        let cut = cut_numbers(&text);
        assert!(
            cut.is_empty(),
            "{} {width}x{height}: a number cut short in {cut:?}\n{text}",
            system.id()
        );
        if system.is_finite() {
            let drawing = systems::board_drawing(system, &app.episode().state);
            let (rows, _) = systems::board(&drawing);
            for row in rows
                .iter()
                .filter(|r| r.iter().any(|(_, m)| *m != systems::Mark::Wall))
            {
                let line: String = row.iter().map(|(t, _)| t.as_str()).collect();
                assert!(
                    text.contains(&line),
                    "{} {width}x{height}: the board's row {line:?} is not whole\n{text}",
                    system.id()
                );
            }
        }
        assert_snapshot!(format!("{name}_{width}x{height}"), text);
    }
}

/// One test a system, so that each one's snapshots are all checked in a run.
macro_rules! sizes {
    ($($test:ident: $system:ident,)*) => {
        $(
            #[test]
            fn $test() {
                check(SystemId::$system, stringify!($test));
            }
        )*

        #[test]
        fn every_system_is_checked_at_every_size() {
            let checked = [$(SystemId::$system),*];
            for system in SystemId::ALL {
                assert!(checked.contains(&system), "{} has no views test", system.id());
            }
        }
    };
}

sizes! {
    cartpole: CartPole,
    pendulum: Pendulum,
    mountaincar: MountainCar,
    acrobot: Acrobot,
    cliffwalking: CliffWalking,
    taxi: Taxi,
}
