//! The explorer's other views: the self-similarity view (Theorem 2 along the episode) and
//! the paper's figures (`F`, with your parameters or the paper's, `P`), their exports,
//! and `Esc` closing them in turn.

use crate::common::{app, assert_snapshot, press, screen, small};
use scorelife::engine::params::{Params, Preset};
use scorelife::tui::{Action, App};

/// Figures at a small order (the paper's parameters otherwise), episodes cut to 60 steps.
fn quick_figure(name: scorelife::analysis::FigureName) -> (Params, usize) {
    let params = Params {
        order: 6,
        replan: 6,
        samples: 60,
        ..name.defaults()
    };
    (params, name.default_steps().min(60))
}

#[test]
fn selfsim_view_follows_the_episode_and_theorem_2_holds() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 6;
    let mut app = app(params);
    press(&mut app, &[Action::SelfSimilarity]);
    assert!(app.screen().selfsim_open());
    // N = 0: nothing to compare yet, and the screen says so
    let view = app.latest().selfsim.clone().expect("a result for N = 0");
    assert_eq!(view.steps, 0);
    assert!(view.result.is_none());
    assert!(screen(&app, 120, 40).contains("N = 0: no step taken yet"));
    press(&mut app, &[Action::Step, Action::Step, Action::Step]);
    let view = app.latest().selfsim.clone().unwrap();
    assert_eq!(view.steps, 3);
    let sim = view.result.expect("0 < N < H");
    assert_eq!(sim.steps, 3);
    assert!(sim.max_difference < 1e-12, "{}", sim.max_difference);
    assert_eq!(sim.direct.len(), 65);
    let expected = scorelife::analysis::SelfSimilarity::compute(
        app.params().model().as_ref(),
        app.episode(),
        6,
    )
    .unwrap();
    assert_eq!(sim, expected);
    // the window starts at the life value of the actions taken
    assert!((0.0..1.0).contains(&sim.phi));
    // e exports the view shown: the two series as a sheet
    let dir = tempfile::tempdir().unwrap();
    app.set_export_dir(dir.path().to_path_buf());
    press(&mut app, &[Action::Export]);
    assert!(!app.status().is_error, "{}", app.status().text);
    let svg = std::fs::read_to_string(dir.path().join("scorelife-selfsim-step3.svg")).unwrap();
    assert!(svg.contains("S(l, x_N) directly"));
    press(&mut app, &[Action::SelfSimilarity]);
    assert!(!app.screen().selfsim_open());
    assert!(app.latest().selfsim.is_none());
}

#[test]
fn selfsim_results_of_earlier_steps_are_dropped() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 6;
    let mut app = app(params);
    press(&mut app, &[Action::SelfSimilarity]);
    // steps asked for while earlier results are still in flight: only the latest is kept
    for _ in 0..4 {
        app.update(Action::Step);
        while app.busy_with(scorelife::tui::worker::Kind::Decide) {
            app.poll();
        }
    }
    app.wait_idle();
    assert_eq!(app.episode().steps(), 4);
    assert_eq!(app.latest().selfsim.as_ref().unwrap().steps, 4);
}

#[test]
fn selfsim_at_the_horizon_says_so() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 2;
    params.horizon = 2;
    let mut app = app(params);
    press(
        &mut app,
        &[Action::SelfSimilarity, Action::Step, Action::Step],
    );
    let view = app.latest().selfsim.clone().unwrap();
    assert_eq!((view.steps, view.horizon), (2, 2));
    assert!(view.result.is_none());
    assert!(screen(&app, 120, 40).contains("N = 2 ≥ H = 2: no horizon left"));
}

#[test]
fn selfsim_screen() {
    let mut params = small(Preset::ExactPaper);
    params.order = 6;
    params.replan = 6;
    let mut app = app(params);
    press(
        &mut app,
        &[
            Action::SelfSimilarity,
            Action::Step,
            Action::Step,
            Action::Step,
        ],
    );
    assert_snapshot!(screen(&app, 120, 40));
}

