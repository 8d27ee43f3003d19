"""The package's speed against the command line's, interleaved best-of-N.

Each round runs every contender once, in turn, so a machine that slows down slows them
all; each contender's best round is reported. Run on an idle machine, with the release
binary (``cargo build --release``) and the package installed (``pip install ./python``):

    python python/bench/compare.py                  # all three, 7 rounds
    python python/bench/compare.py --rounds 11 --only curve act
    python python/bench/compare.py --cli target/release/scorelife-tui --no-ray

1. ``curve``: ``scorelife.curve`` at order 14 against ``scorelife-tui --order 14 --json``
   (the same work: nodes, samples, fit, certified minimum, the document; the command line
   also starts a process and writes text). Target: within 10%.
2. ``act``: a Python loop of 500 ``Controller.act`` calls on CartPole (approx-paper, seed
   0, an episode that lasts 500 steps) against the command line's episode: the time of
   ``--steps 500 --json`` less that of ``--steps 0 --json`` at the state it ends in (its
   curve). ``scorelife.episode`` (the same loop inside the engine) gives the boundary's
   own cost per call. Target: within 10%.
3. ``basin``: ``scorelife.ray.basin`` on a local Ray of 2 CPUs (its start-up and a first
   map excluded) against ``--figure basin --json`` at 21x21. Target: at most 1.3x.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import scorelife

REPO = pathlib.Path(__file__).resolve().parents[2]


def cli_time(cli: str, *flags: str) -> float:
    started = time.perf_counter()
    subprocess.run([cli, *flags], check=True, stdout=subprocess.DEVNULL, stdin=subprocess.DEVNULL)
    return time.perf_counter() - started


def timed(f) -> float:
    started = time.perf_counter()
    f()
    return time.perf_counter() - started


def rounds(contenders: dict, n: int) -> dict:
    """Best time of each contender over n interleaved rounds."""
    best = {name: float("inf") for name in contenders}
    for _ in range(n):
        for name, run in contenders.items():
            best[name] = min(best[name], run())
    return best


def report(title: str, best: dict, base: str, other: str, target: str):
    ratio = best[other] / best[base]
    print(f"\n{title}")
    for name, seconds in best.items():
        print(f"  {name:<44} {seconds * 1000:9.1f} ms")
    print(f"  {other} / {base} = {ratio:.3f}  (target: {target})")


def bench_curve(cli: str, n: int):
    params = scorelife.Params(order=14)
    best = rounds(
        {
            "scorelife-tui --order 14 --json": lambda: cli_time(cli, "--order", "14", "--json", "-"),
            "scorelife.curve(Params(order=14))": lambda: timed(lambda: scorelife.curve(params)),
        },
        n,
    )
    report("curve at order 14", best, "scorelife-tui --order 14 --json", "scorelife.curve(Params(order=14))", "<= 1.10")


def bench_act(cli: str, n: int):
    params = scorelife.Params(seed=0)
    episode = scorelife.episode(params, 500)
    states = [list(s) for s in episode["state"]]
    assert len(states) == 500, "the seed-0 episode should last 500 steps"
    final = ",".join(repr(float(v)) for v in episode["final_state"])

    def loop():
        controller = scorelife.Controller(params)
        for state in states:
            controller.act(state)

    def gym_loop():
        import gymnasium as gym

        env = gym.make("CartPole-v1")
        env.reset(seed=0)
        controller = scorelife.Controller(params)
        for _ in range(500):
            env.step(controller.act(env.unwrapped.state))

    contenders = {
        "cli --steps 500 --json": lambda: cli_time(cli, "--seed", "0", "--steps", "500", "--json", "-"),
        "cli --steps 0 --json at the final state": lambda: cli_time(cli, "--state", final, "--json", "-"),
        "500 x Controller.act (states given)": lambda: timed(loop),
        "scorelife.episode(params, 500)": lambda: timed(lambda: scorelife.episode(params, 500)),
    }
    try:
        import gymnasium  # noqa: F401

        contenders["500 x act + gymnasium's env.step"] = lambda: timed(gym_loop)
    except ImportError:
        pass
    best = rounds(contenders, n)
    best["cli episode (500 steps, its curve taken off)"] = (
        best["cli --steps 500 --json"] - best["cli --steps 0 --json at the final state"]
    )
    report(
        "500 decisions on CartPole (approx-paper, seed 0)",
        best,
        "cli episode (500 steps, its curve taken off)",
        "500 x Controller.act (states given)",
        "<= 1.10",
    )
    per_call = (best["500 x Controller.act (states given)"] - best["scorelife.episode(params, 500)"]) / 500
    print(f"  the boundary: {per_call * 1e6:.1f} us a call (act's loop less the engine's own)")


def bench_basin(cli: str, n: int):
    import ray

    import scorelife.ray as sray

    params = scorelife.Params()
    with tempfile.TemporaryDirectory() as tmp:
        ray.init(num_cpus=2, include_dashboard=False, _temp_dir=tmp, log_to_driver=False)
        try:
            sray.basin(params, cells=(3, 2), steps=20)  # start-up: workers import scorelife
            best = rounds(
                {
                    "scorelife-tui --figure basin --json (21x21)": lambda: cli_time(
                        cli, "--figure", "basin", "--json", "-"
                    ),
                    "scorelife.ray.basin, 2 workers": lambda: timed(lambda: sray.basin(params)),
                },
                n,
            )
        finally:
            ray.shutdown()
    report(
        "basin map 21x21",
        best,
        "scorelife-tui --figure basin --json (21x21)",
        "scorelife.ray.basin, 2 workers",
        "<= 1.30",
    )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=str(REPO / "target" / "release" / "scorelife-tui"))
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--only", nargs="*", choices=["curve", "act", "basin"])
    parser.add_argument("--no-ray", action="store_true", help="leave out the basin map")
    args = parser.parse_args(argv)
    if not os.path.exists(args.cli):
        sys.exit(f"no binary at {args.cli}: cargo build --release, or --cli PATH")
    version = subprocess.run([args.cli, "--version"], capture_output=True, text=True).stdout.strip()
    print(f"{version} against scorelife {scorelife.__version__}; best of {args.rounds} rounds, interleaved")
    wanted = args.only or ["curve", "act"] + ([] if args.no_ray else ["basin"])
    for name in wanted:
        {"curve": bench_curve, "act": bench_act, "basin": bench_basin}[name](args.cli, args.rounds)


if __name__ == "__main__":
    main()
