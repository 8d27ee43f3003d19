#!/usr/bin/env python3
"""Generate golden reference data for the Rust `scorelife` crate.

The reference is the real thing: gymnasium's CartPole-v1 and numpy's
PCG64 / SeedSequence, at the exact versions pinned in requirements.txt.

How to run (from the repository root):

    python3 -m venv .venv && .venv/bin/pip install -r tests/golden/requirements.txt \
        && .venv/bin/python tests/golden/generate.py

It writes, into the directory containing this script (tests/golden/):

  reset_states.json
      {"gymnasium": str, "numpy": str,
       "states": [[x, x_dot, theta, theta_dot], ...]}   # seeds 0..99, index == seed
      Each state is `env.unwrapped.state` (float64 internal state, not the
      float32 observation) after `env.reset(seed=s)` on
      `gymnasium.make("CartPole-v1")`.

  trajectories.json
      {"gymnasium": str, "numpy": str,
       "truncation_step": int,
       "truncation_terminated": bool,
       "trajectories": [
          {"name": str,
           "seed_or_state": int | [4 floats],  # reset seed, or the hand-set state
           "policy": "random" | "balance",
           "action_seed": int | null,          # np.random.default_rng(action_seed)
           "initial": [4 floats],
           "actions": [500 ints 0/1],
           "states": [[4 floats] * 500],       # env.unwrapped.state after each step
           "terminated": [500 bools],          # as returned by step
           "rewards": [500 floats]}, ...]}
      Stepping uses env.unwrapped.step, so it continues past termination and
      past 500 steps (no TimeLimit / OrderEnforcing / PassiveEnvChecker).
      "random" actions: np.random.default_rng(1000 + case_index).integers(0, 2, 500).
      "balance" actions: 1 if theta + 0.5 * theta_dot > 0 else 0, where theta
      and theta_dot are read from the float64 env.unwrapped.state before the step.
      truncation_step: 1-based number of the step at which the *wrapped* env
      (gymnasium.make, with its TimeLimit(500)) first returned truncated=True,
      running the balance policy from reset(seed=0) until terminated or
      truncated (truncation_terminated is `terminated` on that same step;
      if the episode terminated without truncation, truncation_step is null).

  mary_trajectories.json
      {"gymnasium": str, "numpy": str,
       "trajectories": [
          {"name": str,
           "forces": [M floats],               # the action set U; digit i pushes with forces[i]
           "seed_or_state": int | [4 floats],
           "policy": "random" | "balance",
           "action_seed": int | null,          # np.random.default_rng(action_seed)
           "initial": [4 floats],
           "actions": [500 digits 0..M-1],
           "states": [[4 floats] * 500],       # env.unwrapped.state after each step
           "terminated": [500 bools]}, ...]}
      gymnasium's own CartPole-v1 pushing with any force u: before each step
      env.unwrapped.force_mag = abs(u) and the action is int(u > 0), so its force is
      `force_mag if action == 1 else -force_mag` (a zero force is -0.0).
      "random" digits: np.random.default_rng(2000 + case_index).integers(0, M, 500).
      "balance" digits: the index of the force closest to 100 * (theta + 0.5 * theta_dot)
      (the first on a tie), from the float64 state before the step.

  pcg64_streams.json
      {"numpy": str,
       "streams": [
          {"seed": str,                # decimal
           "spawn_key": [ints],        # [] means no spawn key
           "state_u32": [4 ints],      # SeedSequence(seed, spawn_key).generate_state(4, np.uint32)
           "state_u64": [4 strs],      # ... generate_state(4, np.uint64), decimal strings
           "raw": [8 strs]}, ...]}     # PCG64(SeedSequence(seed, spawn_key)).random_raw(8), decimal

  finite_tables.json
      {"gymnasium": str, "numpy": str,
       "systems": [
          {"id": "CliffWalking-v1" | "Taxi-v4",
           "options": {name: value},      # the constructor's options as gymnasium.make passed them
           "max_episode_steps": int | null,   # gymnasium.make's TimeLimit (null: none)
           "states": int, "actions": int,
           "transitions": [[[next, reward, terminated] per action] per state],
           "reset_states": [int * 100]}, ...]}  # env.reset(seed=s)[0] for s in 0..99
      Each transition is the one entry of env.unwrapped.P[s][a] (the default
      options are deterministic: the script checks that every entry has
      probability 1.0); rewards as floats.

  stochastic_tables.json
      {"gymnasium": str, "numpy": str,
       "systems": [
          {"id": "FrozenLake-v1" | "FrozenLake8x8-v1" | "CliffWalkingSlippery-v1",
           "options": {name: value},      # the constructor's options as gymnasium.make passed them
           "max_episode_steps": int | null,   # gymnasium.make's TimeLimit (null: none)
           "cap": int,                    # the episodes' cap: the TimeLimit, or 500 without one
           "states": int, "actions": int,
           "transitions": [[[[p, next, reward, terminated] per entry] per action] per state],
           "reset_states": [int * 100],   # env.reset(seed=s)[0] for s in 0..99
           "episodes": [
              {"seed": int,               # env.reset(seed=seed)
               "actions": [ints],         # np.random.default_rng(3000 + seed).integers(0, nA, cap)
               "states": [ints],          # the observation after each step taken
               "rewards": [floats],
               "terminated": [bools],
               "truncated": [bools]}, ... seeds 0..99]}, ...]}
      Every entry of env.unwrapped.P[s][a] in gymnasium's order, duplicates kept.
      An episode steps the wrapped env (gymnasium.make, with its TimeLimit where it
      has one) until terminated or truncated; without a TimeLimit the script cuts it
      off after "cap" steps itself (truncated true on that step). The actions are drawn
      up front, so an episode's i-th action does not depend on its states.

All floats are written by Python's json module (repr), which round-trips
float64 exactly.  u64 values are decimal strings since they do not fit in
JSON doubles.

The script also checks, bit for bit, that each reset state equals
`-0.05 + 0.1 * ((raw >> 11) * 2**-53)` for raw = PCG64(SeedSequence(s)).random_raw(4),
which is what numpy's Generator.uniform(-0.05, 0.05) does
(low + (high - low) * next_double, with high - low == 0.1 exactly in float64).
"""

