//! `e`: export the current view as SVG with the exporter (`scorelife::svg::render`), from
//! the same curve, episode, window and theme the screen shows.

use super::app::App;
use std::path::PathBuf;

/// The size of an exported view, in pixels.
pub const WIDTH: u32 = 1600;
pub const HEIGHT: u32 = 1000;

/// Writes `scorelife-step<N>.svg` (or `-2`, `-3`... so nothing is overwritten) into the
/// app's export directory; the message for the status line: Ok on success, Err on failure.
pub fn export(app: &App) -> Result<String, String> {
    let (Some(display), Some((_, params))) = (&app.display, &app.curve) else {
        return Err("export: no curve yet".into());
    };
    let svg = crate::svg::render(
        params,
        &app.episode,
        display,
        app.window,
        app.theme(),
        WIDTH,
        HEIGHT,
    )
    .map_err(|e| format!("export: {e}"))?;
    let path = free_path(app);
    std::fs::write(&path, svg).map_err(|e| format!("export: {}: {e}", path.display()))?;
    Ok(format!("exported {}", path.display()))
}

fn free_path(app: &App) -> PathBuf {
    let stem = format!("scorelife-step{}", app.episode.steps());
    let mut path = app.export_dir.join(format!("{stem}.svg"));
    let mut n = 2;
    while path.exists() {
        path = app.export_dir.join(format!("{stem}-{n}.svg"));
        n += 1;
    }
    path
}
