//! The mode a command line asks for, with the checks every mode makes of the flags it does
//! not use: the theme, the explorer's folder, and no output written over an input or
//! another output.

use super::Cli;
use super::error::CliError;
use super::sweep_flags;
use crate::analysis::FigureName;
use crate::command::mode::{
    BasinOptions, DEFAULT_SIZE, Drawing, ExploreOptions, ExportOptions, FigureOptions, JsonOptions,
    Mode, ScriptOptions, Start,
};
use crate::command::output;
use crate::engine::params::{PRESET_REPLAN, Params};
use crate::present::theme::Theme;
use std::path::{Path, PathBuf};

impl Cli {
    /// What this command line asks for, with the parameters validated and every flag that
    /// needs another beside it checked (in this order, so the first problem is the one named).
    pub fn mode(self) -> Result<Mode, CliError> {
        let mut cli = self.with_params_file()?;
        cli.export_dir = cli.export_dir.map(|dir| output::expand_home(&dir));
        cli.mode_of_flags()
    }

    fn mode_of_flags(self) -> Result<Mode, CliError> {
        if let Some(mode) = sweep_flags::mode(&self)? {
            return Ok(mode);
        }
        let given = self.overrides().map_err(|e| self.params_error(e))?;
        let steps = given.steps.unwrap_or(0);
        let replan_choice = given.replan.unwrap_or(PRESET_REPLAN);
        let params = self.params_line()?;
        // every flag given is checked, whether or not the mode uses it
        if let Some(theme) = &self.theme {
            Theme::load(theme)?;
        }
        self.check_paths()?;
        if let Some(dir) = &self.export_dir {
            output::check_folder("export-dir", dir)?;
        }
        let export_dir = self
            .export_dir
            .clone()
            .unwrap_or_else(|| PathBuf::from("."));
        // the basin flags need --figure basin, in every mode
        let grid = self.basin_grid(&params)?;
        let headless = self.headless_flag();
        if let Some(script) = self.script {
            if let Some(other) = headless {
                return Err(CliError::ScriptBeside { script, other });
            }
            let Some(snapshot) = self.snapshot else {
                return Err(CliError::ScriptWithoutSnapshot(script));
            };
            return Ok(Mode::Script(ScriptOptions {
                start: Start {
                    params,
                    replan_choice,
                    steps,
                    export_dir,
                },
                script,
                snapshot,
                size: self.size.unwrap_or(DEFAULT_SIZE),
                theme: self.theme,
            }));
        }
        if let Some(flag) = [
            self.snapshot.is_some().then_some("--snapshot"),
            self.size.is_some().then_some("--size"),
        ]
        .into_iter()
        .flatten()
        .next()
        {
            return Err(CliError::WithoutScript(flag));
        }
        // the folder of the e key: refused rather than dropped where no e is pressed
        if let Some(dir) = &self.export_dir
            && let Some(other) = headless
        {
            return Err(CliError::ExportDirBeside {
                dir: dir.clone(),
                other,
            });
        }
        // how every SVG of this run is drawn
        let drawing = Drawing {
            width: self.width,
            height: self.height,
            theme: self.theme.clone(),
        };
        if !self.merge.is_empty() {
            return self.basin_merge(&params, grid, steps, drawing);
        }
        if self.figure == Some(FigureName::Basin) {
            if self.export.is_none() && self.json.is_none() {
                return Err(CliError::BasinWithoutOutput);
            }
            let rows = match self.shard {
                None => None,
                Some(shard) => {
                    if let Some(path) = &self.export {
                        return Err(CliError::ShardExport {
                            k: shard.k,
                            n: shard.n,
                            path: path.clone(),
                        });
                    }
                    Some((0..grid.y.cells).filter(|&r| shard.takes(r)).collect())
                }
            };
            return Ok(Mode::Basin(Box::new(BasinOptions {
                controllers: self.basin_pair(&params)?,
                grid,
                rows,
                export: self.export,
                json: self.json,
                steps,
                drawing: drawing.clone(),
            })));
        }
        if let Some(name) = self.figure {
            if name == FigureName::Dp
                && let Some(refusal) = crate::analysis::dp::refusal(&params)
            {
                return Err(refusal.into());
            }
            if name == FigureName::Feedback
                && let Some(refusal) = crate::analysis::feedback::refusal(&params)
            {
                return Err(refusal.into());
            }
            if let Some(json) = self.json {
                return Err(CliError::JsonBesideFigure(json));
            }
            let Some(path) = self.export else {
                return Err(CliError::FigureWithoutExport(name.name()));
            };
            return Ok(Mode::Figure(FigureOptions {
                params,
                name,
                path,
                steps,
                drawing: drawing.clone(),
            }));
        }
        if let Some(path) = self.export {
            return Ok(Mode::Export(ExportOptions {
                params,
                path,
                json: self.json,
                steps,
                drawing,
            }));
        }
        if let Some(target) = self.json {
            return Ok(Mode::Json(JsonOptions {
                params,
                target,
                steps,
            }));
        }
        Ok(Mode::Explore(ExploreOptions {
            start: Start {
                params,
                replan_choice,
                steps,
                export_dir,
            },
            theme: self.theme,
        }))
    }
}