import inspect
import json
import os
import warnings

import gymnasium
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
N_STEPS = 500


def f4(state):
    s = [float(v) for v in state]
    assert len(s) == 4
    return s


def dump(name, obj):
    path = os.path.join(HERE, name)
    with open(path, "w") as f:
        json.dump(obj, f, indent=1, allow_nan=False)
        f.write("\n")
    print(f"wrote {path} ({os.path.getsize(path)} bytes)")


def make_env():
    return gymnasium.make("CartPole-v1")


# ---------------------------------------------------------------- reset states
def reset_state(seed):
    env = make_env()
    env.reset(seed=seed)
    st = np.array(env.unwrapped.state, dtype=np.float64)
    assert st.dtype == np.float64 and st.shape == (4,)
    env.close()
    return st


def uniform_formula(seed):
    raw = np.random.PCG64(np.random.SeedSequence(seed)).random_raw(4)
    out = []
    for r in raw:
        u = float(int(r) >> 11) * 2.0**-53
        out.append(-0.05 + 0.1 * u)
    return out


def gen_reset_states():
    assert 0.05 - (-0.05) == 0.1  # numpy computes scale = high - low
    states = []
    for s in range(100):
        st = f4(reset_state(s))
        expect = uniform_formula(s)
        for a, b in zip(st, expect):
            if a.hex() != b.hex():
                raise SystemExit(
                    f"uniform formula check FAILED for seed {s}: {a!r} != {b!r}"
                )
        states.append(st)
    print("uniform formula check held bit for bit for seeds 0..99")
    dump(
        "reset_states.json",
        {"gymnasium": gymnasium.__version__, "numpy": np.__version__, "states": states},
    )


