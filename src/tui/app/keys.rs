//! Keys in: `update`, the action table's effects, the prompt line of `e`, going back.

use super::{App, Command, PARAMS, Param, Prompt, PromptFor, Screen};
use crate::command::keymap::{Action, Scope};
use crate::engine::systems::SystemId;
use crate::tui::error::ExportError;
use crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};
use std::path::{Path, PathBuf};

impl App {
    /// Keys in, state out; what the runner must do besides, if anything.
    pub fn update(&mut self, action: Action) -> Option<Command> {
        let in_basin = matches!(self.screen, Screen::Basin { .. });
        let command = self.act(action);
        if in_basin && !matches!(self.screen, Screen::Basin { .. }) {
            self.left_basin();
        }
        command
    }

    fn act(&mut self, action: Action) -> Option<Command> {
        match action {
            Action::Quit => self.quit = true,
            Action::Back => self.back(),
            Action::Help => self.help = !self.help,
            Action::Step => self.step(),
            Action::ClearQueue => self.clear_queue(),
            Action::RunPause => {
                if self.episode.done() {
                    self.complain("the episode is over · R resets");
                } else {
                    self.running = !self.running;
                    self.say(if self.running { "running" } else { "paused" });
                    self.tick();
                }
            }
            Action::Reset => {
                self.reset();
                self.say("episode reset");
            }
            Action::SwitchController => self.adjust(Param::Controller, 1),
            Action::SwitchOptimizer => self.adjust(Param::Optimizer, 1),
            Action::GammaDown => self.adjust(Param::Gamma, -1),
            Action::GammaUp => self.adjust(Param::Gamma, 1),
            Action::DegreeDown => self.adjust(Param::Degree, -1),
            Action::DegreeUp => self.adjust(Param::Degree, 1),
            Action::OrderDown => self.adjust(Param::Order, -1),
            Action::OrderUp => self.adjust(Param::Order, 1),
            Action::HorizonDown => self.adjust(Param::Horizon, -1),
            Action::HorizonUp => self.adjust(Param::Horizon, 1),
            Action::SelectPrev => {
                self.selected = (self.selected + PARAMS.len() - 1) % PARAMS.len();
            }
            Action::SelectNext => self.selected = (self.selected + 1) % PARAMS.len(),
            Action::Increase => self.adjust(self.selected_param(), 1),
            Action::Decrease => self.adjust(self.selected_param(), -1),
            Action::EditParam => self.open_param_prompt(),
            Action::CursorLeft => self.move_cursor(-1.0),
            Action::CursorRight => self.move_cursor(1.0),
            Action::ZoomIn => self.zoom_in(),
            Action::ZoomOut => self.zoom_out(),
            Action::NextPreset => self.adjust(Param::Preset, 1),
            Action::NextActions => self.adjust(Param::Actions, 1),
            Action::NextTheme => {
                self.looks.theme_index = (self.looks.theme_index + 1) % self.looks.themes.len();
                let name = self.theme().name.clone();
                self.say(format!("theme {name}"));
            }
            Action::NextMarker => {
                self.looks.marker = self.looks.marker.next();
                self.say(format!("marker {}", self.looks.marker.name()));
            }
            Action::ToggleSpectrum => {
                self.show_spectrum = !self.show_spectrum;
                self.say(if self.show_spectrum {
                    "spectrum panel shown (needs a terminal 100 columns wide)"
                } else {
                    "spectrum panel hidden"
                });
            }
            Action::ToggleOptimum => {
                if self.params().system.is_finite() {
                    self.show_optimum = !self.show_optimum;
                    self.say(if self.show_optimum {
                        "board: π* in every cell, V* at the agent"
                    } else {
                        "board: V* and π* hidden"
                    });
                } else {
                    self.say(format!(
                        "V* and π* are known on the finite systems only ({})",
                        SystemId::finite_ids()
                    ));
                }
            }
            Action::SelfSimilarity => self.toggle_selfsim(),
            Action::NextFigure => self.next_figure(),
            Action::FigureParams => self.switch_figure_params(),
            Action::Basin => self.toggle_basin(),
            Action::Export if self.setup.ask_export_path => {
                return Some(Command::AskExportPath);
            }
            Action::Export => return Some(Command::Export),
            Action::CursorToMin => self.cursor_to_min(),
            Action::DeeperSearch => self.search_deeper(),
        }
        None
    }

    /// The outcome of a command, on the status line (an error as one).
    pub fn report(&mut self, outcome: Result<String, ExportError>) {
        match outcome {
            Ok(message) => self.say(message),
            Err(error) => self.complain(error.to_string()),
        }
    }

    /// Opens the prompt line of `e` with `path` to edit.
    pub fn open_prompt(&mut self, path: &Path) {
        self.prompt = Some(Prompt {
            input: tui_input::Input::new(path.display().to_string()),
            purpose: PromptFor::Export,
        });
        self.say("Enter writes the SVG · Esc cancels");
    }

