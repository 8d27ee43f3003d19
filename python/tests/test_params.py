"""Params: keywords read as the command line's flags, refused in its words."""

import math
import pickle

import numpy as np
import pytest

import scorelife
from conftest import cli_error, cli_json, plain


def test_systems_are_the_command_lines():
    assert scorelife.SYSTEMS[0] == "CartPole-v1"
    assert "CliffWalking-v1" in scorelife.SYSTEMS
    for system in scorelife.SYSTEMS:
        assert scorelife.Params(system).system == system


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        ({}, []),
        ({"preset": "exact-paper", "order": 8}, ["--preset", "exact-paper", "--order", "8"]),
        (
            {"gamma": 0.9, "horizon": 50, "q": [1, 2.5, 3, 4], "cost": "quadratic"},
            ["--gamma", "0.9", "--horizon", "50", "--q", "1,2.5,3,4", "--cost", "quadratic"],
        ),
        ({"actions": [-10, -5, 5, 10]}, ["--actions=-10,-5,5,10"]),
        (
            {"system": "Pendulum-v1", "state": np.array([0.5, -1.0])},
            ["--system", "Pendulum-v1", "--state=0.5,-1.0"],
        ),
        ({"system": "CliffWalking-v1", "state": 24}, ["--system", "CliffWalking-v1", "--state", "24"]),
        ({"controller": "bound", "replan": 3, "budget": 100}, ["--controller", "bound", "--replan", "3", "--budget", "100"]),
        ({"seed": 7, "tolerance": 1e-6}, ["--seed", "7", "--tolerance", "1e-6"]),
    ],
)
def test_to_dict_is_the_json_params(kwargs, flags):
    params = scorelife.Params(**kwargs)
    document = cli_json(*flags, "--json", "-")
    assert plain(params.to_dict()) == document["params"]
    assert params.to_dict()["steps"] == 0


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        ({"gamma": 1.5}, ["--gamma", "1.5"]),
        ({"gamma": math.nan}, ["--gamma", "nan"]),
        ({"horizon": 0}, ["--horizon", "0"]),
        ({"horizon": -3}, ["--horizon=-3"]),
        ({"order": 30}, ["--order", "30"]),
        ({"cost": "free"}, ["--cost", "free"]),
        ({"system": "Nope-v0"}, ["--system", "Nope-v0"]),
        ({"preset": "fast"}, ["--preset", "fast"]),
        ({"q": [1, 2]}, ["--q", "1,2"]),
        ({"q": [1, 2, -3, 4]}, ["--q=1,2,-3,4"]),
        ({"state": [0.1, 0.2]}, ["--state", "0.1,0.2"]),
        ({"state": [0.0, math.inf, 0.0, 0.0]}, ["--state", "0.0,inf,0.0,0.0"]),
        ({"system": "CliffWalking-v1", "state": 99}, ["--system", "CliffWalking-v1", "--state", "99"]),
        ({"system": "CliffWalking-v1", "state": 47}, ["--system", "CliffWalking-v1", "--state", "47"]),
        ({"system": "CliffWalking-v1", "q": [1]}, ["--system", "CliffWalking-v1", "--q", "1"]),
        ({"system": "MountainCar-v0", "actions": [0, 1]}, ["--system", "MountainCar-v0", "--actions", "0,1"]),
        ({"controller": "dp"}, ["--controller", "dp"]),
        ({"replan": 11}, ["--replan", "11"]),
        ({"samples": 2, "degree": 2}, ["--samples", "2", "--degree", "2"]),
        ({"seed": -1}, ["--seed=-1"]),
        ({"tolerance": 0.0}, ["--tolerance", "0.0"]),
        ({"budget": 0}, ["--budget", "0"]),
    ],
)
def test_a_bad_value_is_value_error_with_the_command_lines_line(kwargs, flags):
    with pytest.raises(ValueError) as raised:
        scorelife.Params(**kwargs)
    assert str(raised.value) == cli_error(*flags, "--json", "-")


@pytest.mark.parametrize(
    "kwargs, flag",
    [
        ({"gamma": "0.8"}, "--gamma '0.8': expected a number in (0, 1)"),
        ({"horizon": 200.0}, "--horizon 200.0: expected an integer in 1..=100000"),
        ({"horizon": True}, "--horizon True: expected an integer in 1..=100000"),
        ({"cost": 3}, "--cost 3: expected one of quadratic, alive, reward"),
        ({"q": "2,1,8,1"}, "--q '2,1,8,1': expected four finite non-negative weights a,b,c,d"),
        ({"state": np.zeros(4, dtype=np.float32)}, "--state array([0., 0., 0., 0.], dtype=float32): expected four finite numbers x,xd,th,thd"),
        ({"state": [0.0, "a", 0.0, 0.0]}, "--state [0.0, 'a', 0.0, 0.0]: expected four finite numbers x,xd,th,thd"),
    ],
)
def test_a_value_of_the_wrong_type_is_type_error_with_the_flags_line(kwargs, flag):
    with pytest.raises(TypeError) as raised:
        scorelife.Params(**kwargs)
    assert str(raised.value).startswith(flag), str(raised.value)


def test_an_unknown_keyword_is_type_error():
    with pytest.raises(TypeError, match="unexpected keyword argument 'gama'"):
        scorelife.Params(gama=0.5)


def test_numpy_numbers_are_read_as_they_are():
    a = scorelife.Params(gamma=np.float64(0.9), horizon=np.int64(50), state=np.array([0, 0, 0.1, 0]))
    b = scorelife.Params(gamma=0.9, horizon=50, state=[0.0, 0.0, 0.1, 0.0])
    assert a == b


def test_replace_is_the_command_line_with_flags_changed():
    params = scorelife.Params(preset="exact-paper", order=8, state=[0, 0, 0.1, 0])
    changed = params.replace(gamma=0.7, state=None)
    assert changed == scorelife.Params(preset="exact-paper", order=8, gamma=0.7)
    assert params.state == [0.0, 0.0, 0.1, 0.0]
    assert changed.state is None
    with pytest.raises(ValueError, match="^--gamma 2: "):
        params.replace(gamma=2)


def test_from_dict_reads_a_json_documents_params():
    document = cli_json("--preset", "exact-paper", "--order", "7", "--seed", "3", "--json", "-")
    params = scorelife.Params.from_dict(document["params"])
    assert plain(params.to_dict()) == document["params"]


def test_params_pickle_to_the_same_parameters():
    params = scorelife.Params("Pendulum-v1", gamma=0.75, actions=[-2, 0, 2], state=[0.1, 0.2])
    back = pickle.loads(pickle.dumps(params))
    assert back == params
    assert back.flags() == params.flags()
    assert repr(back) == repr(params)


def test_attributes_are_the_dicts():
    params = scorelife.Params(horizon=30)
    for key, value in params.to_dict().items():
        if key != "steps":
            assert getattr(params, key) == value
    with pytest.raises(AttributeError):
        params.steps