# ---------------------------------------------------------------- trajectories
def balance_action(state):
    theta, theta_dot = float(state[2]), float(state[3])
    return 1 if theta + 0.5 * theta_dot > 0 else 0


def run_case(index, name, seed=None, state=None, policy="random"):
    env = make_env()
    u = env.unwrapped
    # reset always (initialises steps_beyond_terminated and the RNG)
    env.reset(seed=seed if seed is not None else 0)
    if state is not None:
        u.state = np.array(state, dtype=np.float64)
    initial = f4(u.state)

    if policy == "random":
        action_seed = 1000 + index
        rng = np.random.default_rng(action_seed)
        planned = [int(a) for a in rng.integers(0, 2, size=N_STEPS)]
    else:
        action_seed = None
        planned = None

    actions, states, terminated, rewards = [], [], [], []
    for t in range(N_STEPS):
        a = planned[t] if planned is not None else balance_action(u.state)
        _obs, r, term, trunc, _info = u.step(a)
        assert trunc is False
        actions.append(a)
        states.append(f4(u.state))
        terminated.append(bool(term))
        rewards.append(float(r))
    env.close()
    return {
        "name": name,
        "seed_or_state": seed if seed is not None else [float(v) for v in state],
        "policy": policy,
        "action_seed": action_seed,
        "initial": initial,
        "actions": actions,
        "states": states,
        "terminated": terminated,
        "rewards": rewards,
    }


def truncation_run():
    env = make_env()
    env.reset(seed=0)
    step = 0
    while True:
        a = balance_action(env.unwrapped.state)
        _obs, _r, term, trunc, _info = env.step(a)
        step += 1
        if term or trunc:
            env.close()
            return (step if trunc else None), bool(term)


def gen_trajectories():
    cases = [
        dict(name="seed0_random", seed=0),
        dict(name="seed1_random", seed=1),
        dict(name="seed2_random", seed=2),
        dict(name="seed42_random", seed=42),
        dict(name="zero_state_random", state=[0.0, 0.0, 0.0, 0.0]),
        dict(name="handset_state_random", state=[-0.0039, -0.3902, 0.0058, 0.5853]),
        dict(name="seed0_balance", seed=0, policy="balance"),
        dict(name="handset_state_balance", state=[-0.0039, -0.3902, 0.0058, 0.5853],
             policy="balance"),
    ]
    trajs = [run_case(i, **c) for i, c in enumerate(cases)]
    for t in trajs:
        first = t["terminated"].index(True) + 1 if True in t["terminated"] else None
        print(f"  {t['name']}: first terminated at step {first}")
    trunc_step, trunc_term = truncation_run()
    print(f"truncation_step = {trunc_step} (terminated on that step: {trunc_term})")
    dump(
        "trajectories.json",
        {
            "gymnasium": gymnasium.__version__,
            "numpy": np.__version__,
            "truncation_step": trunc_step,
            "truncation_terminated": trunc_term,
            "trajectories": trajs,
        },
    )


# ---------------------------------------------------------------- M-ary force sets
MARY_FORCE_SETS = [[-10.0, -5.0, 5.0, 10.0], [-10.0, 0.0, 10.0]]


def balance_digit(state, forces):
    target = 100.0 * (float(state[2]) + 0.5 * float(state[3]))
    gaps = [abs(u - target) for u in forces]
    return gaps.index(min(gaps))


