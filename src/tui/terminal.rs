//! The terminal around the app: setup and restore on every exit path, and the event loop
//! (crossterm input polled with a tick, worker outcomes applied as they arrive). The
//! backend and the event source are injected, so the loop also runs on a TestBackend.

use super::app::{App, Command, Options};
use super::keymap::action_in;
use super::{export, view};
use crate::engine::params::Params;
use crate::present::theme::Theme;
use crossterm::event::{self, Event};
use ratatui::Terminal;
use ratatui::backend::Backend;
use std::time::{Duration, Instant};

/// The clock of continuous stepping and of the spinner.
pub const TICK: Duration = Duration::from_millis(40);
/// How often outcomes are looked for while work is in flight.
const BUSY_POLL: Duration = Duration::from_millis(8);

/// Where events come from: the terminal, or a script.
pub trait Events {
    /// The next event within `timeout`, or None.
    fn next(&mut self, timeout: Duration) -> Result<Option<Event>, String>;
}

/// crossterm's event queue.
pub struct Crossterm;

impl Events for Crossterm {
    fn next(&mut self, timeout: Duration) -> Result<Option<Event>, String> {
        if event::poll(timeout).map_err(|e| format!("terminal: {e}"))? {
            event::read()
                .map(Some)
                .map_err(|e| format!("terminal: {e}"))
        } else {
            Ok(None)
        }
    }
}

/// Opens the explorer full screen until the user quits. The terminal is restored on every
/// way out: quit, an error, a panic (ratatui's hook restores it before the message), and
/// Ctrl-C (raw mode delivers it as a key, which quits).
pub fn run(params: Params, theme: Theme) -> Result<(), String> {
    let options = Options {
        deterministic: false,
        no_color: Theme::no_color_requested(),
    };
    let mut terminal = ratatui::try_init().map_err(|e| format!("cannot open the terminal: {e}"))?;
    let result = {
        let mut app = App::new(params, theme, options);
        event_loop(&mut terminal, &mut app, &mut Crossterm)
    };
    ratatui::restore();
    result
}

/// Handles one event; true if the screen must be redrawn.
pub fn handle(app: &mut App, event: &Event) -> bool {
    match event {
        // Esc goes back from the help, a figure, the self-similarity view before it quits
        Event::Key(key) => match action_in(key, app.can_go_back()) {
            Some(action) => {
                if let Some(command) = app.update(action) {
                    perform(app, command);
                }
                true
            }
            None => false,
        },
        Event::Resize(..) => true,
        _ => false,
    }
}

/// Does what an update asked for (the app itself touches no files).
pub fn perform(app: &mut App, command: Command) {
    match command {
        Command::Export => {
            let outcome = export::export(app);
            app.report(outcome);
        }
    }
}

/// Draws, waits for input (or work to finish, or the tick), and repeats until `quit`.
pub fn event_loop<B: Backend>(
    terminal: &mut Terminal<B>,
    app: &mut App,
    events: &mut impl Events,
) -> Result<(), String> {
    let mut dirty = true;
    let mut last_tick = Instant::now();
    loop {
        if dirty {
            terminal
                .draw(|frame| view::render(app, frame))
                .map_err(|e| format!("terminal: {e}"))?;
            dirty = false;
        }
        if app.has_quit() {
            return Ok(());
        }
        let until_tick = TICK.saturating_sub(last_tick.elapsed());
        let timeout = if app.busy() {
            until_tick.min(BUSY_POLL)
        } else {
            until_tick
        };
        if let Some(event) = events.next(timeout)? {
            dirty |= handle(app, &event);
            // take in everything already typed before drawing again
            while let Some(event) = events.next(Duration::ZERO)? {
                dirty |= handle(app, &event);
            }
        }
        dirty |= app.poll();
        if last_tick.elapsed() >= TICK {
            last_tick = Instant::now();
            app.tick();
            // the spinner turns while work is in flight
            dirty |= app.busy() || app.is_running();
        }
    }
}
