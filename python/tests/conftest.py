"""Shared helpers: the command line's binary (whose outputs the package must equal, bit for
bit) and a document's arrays as plain lists."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]


def binary() -> pathlib.Path:
    """`scorelife-tui`: $SCORELIFE_TUI, else the repository's debug build, else its
    release build (`cargo build` makes the first; CI's `cargo test` does)."""
    given = os.environ.get("SCORELIFE_TUI")
    if given:
        return pathlib.Path(given)
    for profile in ("debug", "release"):
        path = REPO / "target" / profile / "scorelife-tui"
        if path.exists():
            return path
    raise RuntimeError(
        "no scorelife-tui binary: run `cargo build` at the repository's root, or set "
        "SCORELIFE_TUI to one"
    )


def run_cli(*flags: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(binary()), *flags],
        capture_output=True,
        text=True,
        timeout=600,
        stdin=subprocess.DEVNULL,
    )


def cli_json(*flags: str):
    """The JSON document the command line writes to stdout with these flags."""
    done = run_cli(*flags)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def cli_jsonl(*flags: str):
    """The JSON rows the command line writes to stdout with these flags."""
    done = run_cli(*flags)
    assert done.returncode == 0, done.stderr
    return [json.loads(line) for line in done.stdout.splitlines()]


def cli_error(*flags: str) -> str:
    """The one-line message the command line refuses these flags with."""
    done = run_cli(*flags)
    assert done.returncode == 2, (done.returncode, done.stdout[:200])
    line = done.stderr.strip()
    assert line.startswith("error: "), line
    return line[len("error: ") :]


def plain(value):
    """A result with its numpy arrays as lists, numpy scalars as Python numbers."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return value


def same_bits(a, b) -> bool:
    """Whether two documents are equal number for number, bit for bit (json writes each
    float as the shortest text of its bits, -0.0 and 0.0 apart)."""
    return json.dumps(plain(a), sort_keys=True) == json.dumps(plain(b), sort_keys=True)
