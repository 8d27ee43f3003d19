//! The explorer's basin map (`b`): the same numbers as `--figure basin`, filled in row by
//! row, Esc cancels, a finished map is kept until a parameter changes, cells in the theme's
//! heat colours, the current state marked.

use crate::common::{OPTIONS, buffer};
use scorelife::analysis::basin::{self, Basin, Grid, GridAxis, Var};
use scorelife::engine::coords::Coords;
use scorelife::engine::systems::SystemId;

const THETA: Var = Var {
    system: SystemId::CartPole,
    index: 2,
};
const THETA_DOT: Var = Var {
    system: SystemId::CartPole,
    index: 3,
};
use scorelife::engine::params::{ControllerKind, Params, Preset};
use scorelife::present::theme::Theme;
use scorelife::tui::app::{BasinSetup, Screen};
use scorelife::tui::colors::Colors;

use scorelife::tui::worker::Kind;
use scorelife::tui::{Action, App, Options};

/// A 5 × 4 grid of short episodes, so each test takes a moment.
const SETUP: BasinSetup = BasinSetup {
    grid: Grid {
        x: GridAxis {
            var: THETA,
            lo: -0.16,
            hi: 0.16,
            cells: 5,
        },
        y: GridAxis {
            var: THETA_DOT,
            lo: -1.5,
            hi: 1.5,
            cells: 4,
        },
        base: Coords::of([0.0; 4]),
    },
    steps: 30,
};

fn quick() -> Params {
    Params {
        samples: 30,
        horizon: 40,
        order: 7,
        replan: 7,
        ..Preset::ApproxPaper.params()
    }
}

fn app() -> App {
    let mut app = App::new(quick(), Theme::builtin("default").unwrap(), OPTIONS);
    app.set_basin_setup(SETUP);
    app.wait_idle();
    app
}

#[test]
fn the_map_is_the_headless_one_row_by_row() {
    let mut app = app();
    app.update(Action::Basin);
    assert!(matches!(app.screen(), Screen::Basin { .. }));
    assert!(app.busy_with(Kind::Basin));
    // one row at a time: after one outcome, one row of each map
    app.wait_for(1);
    let view = app.latest().basin.as_ref().expect("map");
    assert_eq!(view.rows_done(), 1);
    assert!(!view.finished());
    app.wait_idle();
    let view = app.latest().basin.as_ref().expect("map");
    assert!(view.finished());
    let headless = Basin::compute(
        &basin::pair_of(&quick()),
        SETUP.grid,
        SETUP.steps,
        &|_, _| {},
        &basin::Cancel::NEVER,
    )
    .expect("basin");
    assert_eq!(view.maps, headless.maps);
    assert!(app.status().text.starts_with("basin map done: approx "));
}

#[test]
fn esc_cancels_and_a_finished_map_is_kept_until_a_parameter_changes() {
    let mut app = app();
    app.update(Action::Basin);
    app.wait_for(1);
    // Esc part-way: back to the chart, the map dropped, its work superseded
    app.update(Action::Back);
    assert_eq!(app.screen(), Screen::Chart);
    assert!(app.latest().basin.is_none());
    assert_eq!(app.status().text, "basin map cancelled");
    app.wait_idle();
    assert!(app.latest().basin.is_none(), "a stale row came back");

    // a finished map survives closing and reopening, and steps of the episode
    app.update(Action::Basin);
    app.wait_idle();
    let finished = app.latest().basin.clone().expect("map");
    assert!(finished.finished());
    app.update(Action::Back);
    app.update(Action::Step);
    app.wait_idle();
    app.update(Action::Basin);
    assert!(!app.busy_with(Kind::Basin), "nothing recomputed");
    assert_eq!(app.latest().basin.as_ref(), Some(&finished));
    // switching the controller changes the map: the named controller is the one switched
    // to, the approximate one at approx-paper beside it; back at approx, the first map again
    app.update(Action::SwitchController);
    assert!(app.busy_with(Kind::Basin));
    let view = app.latest().basin.as_ref().expect("restarted");
    assert_eq!(view.maps[0].params.controller, app.params().controller);
    assert_ne!(app.params().controller, ControllerKind::Approx);
    assert_eq!(view.maps[1].params.controller, ControllerKind::Approx);
    assert_eq!(view.maps[1].params.preset, Preset::ApproxPaper);
    app.wait_idle();
    while app.params().controller != ControllerKind::Approx {
        app.update(Action::SwitchController);
    }
    app.wait_idle();
    assert_eq!(app.latest().basin.as_ref(), Some(&finished));
    // a parameter of the model does: the open view starts over
    app.update(Action::GammaDown);
    assert!(app.busy_with(Kind::Basin));
    let view = app.latest().basin.as_ref().expect("restarted");
    assert_eq!(view.rows_done(), 0);
    assert_eq!(view.maps[0].params.gamma, app.params().gamma);
    app.wait_idle();
    assert_ne!(app.latest().basin.as_ref(), Some(&finished));
    // with the view closed a change drops the map
    app.update(Action::Basin);
    app.update(Action::GammaUp);
    assert!(app.latest().basin.is_none());
}