    /// Opens the prompt line with the selected parameter's value (as its flag writes it)
    /// to edit.
    fn open_param_prompt(&mut self) {
        let param = self.selected_param();
        let value = crate::command::cli::flag_text(&self.params, param.name());
        self.prompt = Some(Prompt {
            input: tui_input::Input::new(value),
            purpose: PromptFor::Param(param),
        });
        self.say(format!(
            "type a value for {} as --{} takes it · Enter sets it · Esc cancels",
            param.name(),
            param.name()
        ));
    }

    /// Scrolls the parameters panel by moving the selection one row (the mouse wheel over
    /// it), stopping at the first and the last row.
    pub fn scroll_params(&mut self, up: bool) {
        self.selected = if up {
            self.selected.saturating_sub(1)
        } else {
            (self.selected + 1).min(PARAMS.len() - 1)
        };
    }

    /// A key while the prompt is open: Enter asks for the file, Esc closes the prompt,
    /// Ctrl-C quits, anything else edits the line.
    pub fn prompt_key(&mut self, key: &KeyEvent) -> Option<Command> {
        use tui_input::backend::crossterm::EventHandler;
        let prompt = self.prompt.as_mut()?;
        if key.kind == KeyEventKind::Release {
            return None;
        }
        match key.code {
            KeyCode::Enter => {
                let text = prompt.input.value().trim().to_string();
                match prompt.purpose {
                    PromptFor::Param(param) => {
                        if self.type_param(param, &text) {
                            self.prompt = None;
                        }
                        None
                    }
                    PromptFor::Export if text.is_empty() => {
                        self.complain("export: type the path of a new .svg file, or Esc");
                        None
                    }
                    PromptFor::Export => Some(Command::ExportTo(
                        crate::command::output::expand_home(&PathBuf::from(text)),
                    )),
                }
            }
            KeyCode::Esc => {
                let said = match prompt.purpose {
                    PromptFor::Export => "export cancelled".to_string(),
                    PromptFor::Param(param) => format!("{} unchanged", param.name()),
                };
                self.prompt = None;
                self.say(said);
                None
            }
            KeyCode::Char('c') if key.modifiers.contains(KeyModifiers::CONTROL) => {
                self.quit = true;
                None
            }
            _ => {
                prompt
                    .input
                    .handle_event(&crossterm::event::Event::Key(*key));
                None
            }
        }
    }

    /// Pasted text (the terminal's bracketed paste): into the prompt line where one is open,
    /// at its cursor, up to the first line break (what follows it is dropped: a paste never
    /// answers the prompt nor runs as keys); control characters are left out. With no
    /// prompt open the paste is ignored, and the status line says so.
    pub fn paste(&mut self, text: &str) {
        use tui_input::InputRequest;
        let Some(prompt) = self.prompt.as_mut() else {
            self.say("paste ignored: it goes into a prompt (Enter on a parameter row, or e)");
            return;
        };
        let (line, rest) = text
            .split_once(['\r', '\n'])
            .map_or((text, ""), |(line, rest)| (line, rest));
        for c in line.chars().filter(|c| !c.is_control()) {
            prompt.input.handle(InputRequest::InsertChar(c));
        }
        if !rest.trim().is_empty() {
            self.say("pasted the first line only, the rest dropped · Esc cancels");
        }
    }

    /// The outcome of writing the prompt's file: done closes the prompt; a failure (the
    /// file exists, no such folder) is said and the prompt stays open for another path.
    pub fn prompt_answered(&mut self, outcome: Result<String, ExportError>) {
        if outcome.is_ok() {
            self.prompt = None;
        }
        self.report(outcome);
    }

    /// Selects the parameter `index` of [`PARAMS`] (a click on its row); any other index
    /// is ignored.
    pub fn select_param(&mut self, index: usize) {
        if index < PARAMS.len() {
            self.selected = index;
        }
    }

    /// Whether something is open to go back from (the help, a figure, the basin map, the
    /// self-similarity view): there the keymap gives Esc its `Back` meaning instead of `Quit`.
    pub fn can_go_back(&self) -> bool {
        self.help || self.screen != Screen::Chart
    }

    /// The keymap's scopes that hold now besides [`Scope::Always`], first looked up first: a
    /// figure's keys while one is shown, Esc's `Back` while something is open, Esc's
    /// clearing of the queue while steps are queued.
    pub fn scopes(&self) -> &'static [Scope] {
        use Scope::{Figure, Open, Queued};
        let queued = self.queued_steps > 0;
        match (self.screen.figure().is_some(), self.can_go_back(), queued) {
            (true, _, false) => &[Figure, Open],
            (true, _, true) => &[Figure, Open, Queued],
            (false, true, false) => &[Open],
            (false, true, true) => &[Open, Queued],
            (false, false, false) => &[],
            (false, false, true) => &[Queued],
        }
    }

    /// Closes the help, else the figure, the basin map or the self-similarity view shown.
    fn back(&mut self) {
        if self.help {
            self.help = false;
            return;
        }
        match self.screen {
            Screen::Figure { .. } => self.close_figure(),
            Screen::Basin { .. } => self.close_basin(),
            Screen::SelfSim => self.toggle_selfsim(),
            Screen::Chart => {}
        }
    }
}
