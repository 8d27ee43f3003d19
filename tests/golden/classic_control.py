#!/usr/bin/env python3
"""Golden data for Pendulum-v1, MountainCar-v0 and Acrobot-v1, written by gymnasium itself.

The sibling of generate.py (same pinned versions, requirements.txt). Run from the
repository root:

    python3 -m venv .venv && .venv/bin/pip install -r tests/golden/requirements.txt \
        && .venv/bin/python tests/golden/classic_control.py

It writes tests/golden/classic_control.json:

  {"gymnasium": str, "numpy": str,
   "numpy_simd": {"baseline": [str], "dispatch": [str], "features": [str]},
   "libm_check": {"samples": int, "sin": bool, "cos": bool, "pow2": bool},
   "systems": {ID: {
       "reset": [[coordinates] * 100],     # env.unwrapped.state after env.reset(seed=s), s = 0..99
       "time_limit": {"policy": str, "steps": int, "terminated": bool, "truncated": bool},
       "trajectories": [
          {"name": str,
           "seed_or_state": int | [floats],  # reset seed, or the state set by hand after reset(0)
           "policy": str,                  # "random" or a controller named below
           "action_seed": int | null,      # np.random.default_rng(action_seed).integers(0, M, n)
           "torques": [floats] | null,     # Pendulum: the action set, digit d applies torques[d]
           "initial": [coordinates],
           "actions": [digits],
           "states": [[coordinates] * n],  # env.unwrapped.state after each step, as float64
           "rewards": [floats],
           "terminated": [bools]}, ...]}}}

Each state is the environment's internal state (`env.unwrapped.state`), never the float32
observation. Steps go through `env.unwrapped.step`, so an episode runs on past termination
and past its TimeLimit; "time_limit" is the wrapped env's (gymnasium.make) own run from
reset(seed=0) under a policy that never terminates, until it says truncated.

Pendulum's digit d is applied as `np.array([torques[d]])`. The controllers:
  Pendulum "pump": with a = angle_normalize(theta), the torque closest to -10 a - theta_dot
      while |a| < 0.6 (holding it up), else to 2 sign(theta_dot) (pumping energy in).
  MountainCar "energy": 2 (right) if velocity >= 0 else 0 (left).
  MountainCar "wall": 0 (left) while position > 0.2, else "energy": it swings ever higher
      but never up the right hill, and into the wall at -1.2.
  Acrobot "pump": 2 (+1) if dtheta1 >= 0 else 0 (-1).

numpy's SIMD dispatch is recorded because these bits are reachable only while numpy's
float64 sin and cos are libm's (true on the machine that wrote the data: "libm_check"
compares np.sin, np.cos and np.float64 ** 2 with libm's sin, cos and pow through ctypes).
Floats are written by Python's json module (repr), which round-trips float64 exactly.
"""

import ctypes
import ctypes.util
import json
import math
import os
import warnings

import gymnasium
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def floats(state):
    return [float(v) for v in np.asarray(state, dtype=np.float64)]


# ---------------------------------------------------------------- the machine's numpy
def simd():
    from numpy._core import _multiarray_umath as umath

    return {
        "baseline": list(umath.__cpu_baseline__),
        "dispatch": list(umath.__cpu_dispatch__),
        "features": sorted(k for k, v in umath.__cpu_features__.items() if v),
    }


def libm_check(samples=20000):
    libm = ctypes.CDLL(ctypes.util.find_library("m"))
    for name, args in (("sin", 1), ("cos", 1), ("pow", 2)):
        f = getattr(libm, name)
        f.restype = ctypes.c_double
        f.argtypes = [ctypes.c_double] * args
    xs = np.random.default_rng(7).uniform(-40.0, 40.0, samples)
    sin = all(float(np.sin(x)) == libm.sin(float(x)) for x in xs)
    sin = sin and bool((np.sin(xs) == np.array([libm.sin(float(x)) for x in xs])).all())
    cos = all(float(np.cos(x)) == libm.cos(float(x)) for x in xs)
    pow2 = all(float(np.float64(x) ** 2) == libm.pow(float(x), 2.0) for x in xs)
    return {"samples": samples, "sin": sin, "cos": cos, "pow2": pow2}


# ---------------------------------------------------------------- controllers
def angle_normalize(x):
    return ((x + np.pi) % (2 * np.pi)) - np.pi


def closest(values, target):
    gaps = [abs(v - target) for v in values]
    return gaps.index(min(gaps))


def pendulum_controller(state, torques):
    th, thd = float(state[0]), float(state[1])
    a = float(angle_normalize(th))
    if abs(a) < 0.6:
        target = -10.0 * a - 1.0 * thd  # hold it up
    else:
        target = 2.0 if thd >= 0 else -2.0  # pump energy
    return closest(torques, target)


def mountaincar_energy(state):
    return 2 if float(state[1]) >= 0 else 0


def acrobot_pump(state):
    return 2 if float(state[2]) >= 0 else 0