#[test]
fn cells_take_the_heat_colours_and_the_current_state_is_marked() {
    // 10 × 20 cells at 80 × 24: one column and one half-row a cell, two cells a character
    let setup = BasinSetup {
        grid: Grid {
            x: GridAxis {
                cells: 10,
                ..SETUP.grid.x
            },
            y: GridAxis {
                cells: 20,
                ..SETUP.grid.y
            },
            base: Coords::of([0.0; 4]),
        },
        steps: 20,
    };
    let mut app = app();
    app.set_basin_setup(setup);
    app.update(Action::Basin);
    app.wait_idle();
    let theme = app.theme().clone();
    let view = app.latest().basin.clone().expect("map");
    let screen = buffer(&app, 80, 24);
    let text: String = (0..24)
        .map(|y| (0..80).map(|x| screen[(x, y)].symbol()).collect::<String>() + "\n")
        .collect();
    assert!(text.contains("basin map 10×20"), "{text}");
    for map in &view.maps {
        let title = format!("{} {}/200", map.name(), map.successes());
        assert!(text.contains(&title), "{title} in {text}");
    }
    let heat = |length: usize| {
        let t = (length as f64 - 1.0) / (setup.steps as f64 - 1.0);
        Colors::TrueColor.convert(theme.heat(t))
    };
    // each map's top-left character: the top row (highest θ̇) over the next one
    let corners: Vec<(u16, u16)> = (0..24)
        .flat_map(|y| (0..80).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            screen[(x, y)].symbol() == "▀"
                && x > 0
                && !matches!(screen[(x - 1, y)].symbol(), "▀" | "◆")
                && !matches!(screen[(x, y - 1)].symbol(), "▀" | "◆")
        })
        .collect();
    assert_eq!(corners.len(), 2, "{corners:?} in {text}");
    for (map, corner) in view.maps.iter().zip(&corners) {
        let cell = &screen[*corner];
        assert_eq!(cell.fg, heat(map.lengths[19][0]), "{}", map.name());
        assert_eq!(cell.bg, heat(map.lengths[18][0]), "{}", map.name());
    }
    // the current state (the seed-0 reset state, near the origin) is marked in both maps,
    // in the cursor colour, and named in the legend
    assert!(view.grid.cell_of(&app.episode().state).is_some());
    let cursor = Colors::TrueColor.convert(theme.cursor);
    let marks = (0..24)
        .flat_map(|y| (0..80).map(move |x| (x, y)))
        .filter(|&p| screen[p].symbol() == "◆" && screen[p].fg == cursor)
        .count();
    assert_eq!(marks, 3, "two cells and the legend: {text}");
    assert!(text.contains("the current state's cell"));
}

#[test]
fn a_narrow_screen_still_shows_both_maps_and_the_legend() {
    let mut app = app();
    app.set_basin_setup(BasinSetup::default());
    app.update(Action::Basin);
    // the default 21 × 21 grid at 80 × 24: every column of both maps fits
    let screen = buffer(&app, 80, 24);
    let rows: Vec<String> = (0..24)
        .map(|y| (0..80).map(|x| screen[(x, y)].symbol()).collect())
        .collect();
    // the basin view takes the left 46 columns (the side column keeps the rest)
    let widest = rows
        .iter()
        .map(|r| r.chars().take(46).filter(|&c| c == '·').count())
        .max()
        .unwrap_or(0);
    assert_eq!(widest, 42, "two maps of 21 cells: {rows:#?}");
    assert!(rows.iter().any(|r| r.contains("500 steps")));
    assert!(rows.iter().any(|r| r.contains("θ (rad) -0.2…0.2")));
    assert!(rows.iter().any(|r| r.contains("row 0/21")));
    app.update(Action::Back);
}

#[test]
fn no_color_shades_and_e_exports_the_map() {
    let options = Options {
        deterministic: true,
        colors: Colors::None,
    };
    let mut app = App::new(quick(), Theme::builtin("default").unwrap(), options);
    app.set_basin_setup(SETUP);
    let dir = tempfile::tempdir().expect("tempdir");
    app.set_export_dir(dir.path());
    app.wait_idle();
    app.update(Action::Basin);
    app.wait_idle();
    let screen = buffer(&app, 80, 24);
    let shades: usize = (0..24)
        .flat_map(|y| (0..46).map(move |x| (x, y)))
        .filter(|&p| " ░▒▓█".contains(screen[p].symbol()) && screen[p].symbol() != " ")
        .count();
    assert!(shades > 0, "cells drawn as shades without colour");
    assert!((0..24).all(|y| (0..80).all(|x| screen[(x, y)].fg == ratatui::style::Color::Reset)));
    let command = app.update(Action::Export).expect("export command");
    scorelife::tui::terminal::perform(&mut app, command);
    assert!(
        app.status().text.starts_with("exported "),
        "{}",
        app.status().text
    );
    let svg = std::fs::read_to_string(dir.path().join("scorelife-basin.svg")).expect("file");
    assert!(svg.contains("approximate controller: ") && svg.contains("exact controller: "));
}