def run_mary_case(index, name, forces, seed=None, state=None, policy="random"):
    env = make_env()
    u = env.unwrapped
    env.reset(seed=seed if seed is not None else 0)
    if state is not None:
        u.state = np.array(state, dtype=np.float64)
    initial = f4(u.state)
    m = len(forces)
    if policy == "random":
        action_seed = 2000 + index
        rng = np.random.default_rng(action_seed)
        planned = [int(d) for d in rng.integers(0, m, size=N_STEPS)]
    else:
        action_seed = None
        planned = None

    digits, states, terminated = [], [], []
    for t in range(N_STEPS):
        d = planned[t] if planned is not None else balance_digit(u.state, forces)
        force = forces[d]
        u.force_mag = abs(force)
        _obs, _r, term, trunc, _info = u.step(int(force > 0))
        assert trunc is False
        digits.append(d)
        states.append(f4(u.state))
        terminated.append(bool(term))
    env.close()
    return {
        "name": name,
        "forces": forces,
        "seed_or_state": seed if seed is not None else [float(v) for v in state],
        "policy": policy,
        "action_seed": action_seed,
        "initial": initial,
        "actions": digits,
        "states": states,
        "terminated": terminated,
    }


def gen_mary_trajectories():
    cases = []
    for forces in MARY_FORCE_SETS:
        label = "U" + "_".join(f"{u:g}" for u in forces)
        cases += [
            dict(name=f"{label}_seed0_random", forces=forces, seed=0),
            dict(name=f"{label}_seed3_random", forces=forces, seed=3),
            dict(name=f"{label}_zero_state_random", forces=forces, state=[0.0, 0.0, 0.0, 0.0]),
            dict(name=f"{label}_still_tilted_random", forces=forces, state=[0.0, 0.0, -0.01, 0.0]),
            dict(name=f"{label}_seed0_balance", forces=forces, seed=0, policy="balance"),
            dict(name=f"{label}_handset_state_balance", forces=forces,
                 state=[-0.0039, -0.3902, 0.0058, 0.5853], policy="balance"),
        ]
    trajs = [run_mary_case(i, **c) for i, c in enumerate(cases)]
    for t in trajs:
        first = t["terminated"].index(True) + 1 if True in t["terminated"] else None
        print(f"  {t['name']}: first terminated at step {first}")
    dump(
        "mary_trajectories.json",
        {"gymnasium": gymnasium.__version__, "numpy": np.__version__, "trajectories": trajs},
    )


# ---------------------------------------------------------------- PCG64 streams
def gen_pcg64():
    seeds = [0, 1, 2, 7, 42, 123456789, 2**32 + 5, 2**63 + 11]
    keys = [(), (0,), (1,)]
    streams = []
    for seed in seeds:
        for key in keys:
            ss = np.random.SeedSequence(seed, spawn_key=key)
            raw = np.random.PCG64(np.random.SeedSequence(seed, spawn_key=key)).random_raw(8)
            streams.append(
                {
                    "seed": str(seed),
                    "spawn_key": list(key),
                    "state_u32": [int(v) for v in ss.generate_state(4, np.uint32)],
                    "state_u64": [str(int(v)) for v in ss.generate_state(4, np.uint64)],
                    "raw": [str(int(v)) for v in raw],
                }
            )
    dump("pcg64_streams.json", {"numpy": np.__version__, "streams": streams})


# ---------------------------------------------------------------- finite systems
FINITE_OPTIONS = {
    "CliffWalking-v1": ["is_slippery"],
    "Taxi-v4": ["is_rainy", "fickle_passenger"],
}


