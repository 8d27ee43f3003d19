"""curve(): the `--json` document, number for number."""

import numpy as np
import pytest

import scorelife
from conftest import cli_json, same_bits


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        ({}, []),
        ({"preset": "exact-paper", "order": 8, "seed": 4}, ["--preset", "exact-paper", "--order", "8", "--seed", "4"]),
        ({"actions": [-10, 0, 10], "horizon": 60, "budget": 500}, ["--actions=-10,0,10", "--horizon", "60", "--budget", "500"]),
        ({"system": "Pendulum-v1", "state": [0.5, -1.0], "horizon": 50}, ["--system", "Pendulum-v1", "--state=0.5,-1.0", "--horizon", "50"]),
        ({"system": "CliffWalking-v1", "horizon": 40}, ["--system", "CliffWalking-v1", "--horizon", "40"]),
        ({"system": "Taxi-v4", "seed": 2, "horizon": 30, "order": 6}, ["--system", "Taxi-v4", "--seed", "2", "--horizon", "30", "--order", "6"]),
    ],
)
def test_curve_is_the_json_document(kwargs, flags):
    params = scorelife.Params(**kwargs)
    curve = scorelife.curve(params)
    document = cli_json(*flags, "--json", "-")
    assert sorted(curve) == sorted(document)
    assert same_bits(curve, document)


def test_curve_at_a_state_is_the_json_document_at_that_state():
    params = scorelife.Params(preset="exact-paper", order=9)
    curve = scorelife.curve(params, state=[0.01, 0.0, -0.02, 0.1])
    document = cli_json("--preset", "exact-paper", "--order", "9", "--state", "0.01,0,-0.02,0.1", "--json", "-")
    assert same_bits(curve, document)
    assert curve["params"]["state"] == [0.01, 0.0, -0.02, 0.1]


def test_curve_arrays():
    curve = scorelife.curve(scorelife.Params(order=6, samples=50))
    assert curve["nodes"].shape == (65, 2) and curve["nodes"].dtype == np.float64
    assert curve["samples"].shape == (50, 2)
    assert [len(level) for level in curve["faber"]["levels"]] == [1, 2, 4, 8, 16, 32]
    assert curve["score_min"]["digits"].dtype == np.int64
    assert np.all(np.diff(curve["nodes"][:, 0]) > 0)


def test_curve_refuses_what_json_refuses():
    params = scorelife.Params(cost="quadratic", q=[1e300, 1, 1, 1], state=[1e10, 0, 0, 0])
    with pytest.raises(ValueError) as raised:
        scorelife.curve(params)
    from conftest import cli_error

    assert str(raised.value) == cli_error("--cost", "quadratic", "--q", "1e300,1,1,1", "--state", "1e10,0,0,0", "--json", "-")
    with pytest.raises(ValueError, match="^--state 1,2: "):
        scorelife.curve(scorelife.Params(), state=[1, 2])
