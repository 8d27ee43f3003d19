//! The explorer's parameters: their keys and the panel's rows, what a change recomputes
//! or refuses, the preset's mark, the replanning that follows the order, and the action
//! sets (`a`, and `+`/`-` on their row) with the digits and zoom of M actions.

use crate::common::{app, assert_snapshot, press, screen, small};
use scorelife::engine::params::{ControllerKind, Preset};
use scorelife::tui::{Action, App};

#[test]
fn gamma_key_lowers_gamma_and_recomputes_the_curve() {
    let mut app = app(small(Preset::ApproxPaper));
    let before = app.latest().curve.clone().unwrap().0;
    press(&mut app, &[Action::GammaDown]);
    assert!((app.params().gamma - 0.75).abs() < 1e-12);
    let (curve, used) = app.latest().curve.clone().unwrap();
    assert!(
        (used.gamma - 0.75).abs() < 1e-12,
        "curve computed with the new gamma"
    );
    assert_ne!(curve.nodes, before.nodes);
    // the same curve the engine gives for those parameters
    let expected = app.params().curve(&app.episode().state).unwrap();
    assert_eq!(curve, expected);
    press(&mut app, &[Action::GammaUp]);
    assert!((app.params().gamma - 0.8).abs() < 1e-12);
}

#[test]
fn degree_order_horizon_keys() {
    let mut app = app(small(Preset::ApproxPaper));
    press(
        &mut app,
        &[Action::DegreeUp, Action::OrderDown, Action::HorizonUp],
    );
    assert_eq!(app.params().degree, 3);
    assert_eq!(app.params().order, 6);
    assert_eq!(app.params().horizon, 70);
    let (curve, used) = app.latest().curve.as_ref().unwrap();
    assert_eq!(curve.poly.degree, 3);
    assert_eq!(curve.nodes.len(), 65);
    assert_eq!(used.horizon, 70);
    // replan follows a smaller order down
    assert!(app.params().replan <= 6);
}

/// Presses `down` until the given row of the parameters panel is selected.
fn select(app: &mut App, param: scorelife::tui::app::Param) {
    while app.selected_param() != param {
        press(app, &[Action::SelectNext]);
    }
}

#[test]
fn replan_follows_the_order_back_up_to_the_replan_chosen() {
    use scorelife::tui::app::Param;
    // order 7: the presets' replanning (min(10, order)) reads as the presets' 10
    let mut app = app(small(Preset::ExactPaper));
    assert_eq!((app.params().order, app.params().replan), (7, 7));
    assert_eq!(app.replan_choice(), 10);
    press(&mut app, &[Action::OrderDown, Action::OrderDown]);
    assert_eq!((app.params().order, app.params().replan), (5, 5));
    press(&mut app, &[Action::OrderUp]);
    assert_eq!((app.params().order, app.params().replan), (6, 6));
    // said, not silent
    assert_eq!(app.status().text, "order 6  (65 nodes) · replan 6");
    press(&mut app, &[Action::OrderUp, Action::OrderUp]);
    assert_eq!((app.params().order, app.params().replan), (8, 8));
    // a replan set on its row is the one chosen from then on
    select(&mut app, Param::Replan);
    press(&mut app, &[Action::Decrease, Action::Decrease]);
    assert_eq!((app.params().replan, app.replan_choice()), (6, 6));
    press(
        &mut app,
        &[Action::OrderDown, Action::OrderDown, Action::OrderDown],
    );
    assert_eq!((app.params().order, app.params().replan), (5, 5));
    press(
        &mut app,
        &[Action::OrderUp, Action::OrderUp, Action::OrderUp],
    );
    assert_eq!((app.params().order, app.params().replan), (8, 6));
    // the order changing without moving the replan says only the order
    assert_eq!(app.status().text, "order 8  (257 nodes)");
    // a preset brings the presets' choice back
    press(&mut app, &[Action::NextPreset, Action::OrderDown]);
    assert_eq!(app.replan_choice(), 10);
    press(&mut app, &[Action::OrderUp]);
    assert_eq!((app.params().order, app.params().replan), (10, 10));
}

