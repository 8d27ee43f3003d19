//! `e`: export the current view as SVG with the exporter
//! (`scorelife::present::svg::render`), from the same curve, episode, window and theme the
//! screen shows; a paper figure or the self-similarity view or the basin map, when shown, as
//! a sheet (`scorelife::present::svg::render_sheet`). Written through `command::output`: at
//! once to a free default name ([`export`], scripts), or to the path the prompt line was
//! given ([`export_to`], never over an existing file).

use super::app::{App, Screen, SelfSimView};
pub use super::error::ExportError;
use crate::analysis::basin::Basin;
use crate::present::figure::Sheet;
use std::path::{Path, PathBuf};

/// The size of an exported view, in pixels.
pub const WIDTH: u32 = 1600;
pub const HEIGHT: u32 = 1000;

/// Writes `scorelife-step<N>.svg` (or `-2`, `-3`... so nothing is overwritten) into the
/// app's export directory; the message for the status line: Ok on success, Err on failure.
pub fn export(app: &App) -> Result<String, ExportError> {
    let svg = svg(app)?;
    let path = default_path(app);
    crate::command::output::write_file("export", &path, svg.as_bytes())?;
    Ok(format!("exported {}", path.display()))
}

/// Writes the view to `path`, a new `.svg` file. An existing file is never replaced: the
/// error (short, beside the prompt that stays open for another name) says so.
pub fn export_to(app: &App, path: &Path) -> Result<String, ExportError> {
    let is_svg = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
    if !is_svg {
        return Err(ExportError::NotSvg);
    }
    let svg = svg(app)?;
    crate::command::output::write_new_file(path, svg.as_bytes())?;
    Ok(format!("exported {}", path.display()))
}

/// Where `e` writes by default: `<export dir>/<stem>.svg`, or `<stem>-2.svg`... if that
/// exists (the stem names the view: `scorelife-step<N>`, `scorelife-figure-<name>`...).
pub fn default_path(app: &App) -> PathBuf {
    let stem = stem(app);
    let mut path = app.export_dir().join(format!("{stem}.svg"));
    let mut n = 2;
    // a name the run writes later (a script's --snapshot) is taken too
    while path.symlink_metadata().is_ok() || app.kept_free(&path) {
        path = app.export_dir().join(format!("{stem}-{n}.svg"));
        n += 1;
    }
    path
}

/// The name of the view shown, for its file.
fn stem(app: &App) -> String {
    let screen = app.screen();
    if let Some(name) = screen.figure() {
        return format!("scorelife-figure-{}", name.name());
    }
    match screen {
        Screen::Basin { .. } => match &app.latest().basin {
            Some(view) if !view.finished() => {
                format!("scorelife-basin-{}-rows", view.rows_done())
            }
            _ => "scorelife-basin".to_string(),
        },
        Screen::SelfSim => {
            let steps = match &app.latest().selfsim {
                Some(SelfSimView {
                    result: Some(sim), ..
                }) => sim.steps,
                _ => app.episode().steps(),
            };
            format!("scorelife-selfsim-step{steps}")
        }
        _ => format!("scorelife-step{}", app.episode().steps()),
    }
}

/// The view shown as an SVG document, or why it cannot be exported yet.
fn svg(app: &App) -> Result<String, ExportError> {
    let screen = app.screen();
    let sheet = |sheet: &Sheet| {
        crate::present::svg::render_sheet(sheet, app.theme(), WIDTH, HEIGHT)
            .map_err(ExportError::Drawing)
    };
    if let Some(name) = screen.figure() {
        let Some(shown) = app.shown_sheet() else {
            return Err(ExportError::NotBuilt(name.name()));
        };
        // whose parameters, as the screen says
        return sheet(&Sheet {
            title: format!("{} · {}", shown.title, app.figure_params().describe()),
            ..shown.clone()
        });
    }
    if let Screen::Basin { .. } = screen {
        let Some(view) = &app.latest().basin else {
            return Err(ExportError::NoBasin);
        };
        let map = Basin {
            rows: None,
            grid: view.grid,
            steps: view.steps,
            maps: view.maps.clone(),
        };
        return sheet(&map.sheet());
    }
    if screen == Screen::SelfSim {
        let Some(SelfSimView {
            result: Some(sim), ..
        }) = &app.latest().selfsim
        else {
            return Err(ExportError::NoSelfSim);
        };
        return sheet(&Sheet {
            title: format!(
                "Theorem 2 after N = {} steps: φ_N = {}, ψ_N = {:.6}, max |Δ| = {:.1e}",
                sim.steps, sim.phi, sim.psi, sim.max_difference
            ),
            columns: 1,
            panels: vec![sim.panel()],
        });
    }
    let latest = app.latest();
    let (Some(display), Some((_, params))) = (&latest.display, &latest.curve) else {
        return Err(ExportError::NoCurve);
    };
    crate::present::svg::render(
        params,
        app.episode(),
        display,
        app.lens().window,
        app.theme(),
        WIDTH,
        HEIGHT,
    )
    .map_err(ExportError::Drawing)
}
