"""The example runs and draws its figure."""

import pathlib
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "score_life.py"


def test_the_example_draws_its_figure(tmp_path):
    out = tmp_path / "score_life.png"
    done = subprocess.run(
        [sys.executable, str(EXAMPLE), "--steps", "60", "--out", str(out)],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    assert out.stat().st_size > 10_000
    assert "60 steps" in done.stdout
