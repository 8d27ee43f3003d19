//! Scripted sessions (`--script FILE --snapshot FILE|- --size WxH`): a key script replayed
//! against the real [`App`] on a ratatui TestBackend, and the final screen written as text
//! (or, to a `.svg` file, as a picture of its cells and colours).
//!
//! # Script format
//! One command a line; surrounding spaces are ignored, and so is a comment after ` #`:
//! - a key as the keymap names it: `space`, `enter`, `esc`, `left`, `right`, `up`, `down`,
//!   `tab`, `backspace`, `ctrl-c` (any `ctrl-LETTER`), or one printable character (`q`, `G`,
//!   `?`, `+`...); names are case-insensitive, single characters are not;
//! - `wait`: until no computation is in flight (every outcome of the worker applied);
//! - `wait N`: until N more outcomes of the worker are applied (or none is in flight), for a
//!   screen part-way through a long computation (the basin map arrives a row an outcome);
//! - `resize WxH`: the virtual terminal takes that size (as a terminal resize does);
//! - `click COL ROW`: a left click on the cell at column COL, row ROW (from 0, the top left
//!   cell being `click 0 0`), as the mouse gives it;
//! - `wheel up|down COL ROW`: the mouse wheel turned there;
//! - blank lines, and lines starting with `#` (comments).
//!
//! The script ends with an implicit `wait`, unless its last command is a `wait N` (whose
//! screen, part-way through the work, is then the one written). A bad line is an error naming its number and its
//! text, found before anything is replayed.
//!
//! # Determinism
//! The snapshot depends on the script, the flags and nothing else (not the machine, the
//! thread count or the timing):
//! - the app runs in deterministic mode (no compute times, no spinner phase);
//! - the worker's results are taken in only at a `wait` (and at the end). Between two waits
//!   keys act on the state as of the last wait, as if typed faster than anything computes:
//!   `space` `space` asks for one step (the second finds it in flight), while `space` `wait`
//!   `space` `wait` takes two;
//! - a replay has no clock: nothing happens on ticks. `r` takes its first step at once, as in
//!   the explorer, but continuous stepping needs the clock; step with `space` and `wait`.
//!
//! Keys and the mouse go through the explorer's own event handler ([`terminal::handle`]), so `esc` closes
//! the help before it quits. Once a key quits (`q`, `esc`, `ctrl-c`), the rest of the script
//! is not replayed; the final screen (after the implicit wait) is still written.

use super::app::{App, Options};
use super::colors::Colors;
use super::error::{ExplorerError, LineError, ScriptError};
use super::picture;
use super::terminal;
use super::{buffer_text, view};
use crate::command::mode::{MAX_SIZE, ScriptOptions, Size, Start};
use crate::present::theme::Theme;
use crossterm::event::{
    Event, KeyCode, KeyEvent, KeyModifiers, MouseButton, MouseEvent, MouseEventKind,
};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

/// One command of a script.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Command {
    Key(KeyEvent),
    Wait,
    /// Takes in this many outcomes.
    WaitFor(usize),
    Resize(Size),
    /// A click or the wheel, at a cell of the screen.
    Mouse(MouseEvent),
}

/// A parsed script: its commands with the line each came from (1-based).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Script {
    pub commands: Vec<(usize, Command)>,
}