impl Cli {
    /// The checks every mode makes of the flags it does not use: the theme, the paths, the
    /// explorer's folder and the basin flags (which need `--figure basin`).
    pub fn check_common(&self, params: &Params) -> Result<(), CliError> {
        if let Some(theme) = &self.theme {
            Theme::load(theme)?;
        }
        self.check_paths()?;
        if let Some(dir) = &self.export_dir {
            output::check_folder("export-dir", dir)?;
        }
        self.basin_grid(params).map(drop)
    }

    /// No output overwrites an input (`--script`, a `--theme` file) or another output.
    fn check_paths(&self) -> Result<(), CliError> {
        let theme = self
            .theme
            .as_deref()
            .filter(|name| Theme::builtin(name).is_none())
            .map(Path::new);
        let mut inputs = vec![
            ("script", self.script.as_deref()),
            ("theme", theme),
            // read already (with_params_file), and never to be written over
            (
                "params",
                self.params_file
                    .as_deref()
                    .or(self.from_file.as_ref().map(|(path, _)| path.as_path())),
            ),
        ];
        inputs.extend(self.merge.iter().map(|f| ("merge", Some(f.as_path()))));
        let outputs = [
            ("snapshot", self.snapshot.as_deref().map(Path::new)),
            ("jsonl", self.jsonl.as_deref().map(Path::new)),
            ("json", self.json.as_deref().map(Path::new)),
            ("export", self.export.as_deref()),
        ];
        let present = |list: &[(&'static str, Option<&Path>)]| -> Vec<(&'static str, PathBuf)> {
            list.iter()
                .filter_map(|(flag, path)| Some((*flag, (*path)?.to_path_buf())))
                .filter(|(_, path)| path != Path::new("-"))
                .collect()
        };
        // stdout holds one document: --json - and --export - would run into each other
        // (--snapshot joins neither: --script refuses them, and says so)
        let on_stdout: Vec<&str> = outputs
            .iter()
            .filter(|(flag, path)| *flag != "snapshot" && *path == Some(Path::new("-")))
            .map(|(flag, _)| *flag)
            .collect();
        if let [first, second, ..] = on_stdout[..] {
            return Err(CliError::StdoutTwice { first, second });
        }
        Ok(output::check_distinct(
            &present(&inputs),
            &present(&outputs),
        )?)
    }

    /// The first headless mode given (`--figure`, `--export`, `--json`), which the
    /// explorer-only flags cannot join.
    fn headless_flag(&self) -> Option<&'static str> {
        [
            self.figure.is_some().then_some("--figure"),
            self.export.is_some().then_some("--export"),
            self.json.is_some().then_some("--json"),
        ]
        .into_iter()
        .flatten()
        .next()
    }
}
