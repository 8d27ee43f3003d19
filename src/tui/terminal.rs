//! The terminal around the app: setup and restore on every exit path (signals and panics
//! included; mouse capture and bracketed paste are part of both), suspend and resume (Ctrl-Z, `fg`), the event
//! loop (crossterm input polled with a tick, worker outcomes applied as they arrive) and
//! what a key or the mouse does. The backend and the event source are injected, so the
//! loop also runs on a TestBackend.

use super::app::{App, Command, Options};
use super::colors::Colors;
use super::error::ExplorerError;
use super::export;
use super::keymap::action_in;
use super::view::{self, Spot};
use crate::command::keymap::Action;
use crate::command::mode::Start;
use crate::present::theme::Theme;
use crossterm::event::{
    self, DisableBracketedPaste, DisableMouseCapture, EnableBracketedPaste, EnableMouseCapture,
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use crossterm::terminal::EnterAlternateScreen;
use ratatui::Terminal;
use ratatui::backend::Backend;
use ratatui::layout::Rect;
use signal_hook::consts::{SIGCONT, SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGTSTP};
use signal_hook::iterator::Signals;
use std::io::Write;
use std::time::{Duration, Instant};

/// The clock of continuous stepping and of the spinner.
pub const TICK: Duration = Duration::from_millis(40);
/// How often outcomes are looked for while work is in flight.
const BUSY_POLL: Duration = Duration::from_millis(8);
/// How long the loop waits for more input before it draws what it took in: a burst or a
/// paste is read to its end first (crossterm's reader gives nothing on a zero timeout
/// beyond what it parsed already), so it costs one frame, not one per key.
const DRAIN: Duration = Duration::from_millis(1);

/// Where events come from: the terminal, or a script.
pub trait Events {
    /// The next event within `timeout`, or None.
    fn next(&mut self, timeout: Duration) -> Result<Option<Event>, ExplorerError>;

    /// Whether the whole screen must be drawn anew (after a suspend: what ratatui drew
    /// last is no longer there).
    fn take_redraw(&mut self) -> bool {
        false
    }
}

/// crossterm's event queue, and the signals that concern the terminal: SIGTERM, SIGHUP,
/// SIGINT and SIGQUIT restore it and end the process as the signal would; SIGTSTP (and
/// Ctrl-Z, which raw mode delivers as a key) restores it and stops; SIGCONT takes it back.
pub struct Crossterm {
    signals: Signals,
    redraw: bool,
}

impl Crossterm {
    pub fn new() -> Result<Self, ExplorerError> {
        // a signal the process was started ignoring (nohup's SIGHUP) stays ignored
        let watched: Vec<i32> = [SIGTERM, SIGHUP, SIGINT, SIGQUIT, SIGTSTP, SIGCONT]
            .into_iter()
            .filter(|&signal| !crate::command::output::ignored(signal))
            .collect();
        let signals = Signals::new(&watched).map_err(ExplorerError::Signals)?;
        Ok(Self {
            signals,
            redraw: false,
        })
    }

    fn take_signals(&mut self) {
        let arrived: Vec<i32> = self.signals.pending().collect();
        for signal in arrived {
            match signal {
                SIGTSTP => self.suspend(),
                SIGCONT => {
                    take_back();
                    self.redraw = true;
                }
                fatal => {
                    give_back();
                    let _ = signal_hook::low_level::emulate_default_handler(fatal);
                    std::process::exit(128 + fatal);
                }
            }
        }
    }

    /// SIGTSTP: the shell's screen back, the process stopped; on `fg`, the explorer back.
    fn suspend(&mut self) {
        give_back();
        let _ = signal_hook::low_level::emulate_default_handler(SIGTSTP);
        take_back();
        self.redraw = true;
    }
}

/// Whether the terminal we read has hung up (its window closed, the ssh connection or the
/// tmux server gone): then no key can come again. A process that ignores SIGHUP (nohup)
/// learns it here; one that does not is ended by the signal first.
fn hung_up() -> bool {
    // crossterm reads standard input when it is a terminal (else /dev/tty, which a closed
    // window takes with it too)
    // SAFETY: isatty and poll only read the descriptor's state; `fds` lives across the call.
    unsafe {
        if libc::isatty(libc::STDIN_FILENO) != 1 {
            return false;
        }
        let mut fds = libc::pollfd {
            fd: libc::STDIN_FILENO,
            events: 0,
            revents: 0,
        };
        libc::poll(&mut fds, 1, 0) == 1 && fds.revents & (libc::POLLHUP | libc::POLLERR) != 0
    }
}

impl Events for Crossterm {
    fn next(&mut self, timeout: Duration) -> Result<Option<Event>, ExplorerError> {
        self.take_signals();
        if hung_up() {
            return Err(ExplorerError::HungUp);
        }
        if !event::poll(timeout).map_err(|e| ExplorerError::Terminal(e.to_string()))? {
            return Ok(None);
        }
        let event = event::read().map_err(|e| ExplorerError::Terminal(e.to_string()))?;
        if event == Event::Key(KeyEvent::new(KeyCode::Char('z'), KeyModifiers::CONTROL)) {
            // what the terminal does with Ctrl-Z outside raw mode: SIGTSTP to the whole
            // foreground job (a shell script around the explorer stops too); ours arrives
            // as a signal and suspends in `take_signals`. The screen goes back first, so
            // it is the shell's before the shell says the job stopped.
            give_back();
            // SAFETY: kill(0, ...) only sends a signal to our own process group.
            unsafe { libc::kill(0, SIGTSTP) };
            return Ok(None);
        }
        Ok(Some(event))
    }

    fn take_redraw(&mut self) -> bool {
        std::mem::take(&mut self.redraw)
    }
}

/// The terminal as the shell had it: no mouse capture (the shell would receive the
/// mouse's escape codes), no bracketed paste (the shell's pastes would arrive framed),
/// raw mode off, the main screen, the cursor shown.
fn give_back() {
    release_input();
    ratatui::restore();
    let mut out = std::io::stdout();
    let _ = crossterm::execute!(out, crossterm::cursor::Show);
    let _ = out.flush();
}

/// The explorer's terminal again: raw mode, the alternate screen, no cursor, the mouse
/// captured, pastes framed.
fn take_back() {
    let _ = crossterm::terminal::enable_raw_mode();
    let mut out = std::io::stdout();
    let _ = crossterm::execute!(
        out,
        EnterAlternateScreen,
        crossterm::cursor::Hide,
        EnableMouseCapture,
        EnableBracketedPaste
    );
}

/// Mouse reporting and bracketed paste off (what every way out does first).
fn release_input() {
    let mut out = std::io::stdout();
    let _ = crossterm::execute!(out, DisableMouseCapture, DisableBracketedPaste);
    let _ = out.flush();
}

/// Mouse reporting and bracketed paste on (a paste then arrives as one event, not as keys
/// that would act), with a panic hook that turns both off again before ratatui's own
/// (which restores the rest of the terminal, then prints the message).
fn capture_input() {
    let restore = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        release_input();
        restore(info);
    }));
    let _ = crossterm::execute!(std::io::stdout(), EnableMouseCapture, EnableBracketedPaste);
}