#[test]
fn figures_cycle_and_export() {
    use scorelife::analysis::{FIGURES, FigureName};
    use scorelife::tui::app::FigureParams;
    let mut app = app(small(Preset::ApproxPaper));
    app.set_figure_setup(quick_figure);
    press(&mut app, &[Action::NextFigure]);
    assert_eq!(app.screen().figure(), Some(FigureName::Origin));
    // with the explorer's parameters, at its state
    assert_eq!(app.figure_params(), FigureParams::Yours);
    let sheet = app.shown_sheet().expect("origin built").clone();
    let yours = FigureName::Origin.yours(app.params(), app.episode().state);
    assert_eq!(yours.order, 7);
    assert_eq!(
        sheet,
        scorelife::analysis::build(FigureName::Origin, &yours, 0).unwrap()
    );
    assert!(screen(&app, 120, 40).contains("your parameters · P the paper's"));
    // P: the paper's parameters (the figure setup's)
    press(&mut app, &[Action::FigureParams]);
    assert_eq!(app.figure_params(), FigureParams::Paper);
    let sheet = app.shown_sheet().expect("origin built").clone();
    let (params, steps) = quick_figure(FigureName::Origin);
    assert_eq!(
        sheet,
        scorelife::analysis::build(FigureName::Origin, &params, steps).unwrap()
    );
    assert_snapshot!("figure_origin", screen(&app, 120, 40));
    // e exports the figure shown, as a sheet
    let dir = tempfile::tempdir().unwrap();
    app.set_export_dir(dir.path().to_path_buf());
    press(&mut app, &[Action::Export]);
    assert!(!app.status().is_error, "{}", app.status().text);
    let svg = std::fs::read_to_string(dir.path().join("scorelife-figure-origin.svg")).unwrap();
    assert!(svg.contains("f(x, 0) (push left)"));
    assert!(svg.contains("the paper&apos;s parameters") || svg.contains("the paper's parameters"));
    // each F the next figure; past the last, the live chart again
    for (_, name) in &FIGURES[1..] {
        press(&mut app, &[Action::NextFigure]);
        assert_eq!(app.screen().figure(), Some(*name));
        assert!(app.shown_sheet().is_some(), "{} built", name.name());
        assert!(!app.status().is_error, "{}", app.status().text);
    }
    press(&mut app, &[Action::NextFigure]);
    assert_eq!(app.screen().figure(), None);
    assert!(app.latest().sheet.is_none());
    assert!(screen(&app, 120, 40).contains("Score-life S(l, x)"));
}

#[test]
fn a_figure_with_your_parameters_follows_them_and_p_switches() {
    use scorelife::analysis::FigureName;
    use scorelife::tui::app::FigureParams;
    let mut app = app(small(Preset::ApproxPaper));
    app.set_figure_setup(quick_figure);
    press(&mut app, &[Action::Step, Action::Step]);
    press(&mut app, &[Action::NextFigure, Action::NextFigure]);
    assert_eq!(app.screen().figure(), Some(FigureName::Faber));
    // at the current state (two steps in), with the explorer's model
    let at = app.episode().state;
    let built = |app: &App| app.shown_sheet().expect("built").clone();
    let faber = |params: &Params| scorelife::analysis::build(FigureName::Faber, params, 0).unwrap();
    assert_eq!(
        built(&app),
        faber(&FigureName::Faber.yours(app.params(), at))
    );
    assert!(built(&app).title.contains("γ 0.8"), "{}", built(&app).title);
    // a parameter changed: built again with it
    press(&mut app, &[Action::GammaDown]);
    assert!(
        built(&app).title.contains("γ 0.75"),
        "{}",
        built(&app).title
    );
    assert_eq!(
        built(&app),
        faber(&FigureName::Faber.yours(app.params(), at))
    );
    // P: the paper's (γ 0.5 at the origin), which a parameter change leaves alone
    press(&mut app, &[Action::FigureParams]);
    assert_eq!(app.figure_params(), FigureParams::Paper);
    let paper = faber(&quick_figure(FigureName::Faber).0);
    assert_eq!(built(&app), paper);
    press(&mut app, &[Action::HorizonDown]);
    assert_eq!(built(&app), paper);
    // the choice stays for the next figure; P again is yours
    press(&mut app, &[Action::NextFigure]);
    assert!(screen(&app, 120, 40).contains("the paper's parameters · P yours"));
    press(&mut app, &[Action::FigureParams]);
    assert_eq!(app.figure_params(), FigureParams::Yours);
    assert_eq!(
        built(&app),
        scorelife::analysis::build(
            FigureName::Poly,
            &FigureName::Poly.yours(app.params(), at),
            0
        )
        .unwrap()
    );
    // P without a figure shown says what it is for
    press(&mut app, &[Action::NextFigure]);
    while app.screen().figure().is_some() {
        press(&mut app, &[Action::NextFigure]);
    }
    press(&mut app, &[Action::FigureParams]);
    assert!(app.status().is_error && app.status().text.contains("F shows one"));
}

