"""Dynamic programming's optimum on gymnasium's finite systems, the reference the engine's
value iteration, greedy policy and policy life values are checked against.

Run from a virtual environment with tests/golden/requirements.txt installed:

    python tests/golden/dp.py        # writes tests/golden/dp_optimum.json

dp_optimum.json
    {"gymnasium": str, "numpy": str,
     "cases": [
        {"id": "CliffWalking-v1" | "Taxi-v4", "gamma": float,
         "sweeps": int,                 # value iteration's sweeps until V_{k+1} == V_k
         "value": [float per state],    # V*, bit for bit
         "policy": [int per state],     # pi*, the lowest of equal actions, 0 at a terminal state
         "life": [float per state]}, ...]}   # l_pi* by numpy.linalg.solve (LAPACK's LU)

The rules, written out here from gymnasium's own P table:
  * cost g(s, a) = -reward of the one (deterministic) entry of P[s][a];
  * a terminal state is one that some transition terminates into; V = 0 there;
  * value iteration from V_0 = 0, synchronous: Q(s, a) = g(s, a) + (0 if the next state is
    terminal else gamma * V_k(next)), evaluated as numpy evaluates it (one multiply, one add,
    never fused); V_{k+1}(s) = min_a Q(s, a); stop at the first k with V_{k+1} == V_k
    bit for bit;
  * pi*(s) = argmin_a Q(s, a) under V* (numpy's argmin takes the first: the lowest action);
  * life values of pi (the paper's section 3.2): L = A L + C with A[i, f(i, pi(i))] = 1/M
    for i not terminal and C[i] = pi(i) / M, solved as (I - A) L = C.
"""

import json
import os

import gymnasium
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
GAMMAS = [0.5, 0.8, 0.9, 0.95, 0.99]


def table(env_id):
    env = gymnasium.make(env_id)
    u = env.unwrapped
    n_s, n_a = int(u.observation_space.n), int(u.action_space.n)
    nxt = np.zeros((n_s, n_a), dtype=np.int64)
    g = np.zeros((n_s, n_a))
    terminal = np.zeros(n_s, dtype=bool)
    for s in range(n_s):
        for a in range(n_a):
            (p, n, r, term), = u.P[s][a]
            assert p == 1.0
            nxt[s, a], g[s, a] = n, -float(r)
            if term:
                terminal[n] = True
    env.close()
    return nxt, g, terminal


def optimum(nxt, g, terminal, gamma):
    n_s, n_a = g.shape
    v = np.zeros(n_s)
    sweeps = 0
    while True:
        sweeps += 1
        to_go = np.where(terminal[nxt], 0.0, gamma * v[nxt])
        q = g + to_go
        new = q.min(axis=1)
        new[terminal] = 0.0
        same = np.array_equal(new.view(np.uint64), v.view(np.uint64))
        v = new
        if same:
            break
    q = g + np.where(terminal[nxt], 0.0, gamma * v[nxt])
    policy = q.argmin(axis=1)
    policy[terminal] = 0
    a = np.zeros((n_s, n_s))
    for i in range(n_s):
        if not terminal[i]:
            a[i, nxt[i, policy[i]]] += 1.0 / n_a
    c = policy / n_a
    life = np.linalg.solve(np.eye(n_s) - a, c)
    return sweeps, v, policy, life


def main():
    cases = []
    for env_id in ["CliffWalking-v1", "Taxi-v4"]:
        nxt, g, terminal = table(env_id)
        for gamma in GAMMAS:
            sweeps, v, policy, life = optimum(nxt, g, terminal, gamma)
            cases.append({
                "id": env_id,
                "gamma": gamma,
                "sweeps": sweeps,
                "value": [float(x) for x in v],
                "policy": [int(x) for x in policy],
                "life": [float(x) for x in life],
            })
            print(f"  {env_id} gamma {gamma}: {sweeps} sweeps")
    path = os.path.join(HERE, "dp_optimum.json")
    with open(path, "w") as f:
        json.dump({"gymnasium": gymnasium.__version__, "numpy": np.__version__,
                   "cases": cases}, f, allow_nan=False)
        f.write("\n")
    print(f"wrote {path} ({os.path.getsize(path)} bytes)")


if __name__ == "__main__":
    main()
