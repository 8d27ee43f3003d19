//! What one run of `scorelife-tui` does, as plain data. `main` turns the parsed flags into a
//! [`Mode`] (`command::cli` is the only place that knows clap); everything below takes one of
//! these option structs, so the headless modes, the script replay and the explorer can be
//! driven without a command line.

use crate::analysis::FigureName;
use crate::analysis::basin::{Grid, episode_steps};
use crate::command::expected::Expected;
use crate::engine::params::{PRESET_REPLAN, Params};
use std::path::PathBuf;

/// The things the program can do.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    /// The interactive explorer (no headless flag given).
    Explore(ExploreOptions),
    /// `--script FILE --snapshot FILE|-`: a key script replayed on a virtual terminal.
    Script(ScriptOptions),
    /// `--figure NAME --export FILE.svg`: one of the paper's figures as SVG.
    Figure(FigureOptions),
    /// `--figure basin --export FILE.svg and/or --json FILE|-`: the basin maps.
    Basin(Box<BasinOptions>),
    /// `--export FILE.svg` (and `--json` beside it): the explorer's view as SVG.
    Export(ExportOptions),
    /// `--json FILE|-`: the curve's data as JSON.
    Json(JsonOptions),
    /// `--sweep`/`--seeds` with `--jsonl FILE|-`: one row per run of a grid of parameters.
    Sweep(SweepOptions),
    /// `--merge FILE... --jsonl FILE|-`: a sweep's shards joined.
    Merge(MergeOptions),
    /// `--merge FILE... --json FILE|- and/or --export FILE.svg`: a basin map's shards joined.
    BasinMerge(BasinMergeOptions),
}

#[derive(Debug, Clone, PartialEq)]
pub struct ExploreOptions {
    pub start: Start,
    /// The theme's name or path as given (`default` when None).
    pub theme: Option<String>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ScriptOptions {
    pub start: Start,
    /// The key script, as given.
    pub script: PathBuf,
    /// Where the final screen goes: a file, or `-` for stdout.
    pub snapshot: String,
    /// The virtual terminal's size.
    pub size: Size,
    pub theme: Option<String>,
}

/// How the explorer starts, in a terminal or in a script's replay.
#[derive(Debug, Clone, PartialEq)]
pub struct Start {
    pub params: Params,
    /// The replan the order keys keep as far as the order allows: `--replan`, else the
    /// presets' 10.
    pub replan_choice: usize,
    /// Controller steps taken before the first screen (`--steps`; fewer if the episode ends).
    pub steps: usize,
    /// Where `e` writes (`--export-dir`, an existing folder; the current one by default).
    pub export_dir: PathBuf,
}

impl Start {
    /// At these parameters, no steps taken, the replan chosen as the parameters tell.
    pub fn at(params: Params) -> Self {
        Self {
            replan_choice: default_replan_choice(&params),
            params,
            steps: 0,
            export_dir: PathBuf::from("."),
        }
    }
}

/// The replan the parameters were chosen with, as far as they tell: the presets' default
/// (replanning every min(10, order) steps) reads as the presets' 10, anything else as itself.
/// An explicit `--replan` says it exactly ([`Start::replan_choice`]).
pub fn default_replan_choice(params: &Params) -> usize {
    if params.replan == PRESET_REPLAN.min(params.order as usize) {
        PRESET_REPLAN
    } else {
        params.replan
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct FigureOptions {
    pub params: Params,
    pub name: FigureName,
    /// The SVG file written.
    pub path: PathBuf,
    /// Episode steps as given (0: the figure's own default).
    pub steps: usize,
    pub drawing: Drawing,
}

#[derive(Debug, Clone, PartialEq)]
pub struct BasinOptions {
    /// The two controllers, `[named, partner]` (`analysis::basin::pair`).
    pub controllers: [Params; 2],
    pub grid: Grid,
    /// The rows (y indexes) computed, ascending: a shard's (`--shard`), or None for all.
    pub rows: Option<Vec<usize>>,
    /// The SVG file written, if any.
    pub export: Option<PathBuf>,
    /// The JSON target written, if any (`-` for stdout).
    pub json: Option<String>,
    /// The longest episode as given (0: gymnasium's 500).
    pub steps: usize,
    pub drawing: Drawing,
}

/// `--merge FILE...` of basin documents.
#[derive(Debug, Clone, PartialEq)]
pub struct BasinMergeOptions {
    /// The shards, as given.
    pub files: Vec<PathBuf>,
    /// The header (`analysis::basin::header`) of the map the flags beside `--figure basin`
    /// describe, when `--figure basin` is given: each shard is checked against it.
    pub expected: Option<serde_json::Value>,
    /// The JSON target written, if any (`-` for stdout).
    pub json: Option<String>,
    /// The SVG file written, if any.
    pub export: Option<PathBuf>,
    pub drawing: Drawing,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ExportOptions {
    pub params: Params,
    /// The SVG file written.
    pub path: PathBuf,
    /// A JSON target written beside it (`-` for stdout).
    pub json: Option<String>,
    pub steps: usize,
    pub drawing: Drawing,
}

#[derive(Debug, Clone, PartialEq)]
pub struct JsonOptions {
    pub params: Params,
    /// A file, or `-` for stdout.
    pub target: String,
    pub steps: usize,
}

/// How an SVG is drawn: its size in pixels and the theme's name or path as given (the
/// export theme when None).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Drawing {
    pub width: u32,
    pub height: u32,
    pub theme: Option<String>,
}

/// A terminal size in cells (`--size`, and a script's `resize`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Size {
    pub width: u16,
    pub height: u16,
}

/// The virtual terminal's size when `--size` is not given.
pub const DEFAULT_SIZE: Size = Size {
    width: 120,
    height: 40,
};
/// The sizes `--size` and `resize` accept (width, height).
pub const MIN_SIZE: Size = Size {
    width: 20,
    height: 10,
};
pub const MAX_SIZE: Size = Size {
    width: 1000,
    height: 500,
};

impl std::fmt::Display for Size {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}x{}", self.width, self.height)
    }
}