#[test]
fn figures_of_yours_keep_what_defines_them() {
    use scorelife::analysis::FigureName;
    let params = Params {
        degree: 4,
        gamma: 0.7,
        ..small(Preset::ApproxPaper)
    };
    let at: scorelife::engine::coords::Coords = [0.01, 0.0, -0.02, 0.1].into();
    let quadratic = FigureName::Quadratic.yours(&params, at);
    assert_eq!((quadratic.degree, quadratic.gamma), (2, 0.7));
    assert_eq!(quadratic.state, Some(at));
    let poly = FigureName::Poly.yours(&params, at);
    assert_eq!((poly.degree, poly.samples, poly.state), (4, 60, Some(at)));
    // the episode figures start where the explorer's episode did
    assert_eq!(FigureName::Episodes.yours(&params, at), params);
    assert_eq!(FigureName::Selfsim.yours(&params, at), params);
}

#[test]
fn esc_closes_a_figure_then_the_selfsim_view_then_quits() {
    use crossterm::event::{Event, KeyCode, KeyEvent, KeyModifiers};
    use scorelife::tui::terminal::handle;
    let esc = Event::Key(KeyEvent::new(KeyCode::Esc, KeyModifiers::NONE));
    let key = |c| Event::Key(KeyEvent::new(KeyCode::Char(c), KeyModifiers::NONE));
    // a terminal's area: keys do not depend on it
    let area = ratatui::layout::Rect::new(0, 0, 120, 40);
    let mut app = app(small(Preset::ApproxPaper));
    app.set_figure_setup(quick_figure);
    handle(&mut app, &key('s'), area);
    handle(&mut app, &key('F'), area);
    app.wait_idle();
    assert!(app.screen().selfsim_open());
    assert!(app.screen().figure().is_some());
    handle(&mut app, &esc, area);
    assert!(app.screen().figure().is_none() && !app.has_quit());
    handle(&mut app, &esc, area);
    assert!(!app.screen().selfsim_open() && !app.has_quit());
    handle(&mut app, &esc, area);
    assert!(app.has_quit());
    // f toggles the spectrum, s and F their views
    let mut app2 = self::app(small(Preset::ApproxPaper));
    handle(&mut app2, &key('f'), area);
    assert!(!app2.spectrum_shown());
}

#[test]
fn cut_titles_end_in_an_ellipsis_at_80x24() {
    let mut app = app(small(Preset::ExactPaper));
    press(&mut app, &[Action::NextFigure]);
    let text = screen(&app, 80, 24);
    let top = text.lines().next().expect("a first row");
    assert!(top.contains("figure origin"), "{top}");
    assert!(
        top.contains('…'),
        "the figure's long title is cut with …: {top}"
    );
    // and one help hint, not two
    assert_eq!(text.matches("? help").count(), 1, "{text}");
    assert!(!text.contains("? for help"), "{text}");
}