/// A key by name, as the script writes it.
pub fn key(name: &str) -> Option<KeyEvent> {
    let mut chars = name.chars();
    if let (Some(c), None) = (chars.next(), chars.clone().next()) {
        if c.is_control() || c == ' ' {
            return None;
        }
        // shifted characters arrive as themselves, with Shift, as from a terminal
        let modifiers = if c.is_uppercase() {
            KeyModifiers::SHIFT
        } else {
            KeyModifiers::NONE
        };
        return Some(KeyEvent::new(KeyCode::Char(c), modifiers));
    }
    let lower = name.to_ascii_lowercase();
    let code = match lower.as_str() {
        "space" => KeyCode::Char(' '),
        "enter" => KeyCode::Enter,
        "esc" => KeyCode::Esc,
        "left" => KeyCode::Left,
        "right" => KeyCode::Right,
        "up" => KeyCode::Up,
        "down" => KeyCode::Down,
        "tab" => KeyCode::Tab,
        "backspace" => KeyCode::Backspace,
        _ => {
            let letter = lower.strip_prefix("ctrl-")?;
            let mut chars = letter.chars();
            return match (chars.next(), chars.next()) {
                (Some(c), None) if c.is_ascii_alphabetic() => {
                    Some(KeyEvent::new(KeyCode::Char(c), KeyModifiers::CONTROL))
                }
                _ => None,
            };
        }
    };
    Some(KeyEvent::new(code, KeyModifiers::NONE))
}

/// What `click` and `wheel` take: a cell of the largest screen `resize` allows.
fn cell_expected() -> LineError {
    LineError::Cell {
        columns: MAX_SIZE.width,
        rows: MAX_SIZE.height,
    }
}

fn command(text: &str) -> Result<Command, LineError> {
    if text == "wait" {
        return Ok(Command::Wait);
    }
    if let Some(count) = text.strip_prefix("wait ") {
        return match count.trim().parse::<usize>() {
            Ok(n) if n > 0 => Ok(Command::WaitFor(n)),
            _ => Err(LineError::WaitCount),
        };
    }
    if let Some(size) = text.strip_prefix("resize") {
        if size.starts_with(char::is_whitespace) {
            return Size::parse(size)
                .map(Command::Resize)
                .map_err(LineError::Size);
        }
        if size.is_empty() {
            return Err(LineError::ResizeSize);
        }
    }
    let mut words = text.split_whitespace();
    let kind = match words.next() {
        Some("click") => Some(MouseEventKind::Down(MouseButton::Left)),
        Some("wheel") => match words.next() {
            Some("up") => Some(MouseEventKind::ScrollUp),
            Some("down") => Some(MouseEventKind::ScrollDown),
            _ => return Err(LineError::Wheel),
        },
        _ => None,
    };
    if let Some(kind) = kind {
        // a cell of the largest screen `resize` makes; one past it could never be clicked
        let cell: Vec<Option<u16>> = words.map(|w| w.parse().ok()).collect();
        let [Some(column), Some(row)] = cell[..] else {
            return Err(cell_expected());
        };
        if column >= MAX_SIZE.width || row >= MAX_SIZE.height {
            return Err(cell_expected());
        }
        return Ok(Command::Mouse(MouseEvent {
            kind,
            column,
            row,
            modifiers: KeyModifiers::NONE,
        }));
    }
    key(text).map(Command::Key).ok_or(LineError::Unknown)
}

/// The longest bad line an error shows whole.
const SHOWN_CHARS: usize = 60;

/// A bad line as an error shows it: the first [`SHOWN_CHARS`] characters and "…".
fn shortened(line: &str) -> String {
    match line.char_indices().nth(SHOWN_CHARS) {
        Some((at, _)) => format!("{}…", &line[..at]),
        None => line.to_string(),
    }
}

/// Parses a script; `name` (the file as given) starts the error:
/// `--script NAME: line N: "TEXT": expected ...`.
pub fn parse(name: &str, text: &str) -> Result<Script, ScriptError> {
    let mut script = Script::default();
    // an editor's byte-order mark is not a command
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    for (i, raw) in text.lines().enumerate() {
        let number = i + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        // a comment after the command: ` #...` (the key `#` alone is a comment line)
        let line = match line.find(" #").or_else(|| line.find("\t#")) {
            Some(at) => line[..at].trim_end(),
            None => line,
        };
        let command = command(line).map_err(|problem| ScriptError::Line {
            name: name.to_string(),
            number,
            line: shortened(line),
            problem,
        })?;
        script.commands.push((number, command));
    }
    Ok(script)
}