#[test]
fn a_modified_preset_is_marked_until_a_preset_is_chosen() {
    use scorelife::tui::app::Param;
    let preset_row = |app: &App| Param::Preset.value(app.params());
    let mut app = app(Preset::ApproxPaper.params());
    assert_eq!(preset_row(&app), "approx-paper");
    assert!(parameter_rows(&screen(&app, 120, 40))[0].contains("preset      approx-paper "));
    // c: the controller is the preset's, so changing it modifies the preset
    press(&mut app, &[Action::SwitchController]);
    assert_eq!(preset_row(&app), "approx-paper*");
    assert!(parameter_rows(&screen(&app, 120, 40))[0].contains("preset      approx-paper*"));
    // back to the preset's value (through exact and bound): not modified any more
    press(
        &mut app,
        &[Action::SwitchController, Action::SwitchController],
    );
    assert_eq!(preset_row(&app), "approx-paper");
    // the seed is not a preset's
    select(&mut app, Param::Seed);
    press(&mut app, &[Action::Increase]);
    assert_eq!(preset_row(&app), "approx-paper");
    // gamma is; another preset clears the mark, and the status line names it as the row does
    press(&mut app, &[Action::GammaDown]);
    assert_eq!(preset_row(&app), "approx-paper*");
    press(&mut app, &[Action::NextPreset]);
    assert_eq!(preset_row(&app), "exact-paper");
    assert_eq!(app.status().text, "preset exact-paper");
    press(&mut app, &[Action::OrderDown]);
    select(&mut app, Param::Preset);
    press(&mut app, &[Action::Decrease, Action::Increase]);
    assert_eq!(app.status().text, "preset exact-paper");
    press(&mut app, &[Action::HorizonUp]);
    assert!(screen(&app, 120, 40).contains("preset      exact-paper*"));
}

#[test]
fn an_explicit_replan_is_kept_as_the_choice() {
    // --replan 5 at order 5 is a choice, not the presets' default
    let mut params = small(Preset::ExactPaper);
    params.order = 5;
    params.replan = 5;
    let mut app = app(params);
    app.set_replan_choice(5);
    press(&mut app, &[Action::OrderUp, Action::OrderUp]);
    assert_eq!((app.params().order, app.params().replan), (7, 5));
}

#[test]
fn limits_are_refused_with_a_reason() {
    let mut params = small(Preset::ApproxPaper);
    params.gamma = 0.05;
    let mut app = app(params);
    press(&mut app, &[Action::GammaDown]);
    assert!((app.params().gamma - 0.05).abs() < 1e-12);
    assert!(app.status().is_error);
    assert!(app.status().text.contains("gamma"), "{}", app.status().text);
}

#[test]
fn selected_parameter_changes_with_plus_minus() {
    let mut app = app(small(Preset::ApproxPaper));
    // preset, cost, gamma
    press(
        &mut app,
        &[Action::SelectNext, Action::SelectNext, Action::Increase],
    );
    assert!((app.params().gamma - 0.85).abs() < 1e-12);
    press(
        &mut app,
        &[Action::SelectPrev, Action::SelectPrev, Action::SelectPrev],
    );
    // (the last row: seed, after the search's tolerance and budget and the action set)
    assert_eq!(app.selected(), 13);
    press(&mut app, &[Action::Increase]);
    assert_eq!(app.params().seed, 1);
    assert_eq!(
        app.episode().initial,
        scorelife::engine::systems::cartpole::CartPole::reset(1)
    );
}

#[test]
fn controller_switch_and_reset() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::Step, Action::Step]);
    assert_eq!(app.episode().steps(), 2);
    press(&mut app, &[Action::SwitchController]);
    assert_eq!(app.params().controller, ControllerKind::Exact);
    // the episode goes on under the new controller
    press(&mut app, &[Action::Step]);
    assert_eq!(app.episode().steps(), 3);
    press(&mut app, &[Action::Reset]);
    assert_eq!(app.episode().steps(), 0);
    assert_eq!(app.episode().state, app.params().initial_state());
}

#[test]
fn a_rejected_change_is_said_in_the_explorers_words() {
    let mut params = small(Preset::ApproxPaper);
    params.samples = 4;
    params.degree = 3;
    let mut app = app(params);
    press(&mut app, &[Action::DegreeUp]);
    let status = &app.status().text;
    assert!(app.status().is_error);
    assert_eq!(app.params().degree, 3, "the change is refused");
    assert!(
        status.starts_with("degree not changed: samples 4: expected more samples"),
        "{status}"
    );
    assert!(
        !status.contains("--"),
        "no flag syntax in the explorer: {status}"
    );
}

/// The parameters panel's rows as the screen shows them (the side column's first box).
fn parameter_rows(screen: &str) -> Vec<String> {
    screen
        .lines()
        .skip_while(|l| !l.contains(" parameters "))
        .skip(1)
        .take_while(|l| !l.contains('╰'))
        .map(|l| {
            let start = l.rfind("││").map_or(0, |i| i + "││".len());
            l[start..].to_string()
        })
        .collect()
}

#[test]
fn every_parameter_is_reachable_and_visible_at_80x24() {
    use scorelife::tui::app::PARAMS;
    let mut app = app(small(Preset::ApproxPaper));
    // down through all of them, then back up: the selected row is always on screen
    let downs = (0..PARAMS.len()).map(|_| Action::SelectNext);
    let ups = (0..PARAMS.len()).map(|_| Action::SelectPrev);
    for (i, action) in std::iter::once(None)
        .chain(downs.chain(ups).map(Some))
        .enumerate()
    {
        if let Some(action) = action {
            press(&mut app, &[action]);
        }
        let text = screen(&app, 80, 24);
        let rows = parameter_rows(&text);
        let name = app.selected_param().name();
        let selected: Vec<&String> = rows.iter().filter(|r| r.contains('▶')).collect();
        assert_eq!(selected.len(), 1, "step {i}: {rows:?}");
        assert!(selected[0].contains(name), "step {i}: {name} in {rows:?}");
        assert!(rows.len() < PARAMS.len(), "80x24 shows a part of the list");
    }
    assert_snapshot!("params_80x24_last", {
        press(&mut app, &[Action::SelectPrev]);
        screen(&app, 80, 24)
    });
}

