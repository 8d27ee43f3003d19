//! `e`: export the current view as SVG with the exporter (`scorelife::svg::render`), from
//! the same curve, episode, window and theme the screen shows; a paper figure or the
//! self-similarity view or the basin map, when shown, as a sheet
//! (`scorelife::svg::render_sheet`).

use super::app::{App, Screen, SelfSimView};
use crate::analysis::Sheet;
use crate::analysis::basin::Basin;
use std::path::PathBuf;

/// The size of an exported view, in pixels.
pub const WIDTH: u32 = 1600;
pub const HEIGHT: u32 = 1000;

/// Writes `scorelife-step<N>.svg` (or `-2`, `-3`... so nothing is overwritten) into the
/// app's export directory; the message for the status line: Ok on success, Err on failure.
pub fn export(app: &App) -> Result<String, String> {
    let screen = app.screen();
    if let Some(name) = screen.figure() {
        let Some(sheet) = app.shown_sheet() else {
            return Err(format!("export: figure {} is not built yet", name.name()));
        };
        // whose parameters, as the screen says
        let sheet = Sheet {
            title: format!("{} · {}", sheet.title, app.figure_params().describe()),
            ..sheet.clone()
        };
        let svg = crate::present::svg::render_sheet(&sheet, app.theme(), WIDTH, HEIGHT)
            .map_err(|e| format!("export: {e}"))?;
        return write(app, &format!("scorelife-figure-{}", name.name()), &svg);
    }
    if let Screen::Basin { .. } = screen {
        let Some(view) = &app.latest().basin else {
            return Err("export: no basin map".into());
        };
        let map = Basin {
            grid: view.grid,
            steps: view.steps,
            maps: view.maps.clone(),
        };
        let svg = crate::present::svg::render_sheet(&map.sheet(), app.theme(), WIDTH, HEIGHT)
            .map_err(|e| format!("export: {e}"))?;
        let stem = if view.finished() {
            "scorelife-basin".to_string()
        } else {
            format!("scorelife-basin-{}-rows", view.rows_done())
        };
        return write(app, &stem, &svg);
    }
    if screen == Screen::SelfSim {
        let Some(SelfSimView {
            result: Some(sim), ..
        }) = &app.latest().selfsim
        else {
            return Err("export: no self-similarity result at this step".into());
        };
        let sheet = Sheet {
            title: format!(
                "Theorem 2 after N = {} steps: φ_N = {}, ψ_N = {:.6}, max |Δ| = {:.1e}",
                sim.steps, sim.phi, sim.psi, sim.max_difference
            ),
            columns: 1,
            panels: vec![sim.panel()],
        };
        let svg = crate::present::svg::render_sheet(&sheet, app.theme(), WIDTH, HEIGHT)
            .map_err(|e| format!("export: {e}"))?;
        return write(app, &format!("scorelife-selfsim-step{}", sim.steps), &svg);
    }
    let latest = app.latest();
    let (Some(display), Some((_, params))) = (&latest.display, &latest.curve) else {
        return Err("export: no curve yet".into());
    };
    let svg = crate::present::svg::render(
        params,
        app.episode(),
        display,
        app.lens().window,
        app.theme(),
        WIDTH,
        HEIGHT,
    )
    .map_err(|e| format!("export: {e}"))?;
    write(
        app,
        &format!("scorelife-step{}", app.episode().steps()),
        &svg,
    )
}

/// Writes `svg` to `<stem>.svg` (or `<stem>-2.svg`...) in the export directory.
fn write(app: &App, stem: &str, svg: &str) -> Result<String, String> {
    let path = free_path(app, stem);
    crate::command::output::write_file("export", &path, svg.as_bytes())?;
    Ok(format!("exported {}", path.display()))
}

fn free_path(app: &App, stem: &str) -> PathBuf {
    let mut path = app.export_dir().join(format!("{stem}.svg"));
    let mut n = 2;
    while path.exists() {
        path = app.export_dir().join(format!("{stem}-{n}.svg"));
        n += 1;
    }
    path
}