impl Size {
    /// `WxH` (or `W×H`), each within [`MIN_SIZE`]..=[`MAX_SIZE`]; the error says what is allowed.
    pub fn parse(text: &str) -> Result<Self, Expected> {
        let allowed = || {
            Expected::new(format!(
                "WxH with W in {}..={} and H in {}..={} (e.g. {DEFAULT_SIZE})",
                MIN_SIZE.width, MAX_SIZE.width, MIN_SIZE.height, MAX_SIZE.height
            ))
        };
        let text = text.trim();
        let (w, h) = text.split_once(['x', 'X', '×']).ok_or_else(allowed)?;
        let number = |t: &str| t.trim().parse::<u16>().map_err(|_| allowed());
        let size = Size {
            width: number(w)?,
            height: number(h)?,
        };
        if !(MIN_SIZE.width..=MAX_SIZE.width).contains(&size.width)
            || !(MIN_SIZE.height..=MAX_SIZE.height).contains(&size.height)
        {
            return Err(allowed());
        }
        Ok(size)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes() {
        assert_eq!(
            Size::parse("120x40"),
            Ok(Size {
                width: 120,
                height: 40
            })
        );
        assert!(Size::parse("20x10").is_ok());
        assert!(Size::parse("1000X500").is_ok());
        for bad in [
            "19x10", "20x9", "1001x40", "120", "x40", "120x", "-1x40", "axb",
        ] {
            assert!(Size::parse(bad).is_err(), "{bad}");
        }
    }
}

/// `--shard K/N`: the K-th of N shares of the work.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    /// Whether run (or row) `index` is this shard's.
    pub fn takes(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

pub fn parse_shard(text: &str) -> Result<Shard, Expected> {
    let allowed = || Expected::new("K/N with integers 1 <= K <= N");
    let (k, n) = text.split_once('/').ok_or_else(allowed)?;
    let number = |t: &str| t.trim().parse::<usize>().map_err(|_| allowed());
    let (k, n) = (number(k)?, number(n)?);
    if k < 1 || k > n {
        return Err(allowed());
    }
    Ok(Shard { k, n })
}

/// A sweep: the grid's points, each run from every seed.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepOptions {
    /// One per grid point, in grid order (the first `--sweep` slowest).
    pub points: Vec<Params>,
    pub seeds: Vec<u64>,
    /// `--steps` as given (0: each system's own limit).
    pub steps: usize,
    /// The `--jsonl` target (`-` for stdout).
    pub target: String,
    pub shard: Option<Shard>,
}

impl SweepOptions {
    pub fn runs(&self) -> usize {
        self.points.len() * self.seeds.len()
    }

    /// Run `index`'s parameters (its seed among them) and its episode's cap.
    pub fn run_params(&self, index: usize) -> (Params, usize) {
        let point = &self.points[index / self.seeds.len()];
        let params = Params {
            seed: self.seeds[index % self.seeds.len()],
            ..point.clone()
        };
        let cap = episode_steps(&params, self.steps);
        (params, cap)
    }

    /// The indexes this command runs (its shard's, or all), ascending.
    pub fn indexes(&self) -> Vec<usize> {
        (0..self.runs())
            .filter(|&i| self.shard.is_none_or(|s| s.takes(i)))
            .collect()
    }
}

/// `--merge FILE...`: shards joined into one output.
#[derive(Debug, Clone, PartialEq)]
pub struct MergeOptions {
    pub files: Vec<PathBuf>,
    /// The sweep the shards were run with, when its flags are given beside `--merge`: each
    /// row is then checked against it.
    pub sweep: Option<SweepOptions>,
    pub target: String,
}
