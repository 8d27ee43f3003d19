//! The basin map's flags: its grid (`--basin-x`, `--basin-y`, `--cells`), its pair of
//! controllers, and the merge of its shards.

use super::Cli;
use super::error::CliError;
use crate::analysis::FigureName;
use crate::analysis::basin::{self, Grid, GridAxis};
use crate::command::mode::{BasinMergeOptions, Drawing, Mode};
use crate::command::output;
use crate::engine::params::{ControllerKind, Params};
use std::path::PathBuf;

impl Cli {
    /// The basin map's two controllers: the one `--controller` names with the parameters
    /// given, the other at its preset, sharing the cost, weights, γ and horizon given as
    /// flags, and those of a `--params` file that differ from the named one's preset (so a
    /// map's own document read back gives the same pair).
    pub(super) fn basin_pair(&self, params: &Params) -> Result<[Params; 2], CliError> {
        let flags = self.flags().map_err(|e| self.params_error(e))?;
        let mut shared = basin::Shared::given(&flags);
        if self.from_file.is_some() {
            shared = shared.or(basin::Shared::differing(params));
        }
        basin::pair(params, &shared).map_err(|error| CliError::Partner {
            error,
            partner: match params.controller {
                ControllerKind::Approx => "exact controller at exact-paper",
                _ => "approximate controller at approx-paper",
            },
            controller: params.controller.name(),
        })
    }
}

impl Cli {
    /// `--merge FILE... --json FILE|- and/or --export FILE.svg`: basin shards joined; with
    /// `--figure basin`, checked against the map its flags describe.
    pub(super) fn basin_merge(
        self,
        params: &Params,
        grid: Grid,
        steps: usize,
        drawing: Drawing,
    ) -> Result<Mode, CliError> {
        let first = self.merge[0].display().to_string();
        let expected = match self.figure {
            None => None,
            Some(FigureName::Basin) => {
                let controllers = self.basin_pair(params)?;
                let steps = basin::episode_steps(&controllers[0], steps);
                let empty = basin::Basin {
                    grid,
                    steps,
                    maps: controllers.into_iter().map(basin::Map::empty).collect(),
                    rows: None,
                };
                Some(basin::header(&empty.json()))
            }
            Some(other) => {
                return Err(CliError::MergeBesideFigure {
                    first,
                    figure: other.name(),
                });
            }
        };
        let outputs = [
            self.json
                .as_deref()
                .filter(|t| *t != "-")
                .map(PathBuf::from),
            self.export.clone(),
        ];
        for out in outputs.iter().flatten() {
            if let Some(file) = self.merge.iter().find(|f| output::same_file(f, out)) {
                return Err(CliError::MergeOverwritten {
                    output: out.clone(),
                    merged: file.clone(),
                });
            }
        }
        Ok(Mode::BasinMerge(BasinMergeOptions {
            files: self.merge,
            expected,
            json: self.json,
            export: self.export,
            drawing,
        }))
    }
}

impl Cli {
    /// The `--basin-x`/`--basin-y`/`--cells` flags given, by name and value, in that order.
    fn basin_flags(&self) -> Vec<String> {
        let axis = |flag: &str, a: &Option<String>| a.as_ref().map(|t| format!("--{flag} {t}"));
        [
            axis("basin-x", &self.basin_x),
            axis("basin-y", &self.basin_y),
            self.cells.map(|(w, h)| format!("--cells {w}x{h}")),
        ]
        .into_iter()
        .flatten()
        .collect()
    }

    /// The basin grid of `--figure basin`: the flags on top of the default grid, around
    /// the given `--state` (zeros if none). The flags without `--figure basin` are an error.
    pub fn basin_grid(&self, params: &Params) -> Result<Grid, CliError> {
        // a finite system's map is its board, every cell: no axis to name or parse
        if params.system.is_finite()
            && let Some(flag) = self.basin_flags().first()
        {
            let beside = if self.figure == Some(FigureName::Basin) {
                ""
            } else {
                ", and only beside --figure basin"
            };
            return Err(CliError::GridOnBoard {
                flag: flag.clone(),
                system: params.system.id(),
                beside,
            });
        }
        // the axes name the system's coordinates
        let range = |flag: &'static str, text: &Option<String>| {
            text.as_deref()
                .map(|text| {
                    GridAxis::parse_range(params.system, text).map_err(|error| CliError::Range {
                        flag,
                        text: text.to_string(),
                        error,
                    })
                })
                .transpose()
        };
        let (x, y) = (
            range("basin-x", &self.basin_x)?,
            range("basin-y", &self.basin_y)?,
        );
        if self.figure != Some(FigureName::Basin) {
            return match self.basin_flags().first() {
                Some(flag) => Err(CliError::GridWithoutBasin(flag.clone())),
                None => Ok(Grid::of(params.system)),
            };
        }
        if params.system.is_finite() {
            return Ok(Grid {
                base: Grid::base_of(params),
                ..Grid::of(params.system)
            });
        }
        let mut grid = Grid {
            base: Grid::base_of(params),
            ..Grid::of(params.system)
        };
        if let Some((var, lo, hi)) = x {
            grid.x = GridAxis {
                var,
                lo,
                hi,
                ..grid.x
            };
        }
        if let Some((var, lo, hi)) = y {
            grid.y = GridAxis {
                var,
                lo,
                hi,
                ..grid.y
            };
        }
        if let Some((w, h)) = self.cells {
            grid.x.cells = w;
            grid.y.cells = h;
        }
        if grid.x.var == grid.y.var {
            return Err(CliError::SameAxes(grid.y.var.name()));
        }
        Ok(grid)
    }
}