/// Opens the explorer full screen, the mouse captured and pastes framed, until the user
/// quits. The terminal is restored on every way out: quit, an error, a panic (our hook
/// releases the mouse and the paste mode, then ratatui's restores the rest before the
/// message), Ctrl-C (raw mode delivers it as a key, which quits), and the signals
/// [`Crossterm`] watches.
pub fn run(start: &Start, theme: Theme) -> Result<(), ExplorerError> {
    let options = Options {
        deterministic: false,
        colors: Colors::detect(),
    };
    if crate::command::output::stdout_was_closed() {
        return Err(ExplorerError::StdoutClosed);
    }
    // memory that is not there refuses the work before the terminal is taken (an
    // allocation failure would abort with it raw)
    let estimate = crate::command::guard::Estimate::run(&start.params, start.steps);
    estimate.check_memory(&crate::command::guard::memory_flags(&start.params))?;
    let mut events = Crossterm::new()?;
    let mut terminal = ratatui::try_init().map_err(ExplorerError::Open)?;
    capture_input();
    let result = {
        let mut app = App::start(start, theme, options);
        app.set_export_prompt(true);
        event_loop(&mut terminal, &mut app, &mut events)
    };
    give_back();
    result
}

/// Handles one event on the screen last drawn on `area` (where the mouse points); true if
/// the screen must be redrawn.
pub fn handle(app: &mut App, event: &Event, area: Rect) -> bool {
    match event {
        // Esc goes back from the help, a figure, the self-similarity view before it quits
        // the prompt line of `e` takes every key while it is open
        Event::Key(key) if app.prompt().is_some() => {
            if let Some(command) = app.prompt_key(key) {
                perform(app, command);
            }
            true
        }
        Event::Key(key) => match action_in(key, app.scopes()) {
            Some(action) => {
                act(app, action);
                true
            }
            None => false,
        },
        // pasted text is never taken as keys: it goes into the prompt line when one is
        // open, and is said to be ignored otherwise
        Event::Paste(text) => {
            app.paste(text);
            true
        }
        Event::Mouse(mouse) => point(app, mouse, area),
        Event::Resize(..) => true,
        _ => false,
    }
}