/// Replays a script against the app on a virtual terminal of `size`, after the start's
/// controller steps (`--steps`); the final screen as text, one line per row.
/// `e` writes its SVG files into the start's export folder, under free default names.
pub fn replay(
    script: &Script,
    start: &Start,
    theme: Theme,
    size: Size,
) -> Result<String, ExplorerError> {
    replay_screen(script, start, theme, size).map(|buffer| buffer_text(&buffer))
}

/// As [`replay`], the final screen as its cells (characters, colours, styles).
pub fn replay_screen(
    script: &Script,
    start: &Start,
    theme: Theme,
    size: Size,
) -> Result<Buffer, ExplorerError> {
    replay_keeping(script, start, theme, size, None)
}

/// As [`replay_screen`], `e` leaving `snapshot` (written after the replay) alone: its
/// default name moves on to `-2`, `-3`... as it does past an existing file.
fn replay_keeping(
    script: &Script,
    start: &Start,
    theme: Theme,
    size: Size,
    snapshot: Option<&std::path::Path>,
) -> Result<Buffer, ExplorerError> {
    let options = Options {
        deterministic: true,
        colors: Colors::TrueColor,
    };
    let mut app = App::start(start, theme, options);
    if let Some(path) = snapshot {
        app.keep_free(path);
    }
    app.wait_idle();
    let mut terminal = Terminal::new(TestBackend::new(size.width, size.height))
        .map_err(|e| ExplorerError::Virtual(e.to_string()))?;
    let draw = |terminal: &mut Terminal<TestBackend>, app: &App| {
        terminal
            .draw(|frame| view::render(app, frame))
            .map(drop)
            .map_err(|e| ExplorerError::Virtual(e.to_string()))
    };
    draw(&mut terminal, &app)?;
    for (_, command) in &script.commands {
        // the screen as last drawn
        let area = terminal.get_frame().area();
        match command {
            Command::Key(key) => {
                terminal::handle(&mut app, &Event::Key(*key), area);
            }
            Command::Mouse(mouse) => {
                terminal::handle(&mut app, &Event::Mouse(*mouse), area);
            }
            Command::Wait => app.wait_idle(),
            Command::WaitFor(n) => app.wait_for(*n),
            Command::Resize(size) => {
                terminal.backend_mut().resize(size.width, size.height);
                terminal
                    .autoresize()
                    .map_err(|e| ExplorerError::Virtual(e.to_string()))?;
                terminal::handle(&mut app, &Event::Resize(size.width, size.height), area);
            }
        }
        if app.has_quit() {
            break;
        }
        draw(&mut terminal, &app)?;
    }
    if !matches!(script.commands.last(), Some((_, Command::WaitFor(_)))) {
        app.wait_idle();
    }
    draw(&mut terminal, &app)?;
    Ok(terminal.backend().buffer().clone())
}