# ---------------------------------------------------------------- one system
def run_case(env_id, index, name, steps, seed=None, state=None, policy="random",
             torques=None, m=3):
    env = gymnasium.make(env_id)
    u = env.unwrapped
    env.reset(seed=seed if seed is not None else 0)
    if state is not None:
        u.state = np.array(state, dtype=np.float64)
    initial = floats(u.state)
    if policy == "random":
        action_seed = 3000 + index
        planned = [int(d) for d in np.random.default_rng(action_seed).integers(0, m, steps)]
    else:
        action_seed = None
        planned = None
    actions, states, rewards, terminated = [], [], [], []
    for t in range(steps):
        s = u.state
        if planned is not None:
            d = planned[t]
        elif policy == "pump" and env_id == "Pendulum-v1":
            d = pendulum_controller(s, torques)
        elif policy == "energy":
            d = mountaincar_energy(s)
        elif policy == "wall":
            d = 0 if float(s[0]) > 0.2 else mountaincar_energy(s)
        elif policy == "pump":
            d = acrobot_pump(s)
        else:
            raise SystemExit(f"unknown policy {policy}")
        action = np.array([torques[d]]) if torques is not None else d
        _obs, r, term, trunc, _info = u.step(action)
        assert trunc is False
        actions.append(d)
        states.append(floats(u.state))
        rewards.append(float(r))
        terminated.append(bool(term))
    env.close()
    return {
        "name": name,
        "seed_or_state": seed if seed is not None else [float(v) for v in state],
        "policy": policy,
        "action_seed": action_seed,
        "torques": torques,
        "initial": initial,
        "actions": actions,
        "states": states,
        "rewards": rewards,
        "terminated": terminated,
    }


def time_limit(env_id, policy, action):
    env = gymnasium.make(env_id)
    env.reset(seed=0)
    steps = 0
    while True:
        _obs, _r, term, trunc, _info = env.step(action)
        steps += 1
        if term or trunc:
            env.close()
            return {"policy": policy, "steps": steps, "terminated": bool(term),
                    "truncated": bool(trunc)}


def resets(env_id):
    env = gymnasium.make(env_id)
    out = []
    for s in range(100):
        env.reset(seed=s)
        out.append(floats(env.unwrapped.state))
    env.close()
    return out


def pendulum():
    two = [-2.0, 2.0]
    five = [-2.0, -1.0, 0.0, 1.0, 2.0]
    odd = [-2.0, -0.7, 0.3, 1.5, 2.0]
    n = 400
    cases = [
        dict(name="seed0_random", seed=0, torques=two),
        dict(name="seed1_random", seed=1, torques=two),
        dict(name="seed7_random_five", seed=7, torques=five),
        dict(name="seed9_random_odd", seed=9, torques=odd),
        dict(name="fast_random", state=[3.0, 7.9], torques=two),  # theta_dot clipped at 8
        dict(name="wound_up_random", state=[25.0, -6.0], torques=five),  # |theta| > 2 pi
        dict(name="seed0_pump", seed=0, policy="pump", torques=two),
        dict(name="seed3_pump_five", seed=3, policy="pump", torques=five),
        dict(name="bottom_pump", state=[math.pi, 0.0], policy="pump", torques=odd),
    ]
    trajs = [run_case("Pendulum-v1", i, steps=n, m=len(c["torques"]), **c)
             for i, c in enumerate(cases)]
    return {"reset": resets("Pendulum-v1"),
            "time_limit": time_limit("Pendulum-v1", "torque 0", np.array([0.0])),
            "trajectories": trajs}


def mountaincar():
    n = 300
    cases = [
        dict(name="seed0_random", seed=0),
        dict(name="seed1_random", seed=1),
        dict(name="seed5_random", seed=5),
        dict(name="seed0_energy", seed=0, policy="energy"),
        dict(name="seed4_energy", seed=4, policy="energy"),
        dict(name="seed2_wall", seed=2, policy="wall"),  # into the wall, again and again
        dict(name="near_wall_random", state=[-1.19, -0.069]),
        dict(name="near_goal_energy", state=[0.45, 0.04], policy="energy"),
    ]
    trajs = [run_case("MountainCar-v0", i, steps=n, **c) for i, c in enumerate(cases)]
    return {"reset": resets("MountainCar-v0"),
            "time_limit": time_limit("MountainCar-v0", "action 1 (none)", 1),
            "trajectories": trajs}


def acrobot():
    n = 500
    cases = [
        dict(name="seed0_random", seed=0),
        dict(name="seed1_random", seed=1),
        dict(name="seed8_random", seed=8),
        dict(name="seed0_pump", seed=0, policy="pump"),
        dict(name="seed6_pump", seed=6, policy="pump"),
        dict(name="fast_random", state=[3.0, -3.0, 12.0, -27.0]),  # bounds and wraps
        dict(name="fast_pump", state=[-3.1, 3.1, -12.5, 28.0], policy="pump"),
    ]
    trajs = [run_case("Acrobot-v1", i, steps=n, **c) for i, c in enumerate(cases)]
    return {"reset": resets("Acrobot-v1"),
            "time_limit": time_limit("Acrobot-v1", "action 1 (no torque)", 1),
            "trajectories": trajs}


def main():
    warnings.filterwarnings("ignore")
    gymnasium.logger.min_level = 40
    check = libm_check()
    if not (check["sin"] and check["cos"] and check["pow2"]):
        raise SystemExit(f"numpy's sin/cos/pow differ from libm's here: {check}")
    systems = {"Pendulum-v1": pendulum(), "MountainCar-v0": mountaincar(),
               "Acrobot-v1": acrobot()}
    for env_id, data in systems.items():
        for t in data["trajectories"]:
            first = t["terminated"].index(True) + 1 if True in t["terminated"] else None
            print(f"  {env_id} {t['name']}: first terminated at step {first}, "
                  f"return {sum(t['rewards']):.3f}")
        print(f"  {env_id} time limit: {data['time_limit']}")
    doc = {"gymnasium": gymnasium.__version__, "numpy": np.__version__,
           "numpy_simd": simd(), "libm_check": check, "systems": systems}
    path = os.path.join(HERE, "classic_control.json")
    with open(path, "w") as f:
        json.dump(doc, f, indent=None, separators=(",", ":"), allow_nan=False)
        f.write("\n")
    print(f"wrote {path} ({os.path.getsize(path)} bytes)")


if __name__ == "__main__":
    main()