#[test]
fn a_changed_parameter_is_the_one_shown_at_80x24() {
    // the case: select horizon at 80x24 and press +; the row shows the new value
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::SelectNext; 3]);
    assert_eq!(app.selected_param().name(), "horizon");
    press(&mut app, &[Action::Increase]);
    let rows = parameter_rows(&screen(&app, 80, 24));
    let row = rows.iter().find(|r| r.contains('▶')).expect("selected row");
    assert!(row.contains("horizon") && row.contains("70"), "{row}");
}

#[test]
fn the_a_key_cycles_the_action_sets_and_the_order_follows() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::Step]);
    assert_eq!(app.episode().steps(), 1);
    let mut seen = Vec::new();
    for _ in 0..3 {
        press(&mut app, &[Action::NextActions]);
        let params = app.params();
        seen.push((
            params.actions.as_slice().to_vec(),
            params.order,
            params.replan,
        ));
        // a new action set starts the episode again (its digits were of the old M)
        assert_eq!(app.episode().steps(), 0);
        assert!(
            app.status()
                .text
                .contains(&format!("actions {} N", params.actions)),
            "{}",
            app.status().text
        );
        // the curve arrives with M^order + 1 nodes
        let (curve, _) = app.latest().curve.as_ref().expect("curve");
        assert_eq!(
            curve.nodes.len() as u64,
            u64::from(params.base()).pow(params.order) + 1
        );
    }
    assert_eq!(
        seen,
        [
            (vec![-10.0, 0.0, 10.0], 6, 6),
            (vec![-10.0, -5.0, 5.0, 10.0], 5, 5),
            (vec![-10.0, 10.0], 10, 10),
        ]
    );
}

#[test]
fn plus_and_minus_on_the_actions_row() {
    let mut app = app(small(Preset::ApproxPaper));
    // from the top, up twice: past seed to the actions row
    press(&mut app, &[Action::SelectPrev, Action::SelectPrev]);
    assert_eq!(app.selected(), 12);
    press(&mut app, &[Action::Decrease]);
    assert_eq!(app.params().actions.as_slice(), [-10.0, -5.0, 5.0, 10.0]);
    press(&mut app, &[Action::Increase]);
    assert_eq!(app.params().actions.as_slice(), [-10.0, 10.0]);
    press(&mut app, &[Action::Increase]);
    assert_eq!(app.params().actions.as_slice(), [-10.0, 0.0, 10.0]);
}

#[test]
fn m_ary_actions_read_as_forces_and_digits() {
    let mut app = app(small(Preset::ApproxPaper));
    assert_eq!(app.digits_text(&[0, 1, 1]), "LRR");
    assert_eq!(app.action_name(1), "R");
    press(&mut app, &[Action::NextActions, Action::Step]);
    assert_eq!(app.action_name(0), "-10");
    assert_eq!(app.action_name(1), "0");
    assert_eq!(app.digits_text(&[0, 1, 2]), "012");
    let decision = app.last_decision().expect("a decision");
    let scorelife::engine::control::Diagnostics::Approx { q } = &decision.diagnostics else {
        panic!("approx");
    };
    assert_eq!(q.len(), 3);
    assert!(decision.action < 3);
    // the cursor starts at 0.5, which is 0.111... in base 3
    assert_eq!(app.cursor_digits(), vec![1; 6]);
    let text = screen(&app, 120, 40);
    assert!(text.contains("actions     -10,0,10 N"), "{text}");
    assert!(text.contains("Q(0)"), "{text}");
    assert!(text.contains("order       6  (730 nodes)"), "{text}");
}

#[test]
fn zoom_magnifies_by_m_for_m_actions() {
    let mut app = app(small(Preset::ApproxPaper));
    press(&mut app, &[Action::NextActions, Action::NextActions]);
    assert_eq!(app.params().base(), 4);
    press(&mut app, &[Action::ZoomIn]);
    assert_eq!(app.magnification(), 4);
    assert_eq!(app.fine_order(), 6);
    let window = app.lens().window;
    assert!((window.hi - window.lo - 0.25).abs() < 1e-15);
    let fine = app.latest().fine.as_ref().expect("finer nodes");
    // the window a quarter wide holds 4^6 / 4 + 1 nodes of level 6
    assert_eq!(fine.nodes.len(), 1025);
    let model = app.params().model();
    for node in fine.nodes.iter().step_by(64) {
        let k = (node[0] * 4096.0).round() as u64;
        let life = scorelife::engine::life::Life::node(4, k, 6);
        assert_eq!(node[1], model.score(&life, &app.episode().state));
    }
}