/// The mouse: a left click on the chart's plot puts the l cursor in that column, one on a
/// parameter row selects it; the wheel over the plot zooms in (up) or out (down) around
/// the l under the pointer, which becomes the cursor, and over the parameters scrolls them. Anything else (moves, drags, other
/// buttons, a click where nothing is, the help shown) does nothing. True if it did.
fn point(app: &mut App, mouse: &MouseEvent, area: Rect) -> bool {
    let zoom = match mouse.kind {
        MouseEventKind::Down(MouseButton::Left) => None,
        MouseEventKind::ScrollUp => Some(Action::ZoomIn),
        MouseEventKind::ScrollDown => Some(Action::ZoomOut),
        _ => return false,
    };
    // the wheel over the parameters panel scrolls it
    if zoom.is_some()
        && view::areas(app, area)
            .is_some_and(|a| a.params.contains((mouse.column, mouse.row).into()))
        && !app.help_shown()
    {
        app.scroll_params(mouse.kind == MouseEventKind::ScrollUp);
        return true;
    }
    match (view::spot(app, area, mouse.column, mouse.row), zoom) {
        (Some(Spot::Chart { l }), zoom) => {
            app.set_cursor_at(l);
            if let Some(action) = zoom {
                act(app, action);
            }
            true
        }
        (Some(Spot::Param(index)), None) => {
            app.select_param(index);
            true
        }
        _ => false,
    }
}

/// An action, and the command it asks for performed.
fn act(app: &mut App, action: Action) {
    if let Some(command) = app.update(action) {
        perform(app, command);
    }
}

/// Does what an update asked for (the app itself touches no files).
pub fn perform(app: &mut App, command: Command) {
    match command {
        Command::Export => {
            let outcome = export::export(app);
            app.report(outcome);
        }
        Command::AskExportPath => {
            let path = export::default_path(app);
            app.open_prompt(&path);
        }
        Command::ExportTo(path) => {
            let outcome = export::export_to(app, &path);
            app.prompt_answered(outcome);
        }
    }
}

/// Draws, waits for input (or work to finish, or the tick), and repeats until `quit`.
pub fn event_loop<B: Backend>(
    terminal: &mut Terminal<B>,
    app: &mut App,
    events: &mut impl Events,
) -> Result<(), ExplorerError> {
    let mut dirty = true;
    let mut last_tick = Instant::now();
    // the screen as last drawn, where the mouse points
    let mut area = Rect::default();
    loop {
        if events.take_redraw() {
            terminal
                .clear()
                .map_err(|e| ExplorerError::Terminal(e.to_string()))?;
            dirty = true;
        }
        if dirty {
            area = terminal
                .draw(|frame| view::render(app, frame))
                .map_err(|e| ExplorerError::Terminal(e.to_string()))?
                .area;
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
            dirty |= handle(app, &event, area);
            // take in everything already typed before drawing again
            while let Some(event) = events.next(DRAIN)? {
                dirty |= handle(app, &event, area);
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