/// `--script FILE --snapshot FILE|-`: every path is checked and the script parsed before
/// anything is replayed; the screen is written atomically (or to stdout).
pub fn run(options: &ScriptOptions) -> Result<(), ExplorerError> {
    use crate::command::output::{self, Target};
    output::remove_temporaries_on_signal()?;
    let path = &options.script;
    let name = path.display().to_string();
    let text = if path.is_dir() {
        Err(ScriptError::Directory(path.clone()))
    } else {
        std::fs::read_to_string(path).map_err(|error| match error.kind() {
            std::io::ErrorKind::NotFound => ScriptError::Missing(path.clone()),
            _ => ScriptError::Unreadable {
                path: path.clone(),
                error,
            },
        })
    }?;
    let script = parse(&name, &text)?;
    let target = Target::parse("snapshot", &options.snapshot, None)?;
    let theme = Theme::load(options.theme.as_deref().unwrap_or("default"))?;
    let estimate = crate::command::guard::Estimate::run(&options.start.params, options.start.steps);
    estimate.check_memory(&crate::command::guard::memory_flags(&options.start.params))?;
    if let Some(note) = crate::command::guard::note(&estimate) {
        eprintln!("{note}");
    }
    let screen = replay_keeping(
        &script,
        &options.start,
        theme.clone(),
        options.size,
        target.path(),
    )?;
    // a picture for a `.svg` file, the text otherwise
    let bytes = if options.snapshot.to_ascii_lowercase().ends_with(".svg") {
        picture::svg(&screen, &theme)
    } else {
        buffer_text(&screen)
    };
    Ok(target.write("snapshot", bytes.as_bytes())?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_by_name() {
        assert_eq!(key("space"), Some(KeyEvent::from(KeyCode::Char(' '))));
        assert_eq!(key("Esc"), Some(KeyEvent::from(KeyCode::Esc)));
        assert_eq!(
            key("ctrl-c"),
            Some(KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL))
        );
        assert_eq!(
            key("G"),
            Some(KeyEvent::new(KeyCode::Char('G'), KeyModifiers::SHIFT))
        );
        assert_eq!(key("?"), Some(KeyEvent::from(KeyCode::Char('?'))));
        assert_eq!(key("é"), Some(KeyEvent::from(KeyCode::Char('é'))));
        assert_eq!(key("foo"), None);
        assert_eq!(key("ctrl-"), None);
        assert_eq!(key("ctrl-cc"), None);
    }

    #[test]
    fn parse_lines_comments_and_errors() {
        let script = parse(
            "s.keys",
            "# start\n\nspace\nwait  # let it land\n  resize 80x24\nq\n",
        )
        .unwrap();
        assert_eq!(
            script.commands,
            vec![
                (3, Command::Key(KeyEvent::from(KeyCode::Char(' ')))),
                (4, Command::Wait),
                (
                    5,
                    Command::Resize(Size {
                        width: 80,
                        height: 24
                    })
                ),
                (6, Command::Key(KeyEvent::from(KeyCode::Char('q')))),
            ]
        );
        let error = parse("demo.keys", "space\nwait\nfoo\n")
            .unwrap_err()
            .to_string();
        assert!(
            error.starts_with("--script demo.keys: line 3: \"foo\": expected a key (space"),
            "{error}"
        );
        let error = parse("s.keys", "resize 5x5").unwrap_err().to_string();
        assert!(
            error.contains("line 1: \"resize 5x5\": expected WxH"),
            "{error}"
        );
        let error = parse("s.keys", "resize").unwrap_err().to_string();
        assert!(error.contains("expected resize WxH"), "{error}");
    }

    #[test]
    fn clicks_and_the_wheel() {
        let at = |kind, column, row| {
            Command::Mouse(MouseEvent {
                kind,
                column,
                row,
                modifiers: KeyModifiers::NONE,
            })
        };
        let script = parse(
            "m.keys",
            "click 40 12\nwheel up 0 0  # zoom\nwheel down 7 3\n",
        )
        .unwrap();
        assert_eq!(
            script.commands,
            vec![
                (1, at(MouseEventKind::Down(MouseButton::Left), 40, 12)),
                (2, at(MouseEventKind::ScrollUp, 0, 0)),
                (3, at(MouseEventKind::ScrollDown, 7, 3)),
            ]
        );
        for bad in [
            "click",
            "click 1",
            "click 1 2 3",
            "click -1 0",
            "click 70000 0",
            "click 65536 0",
            "click 1000 0",
            "click 0 500",
            "click a b",
        ] {
            let error = parse("m.keys", bad).unwrap_err().to_string();
            assert!(
                error.contains(&format!("line 1: {bad:?}: expected a column and a row")),
                "{error}"
            );
            assert!(
                error.contains("the column 0..=999 and the row 0..=499"),
                "{error}"
            );
        }
        // the last cell of the largest screen is taken
        assert!(parse("m.keys", "click 999 499").is_ok());
        for bad in ["wheel", "wheel left 1 2", "wheel 1 2"] {
            let error = parse("m.keys", bad).unwrap_err().to_string();
            assert!(
                error.contains("expected wheel up COL ROW or wheel down COL ROW"),
                "{error}"
            );
        }
    }
}