def gen_finite():
    systems = []
    for env_id, option_names in FINITE_OPTIONS.items():
        env = gymnasium.make(env_id)
        u = env.unwrapped
        # the constructor's defaults with what gymnasium.make passed on top
        defaults = inspect.signature(type(u).__init__).parameters
        options = {name: env.spec.kwargs.get(name, defaults[name].default)
                   for name in option_names}
        assert not any(options.values()), f"{env_id}: {options} are not deterministic"
        n_s, n_a = int(u.observation_space.n), int(u.action_space.n)
        transitions = []
        for s in range(n_s):
            row = []
            for a in range(n_a):
                entries = u.P[s][a]
                assert len(entries) == 1 and entries[0][0] == 1.0, (env_id, s, a, entries)
                _p, nxt, r, term = entries[0]
                row.append([int(nxt), float(r), bool(term)])
            transitions.append(row)
        resets = []
        for seed in range(100):
            obs, _info = env.reset(seed=seed)
            resets.append(int(obs))
        systems.append(
            {
                "id": env_id,
                "options": options,
                "max_episode_steps": env.spec.max_episode_steps,
                "states": n_s,
                "actions": n_a,
                "transitions": transitions,
                "reset_states": resets,
            }
        )
        print(f"  {env_id}: options {options}, max_episode_steps {env.spec.max_episode_steps}, "
              f"{len(set(resets))} distinct reset states")
        env.close()
    dump(
        "finite_tables.json",
        {"gymnasium": gymnasium.__version__, "numpy": np.__version__, "systems": systems},
    )


STOCHASTIC_OPTIONS = {
    "FrozenLake-v1": ["map_name", "is_slippery", "success_rate"],
    "FrozenLake8x8-v1": ["map_name", "is_slippery", "success_rate"],
    "CliffWalkingSlippery-v1": ["is_slippery"],
}
UNCAPPED_STEPS = 500


def gen_stochastic():
    systems = []
    for env_id, option_names in STOCHASTIC_OPTIONS.items():
        env = gymnasium.make(env_id)
        u = env.unwrapped
        defaults = inspect.signature(type(u).__init__).parameters
        options = {name: env.spec.kwargs.get(name, defaults[name].default)
                   for name in option_names}
        assert options["is_slippery"], (env_id, options)
        n_s, n_a = int(u.observation_space.n), int(u.action_space.n)
        transitions = []
        for s in range(n_s):
            row = []
            for a in range(n_a):
                row.append([[float(p), int(nxt), float(r), bool(term)]
                            for p, nxt, r, term in u.P[s][a]])
            transitions.append(row)
        resets = []
        for seed in range(100):
            obs, _info = env.reset(seed=seed)
            resets.append(int(obs))
        cap = env.spec.max_episode_steps or UNCAPPED_STEPS
        episodes = []
        for seed in range(100):
            actions = [int(a) for a in np.random.default_rng(3000 + seed).integers(0, n_a, cap)]
            env.reset(seed=seed)
            states, rewards, terms, truncs = [], [], [], []
            for i, a in enumerate(actions):
                obs, r, term, trunc, _info = env.step(a)
                trunc = bool(trunc) or (env.spec.max_episode_steps is None and i + 1 == cap)
                states.append(int(obs))
                rewards.append(float(r))
                terms.append(bool(term))
                truncs.append(trunc)
                if term or trunc:
                    break
            episodes.append({"seed": seed, "actions": actions[:len(states)], "states": states,
                             "rewards": rewards, "terminated": terms, "truncated": truncs})
        systems.append(
            {
                "id": env_id,
                "options": options,
                "max_episode_steps": env.spec.max_episode_steps,
                "cap": cap,
                "states": n_s,
                "actions": n_a,
                "transitions": transitions,
                "reset_states": resets,
                "episodes": episodes,
            }
        )
        lengths = [len(e["states"]) for e in episodes]
        print(f"  {env_id}: options {options}, cap {cap}, episode lengths "
              f"{min(lengths)}..{max(lengths)}")
        env.close()
    dump(
        "stochastic_tables.json",
        {"gymnasium": gymnasium.__version__, "numpy": np.__version__, "systems": systems},
    )


def main():
    warnings.filterwarnings("ignore")
    gymnasium.logger.min_level = 40  # silence "step after terminated" warnings
    gen_reset_states()
    gen_trajectories()
    gen_mary_trajectories()
    gen_pcg64()
    gen_finite()
    gen_stochastic()


if __name__ == "__main__":
    main()
