//! Heavy work that is superseded stops: an old order-22 curve is stopped part-way when a
//! new one is asked for (it comes back with nothing, it does not run to its end), and
//! quitting stops an order-24 one. Nothing here is timed: each test's work would take far
//! longer than its waits were it not stopped, so they hold on a loaded machine too.

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use scorelife::engine::params::{Params, Preset};
use scorelife::present::theme::Theme;
use scorelife::tui::colors::Colors;
use scorelife::tui::slot::Answers;
use scorelife::tui::worker::Kind;
use scorelife::tui::{Action, App, Options, terminal, view};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// One heavy test at a time: they share rayon's threads.
static HEAVY: Mutex<()> = Mutex::new(());

fn heavy_app(preset: Preset, order: u32) -> App {
    let mut params: Params = preset.params();
    params.order = order;
    let options = Options {
        deterministic: true,
        colors: Colors::TrueColor,
    };
    App::new(params, Theme::builtin("default").unwrap(), options)
}

fn curve_order(app: &App) -> Option<u32> {
    app.latest().curve.as_ref().map(|(_, params)| params.order)
}

#[test]
fn a_superseded_order_22_curve_gives_way_at_once() {
    let _heavy = HEAVY.lock().unwrap_or_else(|e| e.into_inner());
    // order 22 at horizon 200: hundreds of millions of steps, many seconds of work
    let mut app = heavy_app(Preset::ApproxPaper, 22);
    let mut screen = Terminal::new(TestBackend::new(100, 30)).unwrap();
    std::thread::sleep(Duration::from_millis(300));
    assert!(app.busy(), "the order-22 curve is computing");
    assert_eq!(app.answers(Kind::Curve), Answers::default());
    // n twelve times: order 10, each press superseding the one before
    for _ in 0..12 {
        let key = crossterm::event::KeyEvent::from(crossterm::event::KeyCode::Char('n'));
        let area = screen.get_frame().area();
        terminal::handle(&mut app, &crossterm::event::Event::Key(key), area);
    }
    assert_eq!(app.params().order, 10);
    // the explorer's loop, on a test backend: take in outcomes, draw (the bound only keeps
    // a broken build from hanging; nothing is asserted about the time)
    let start = Instant::now();
    while curve_order(&app) != Some(10) && start.elapsed() < Duration::from_secs(600) {
        app.poll();
        screen.draw(|frame| view::render(&app, frame)).unwrap();
        std::thread::sleep(Duration::from_millis(2));
    }
    assert_eq!(curve_order(&app), Some(10), "the order-10 curve is shown");
    // no other curve is computing (the new curve's search of min S follows it)
    assert!(!app.busy_with(Kind::Curve), "nothing else is computing");
    // every superseded request came back without being shown, and the order-22 curve was
    // stopped part-way, not run to its end (hundreds of millions of steps) and dropped. An
    // order between, a few thousand rollouts, may finish before the next key press reaches
    // the app on an idle machine: it comes back stale, never drawn
    let answers = app.answers(Kind::Curve);
    assert_eq!(answers.stopped + answers.stale, 12, "{answers:?}");
    assert!(
        answers.stopped >= 1,
        "the order-22 curve was stopped: {answers:?}"
    );
    // the cancelled curve was never shown, and nothing of it arrives later
    std::thread::sleep(Duration::from_millis(100));
    app.poll();
    assert_eq!(curve_order(&app), Some(10));
}

#[test]
fn quitting_stops_an_order_24_curve() {
    let _heavy = HEAVY.lock().unwrap_or_else(|e| e.into_inner());
    // order 24 at horizon 100000: days of work were it run to its end, so a thread that
    // ends within the generous wait below stopped part-way, on any machine and under load
    let mut params: Params = Preset::ExactPaper.params();
    params.order = 24;
    params.horizon = 100_000;
    let options = Options {
        deterministic: true,
        colors: Colors::TrueColor,
    };
    let mut app = App::new(params, Theme::builtin("default").unwrap(), options);
    assert!(app.busy(), "the order-24 curve is asked for");
    // let it start (whether it has or not, closing must end it)
    std::thread::sleep(Duration::from_millis(300));
    app.update(Action::Quit);
    assert!(app.has_quit());
    // closing asks the curve to stop: the worker's thread ends, the curve stopped at its
    // next chunk, not run on nor left for the process to end
    assert!(
        app.close_within(Duration::from_secs(600)),
        "the order-24 curve stopped when the app closed"
    );
}
