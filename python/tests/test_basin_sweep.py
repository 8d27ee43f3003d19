"""basin() and sweep(): `--figure basin --json` and `--sweep ... --jsonl`, row for row."""

import numpy as np
import pytest

import scorelife
from conftest import cli_error, cli_json, cli_jsonl, plain, same_bits

# small maps: a few cells, short episodes
SMALL = {"horizon": 40, "samples": 60}
SMALL_FLAGS = ["--horizon", "40", "--samples", "60"]


def test_basin_is_the_figures_json():
    params = scorelife.Params(**SMALL)
    document = cli_json(*SMALL_FLAGS, "--figure", "basin", "--cells", "4x3", "--steps", "40", "--json", "-")
    result = scorelife.basin(params, cells=(4, 3), steps=40)
    assert sorted(result) == sorted(document)
    assert same_bits(result, document)
    lengths = result["controllers"][0]["lengths"]
    assert lengths.shape == (3, 4) and lengths.dtype == np.int64
    assert result["controllers"][1]["success"].dtype == np.bool_


def test_basin_axes_and_a_finite_board():
    params = scorelife.Params(**SMALL)
    document = cli_json(
        *SMALL_FLAGS, "--figure", "basin", "--basin-x", "x:-1:1", "--basin-y", "theta:-0.1:0.1",
        "--cells", "3x2", "--steps", "30", "--json", "-",
    )
    result = scorelife.basin(params, x=("x", -1, 1), y="theta:-0.1:0.1", cells="3x2", steps=30)
    assert same_bits(result, document)
    cliff = scorelife.Params("CliffWalking-v1", horizon=20)
    document = cli_json("--system", "CliffWalking-v1", "--horizon", "20", "--figure", "basin", "--steps", "30", "--json", "-")
    assert same_bits(scorelife.basin(cliff, steps=30), document)


def test_basin_rows_are_the_maps_rows():
    params = scorelife.Params(**SMALL)
    whole = scorelife.basin(params, cells=(3, 5), steps=30)
    part = scorelife.basin(params, cells=(3, 5), rows=range(1, 4), steps=30)
    assert part["rows"].tolist() == [1, 2, 3]
    for a, b in zip(whole["controllers"], part["controllers"]):
        for key in ("lengths", "returns", "success"):
            assert same_bits(a[key][1:4], b[key])
    assert same_bits({k: v for k, v in part.items() if k not in ("rows", "controllers")},
                     {k: v for k, v in whole.items() if k != "controllers"})
    with pytest.raises(ValueError, match=r"^rows 5: expected row indexes in 0..=4"):
        scorelife.basin(params, cells=(3, 5), rows=[5])


def test_basin_refuses_as_the_command_line_does():
    params = scorelife.Params()
    with pytest.raises(ValueError) as raised:
        scorelife.basin(params, x="speed:0:1")
    assert str(raised.value) == cli_error("--figure", "basin", "--basin-x", "speed:0:1", "--json", "-")
    with pytest.raises(ValueError) as raised:
        scorelife.basin(params, cells=(1, 5))
    assert str(raised.value) == cli_error("--figure", "basin", "--cells", "1x5", "--json", "-")
    with pytest.raises(TypeError):
        scorelife.basin(params, x=3)


def test_sweep_is_the_jsonl_rows():
    params = scorelife.Params(**SMALL)
    rows = cli_jsonl(*SMALL_FLAGS, "--sweep", "gamma=0.7,0.8", "--seeds", "0-2", "--steps", "30", "--jsonl", "-")
    result = scorelife.sweep(params, sweep={"gamma": [0.7, 0.8]}, seeds=range(3), steps=30)
    assert same_bits(result, rows)
    shard = scorelife.sweep(params, sweep={"gamma": [0.7, 0.8]}, seeds=range(3), shard=(2, 4), steps=30)
    assert same_bits(shard, [r for r in rows if r["index"] % 4 == 1])


def test_sweep_of_list_values_and_its_refusals():
    params = scorelife.Params(horizon=30, samples=40)
    rows = cli_jsonl(
        "--horizon", "30", "--samples", "40", "--sweep", "actions=-10,10;-10,0,10", "--seeds", "4,7",
        "--steps", "20", "--jsonl", "-",
    )
    result = scorelife.sweep(params, sweep={"actions": [[-10, 10], [-10, 0, 10]]}, seeds=[4, 7], steps=20)
    assert same_bits(result, rows)
    with pytest.raises(ValueError) as raised:
        scorelife.sweep(params, sweep={"gamma": [0.5, 2]}, seeds=[0])
    assert str(raised.value) == cli_error("--horizon", "30", "--samples", "40", "--sweep", "gamma=0.5,2", "--seeds", "0", "--jsonl", "-")
    with pytest.raises(ValueError, match=r"^--sweep colour=1: expected NAME"):
        scorelife.sweep(params, sweep={"colour": [1]})
