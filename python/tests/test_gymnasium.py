"""The controller driving gymnasium's own environments: the command line's episode,
state for state and action for action."""

import gymnasium as gym
import numpy as np
import pytest

import scorelife
from conftest import cli_json, plain, same_bits


def drive(env_id, params, seed, steps, read_state):
    """An episode of gymnasium's own environment, each action the controller's on the
    environment's internal state."""
    env = gym.make(env_id)
    env.reset(seed=seed)
    controller = scorelife.Controller(params, seed=seed)
    states, actions = [], []
    for _ in range(steps):
        state = read_state(env.unwrapped)
        action = controller.act(state)
        states.append(plain(state))
        actions.append(action)
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            break
    env.close()
    return states, actions


@pytest.mark.parametrize(
    "kwargs, flags, seed",
    [
        ({}, [], 0),
        ({}, [], 3),
        ({"preset": "exact-paper", "optimizer": "global"}, ["--preset", "exact-paper", "--optimizer", "global"], 1),
        ({"controller": "bound", "horizon": 30, "budget": 2000}, ["--controller", "bound", "--horizon", "30", "--budget", "2000"], 2),
    ],
)
def test_cartpole_driven_by_gymnasium_is_the_command_lines_episode(kwargs, flags, seed):
    params = scorelife.Params(**kwargs)
    states, actions = drive("CartPole-v1", params, seed, 500, lambda env: env.state)
    document = cli_json(*flags, "--seed", str(seed), "--steps", "500", "--json", "-")
    trajectory = document["trajectory"]
    assert len(states) == len(trajectory) > 1
    assert same_bits(states, [row["state"] for row in trajectory])
    assert actions == [row["action"] for row in trajectory]


def test_cliffwalking_driven_by_gymnasium_is_the_command_lines_episode():
    params = scorelife.Params("CliffWalking-v1", horizon=60)
    states, actions = drive("CliffWalking-v1", params, 0, 500, lambda env: env.s)
    document = cli_json("--system", "CliffWalking-v1", "--horizon", "60", "--steps", "500", "--json", "-")
    trajectory = document["trajectory"]
    assert [[s] for s in states] == [row["state"] for row in trajectory]
    assert actions == [row["action"] for row in trajectory]
    assert len(actions) > 5


def test_episode_is_the_command_lines_trajectory():
    params = scorelife.Params(preset="exact-paper", seed=5, optimizer="global")
    episode = scorelife.episode(params, 500)
    document = cli_json("--preset", "exact-paper", "--seed", "5", "--optimizer", "global", "--steps", "500", "--json", "-")
    trajectory = document["trajectory"]
    assert episode["length"] == len(trajectory)
    assert episode["state"].shape == (len(trajectory), 4)
    for key in ("step", "state", "action", "cost", "terminated", "truncated"):
        assert same_bits(episode[key], [row[key] for row in trajectory]), key
    assert same_bits(episode["final_state"], document["state"])
    assert plain(episode["params"]) == {**document["params"], "steps": 500}


def test_act_refuses_an_observation_and_a_wrong_state():
    controller = scorelife.Controller(scorelife.Params())
    env = gym.make("CartPole-v1")
    observation, _ = env.reset(seed=0)
    with pytest.raises(TypeError, match=r"^--state array\(\[.*float32\): expected four finite numbers"):
        controller.act(observation)
    with pytest.raises(ValueError, match=r"^--state 1,2: expected four finite numbers x,xd,th,thd$"):
        controller.act([1.0, 2.0])
    with pytest.raises(ValueError, match=r"^--state NaN: expected four finite numbers"):
        controller.act([0.0, float("nan"), 0.0, 0.0])
    with pytest.raises(TypeError):
        controller.act("0,0,0,0")
    # still deciding after the refusals
    assert controller.act(env.unwrapped.state) in (0, 1)
    cliff = scorelife.Controller(scorelife.Params("CliffWalking-v1"))
    with pytest.raises(ValueError, match=r"^--state 48: expected one integer state index in 0..=47$"):
        cliff.act(48)
    assert cliff.act(np.int64(36)) in range(4)


def test_reset_starts_the_stream_again():
    params = scorelife.Params(seed=0)
    controller = scorelife.Controller(params)
    env = gym.make("CartPole-v1")
    env.reset(seed=0)
    state = env.unwrapped.state
    first = [controller.act(state) for _ in range(3)]
    controller.reset()
    assert [controller.act(state) for _ in range(3)] == first
    controller.reset(seed=4)
    assert controller.params.seed == 4
