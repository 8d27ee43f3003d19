//! `e`: export the current view as SVG. The one place to wire the SVG exporter in
//! (`scorelife::svg::render(params, episode, curve, window, theme, width, height)`) once it
//! exists; until then the status line says so.

use super::app::App;

/// The message for the status line: Ok on success, Err on failure.
pub fn export(_app: &App) -> Result<String, String> {
    Err("export: not available yet".into())
}
