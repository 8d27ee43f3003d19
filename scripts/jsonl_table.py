#!/usr/bin/env python3
"""A sweep's JSONL rows (scorelife-tui --sweep ... --jsonl FILE) as a Markdown table.

One table row per grid point: the parameters that vary across the file, then over the
point's seeds the runs, the mean length, mean return, mean discounted cost, successes
and (bound controller) plans not certified.

    python3 scripts/jsonl_table.py rows.jsonl [more.jsonl ...] > table.md
    scorelife-tui --sweep gamma=0.5,0.8 --jsonl - | python3 scripts/jsonl_table.py -
"""

import json
import sys


def read(paths):
    rows = []
    for path in paths or ["-"]:
        handle = sys.stdin if path == "-" else open(path, encoding="utf-8")
        rows += [json.loads(line) for line in handle if line.strip()]
    return sorted(rows, key=lambda row: row["index"])


def text(value):
    if isinstance(value, list):
        return ",".join(text(v) for v in value)
    return "none" if value is None else str(value)


def main():
    rows = read(sys.argv[1:])
    if not rows:
        sys.exit("no rows")
    keys = [k for k in rows[0]["params"] if k != "seed"]
    varied = [k for k in keys if len({text(r["params"][k]) for r in rows}) > 1]
    points = {}
    for row in rows:
        point = tuple(text(row["params"][k]) for k in varied)
        points.setdefault(point, []).append(row)
    head = varied + ["runs", "mean length", "mean return", "mean discounted",
                     "successes", "budget hits"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for point, runs in points.items():
        n = len(runs)
        mean = lambda key: sum(r[key] for r in runs) / n
        cells = list(point) + [
            str(n),
            f"{mean('length'):.1f}",
            f"{mean('return'):.2f}",
            f"{mean('discounted'):.4f}",
            f"{sum(r['success'] for r in runs)}/{n}",
            str(sum(r["budget_hits"] for r in runs)),
        ]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
