"""S(l, x) beside a gymnasium rollout, as a notebook would draw them.

gymnasium's own CartPole-v1 is stepped by scorelife's approximate controller (the paper's
eq. 30: a polynomial fit of S at each successor state): each action is
``controller.act(env.unwrapped.state)``. Left: S(l, x) at the episode's initial state, its
Faber-Schauder expansion (the node values), the polynomial fit and the certified minimum
of S. Right: the cart position and the pole angle over the episode, the actions below.

    pip install ./python gymnasium==1.4.0 matplotlib
    python python/examples/score_life.py                 # a window
    python python/examples/score_life.py --out fig.png   # a file

Each cell of a notebook can be a block of ``main`` below.
"""

from __future__ import annotations

import argparse

import gymnasium as gym
import matplotlib
import numpy as np

import scorelife


def rollout(params: scorelife.Params, seed: int, steps: int):
    """gymnasium's CartPole-v1 under the controller of ``params``: the internal states
    before each action, and the actions."""
    env = gym.make("CartPole-v1")
    env.reset(seed=seed)
    controller = scorelife.Controller(params, seed=seed)
    states, actions = [], []
    for _ in range(steps):
        state = env.unwrapped.state.copy()  # f64, not the float32 observation
        action = controller.act(state)
        states.append(state)
        actions.append(action)
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            break
    env.close()
    return np.array(states), np.array(actions)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0, help="env.reset(seed=...) and the controller's")
    parser.add_argument("--steps", type=int, default=200, help="the episode's length at most")
    parser.add_argument("--out", help="write the figure to this file instead of showing it")
    args = parser.parse_args(argv)
    if args.out:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # the paper's approximate experiment: alive cost, gamma 0.8, horizon 200, degree 2
    params = scorelife.Params(seed=args.seed)
    states, actions = rollout(params, args.seed, args.steps)
    curve = scorelife.curve(params, state=states[0])

    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 4.8))
    samples, nodes = curve["samples"], curve["nodes"]
    left.scatter(samples[:, 0], samples[:, 1], s=5, alpha=0.35, label="S at random life values")
    left.plot(nodes[:, 0], nodes[:, 1], lw=0.8, label=f"Faber-Schauder expansion, order {params.order}")
    fit = np.polynomial.Polynomial(curve["poly"]["coefficients"])
    grid = np.linspace(0.0, 1.0, 400)
    left.plot(grid, fit(grid), lw=2, label=f"degree-{params.degree} least-squares fit")
    best = curve["score_min"]
    gap = best["upper"] - best["lower"]
    word = "certified" if best["certified"] else f"best found, within {gap:.2g} of the lower bound"
    left.plot([best["l"]], [best["value"]], "k*", ms=12, label=f"min S = {best['value']:.4g} ({word})")
    left.set_xlabel("life value l")
    left.set_ylabel("S(l, x0)")
    left.set_title(f"S(l, x) at x0 = env.reset(seed={args.seed})")
    left.legend(fontsize=8)

    t = np.arange(len(states))
    right.plot(t, states[:, 0], label="cart position x (m)")
    right.plot(t, states[:, 2], label="pole angle theta (rad)")
    right.step(t, 0.05 * (2 * actions - 1) - 0.3, where="post", lw=0.7, label="action (left/right)")
    right.set_xlabel("step")
    right.set_title(f"gymnasium CartPole-v1 under the approximate controller: {len(states)} steps")
    right.legend(fontsize=8)
    fig.tight_layout()
    if args.out:
        fig.savefig(args.out, dpi=120)
        print(f"wrote {args.out}: {len(states)} steps, min S {best['value']:.6g}")
    else:
        plt.show()


if __name__ == "__main__":
    main()
