#!/usr/bin/env python3
"""A sweep's JSONL rows (scorelife-tui --sweep ... --jsonl FILE) as a Markdown table.

One table row per grid point: its label (the parameters that vary across the input, or
--labels), then the columns asked for, over the point's runs. The files are read in the
order given, each file's rows by index, so one table can join several sweeps.

    python3 scripts/jsonl_table.py rows.jsonl [more.jsonl ...] > table.md
    scorelife-tui --sweep gamma=0.5,0.8 --jsonl - | python3 scripts/jsonl_table.py -

Basin maps (scorelife-tui --figure basin --json FILE, one document a file) make a table of
their own, one line per map: each controller's cells that succeed, and the mean lengths.

    python3 scripts/jsonl_table.py --labels "θ × θ̇|x × θ" basin.json basin-x-theta.json

Options:
    --columns A,B,...   the columns, from: runs, length, return, discounted, success,
                        dp, budget, seeds (default: runs,length,return,discounted,success,budget)
                          runs        the number of runs ("episodes")
                          length      mean episode length
                          return      mean return (gymnasium's rewards summed)
                          discounted  mean discounted cost
                          success     runs that did what the task asks, k/n
                          dp          runs whose return equals the dp controller's from the
                                      same seed and state (the input must hold a dp point)
                          budget      bound-controller plans not certified, summed
                          seeds       each run's length (s0, s1, ...) and the runs that last
                                      to the cap ("reaching CAP")
    --runs-over A,B     parameters that tell a point's runs apart rather than points (as the
                        seed does): e.g. state, for episodes from a list of states
    --labels A|B|...    the first column's text for each point, in order, instead of the
                        parameters that vary ("setting")
    --success-name T    the success column's heading (default: success)
    --label-name T      the first column's heading (default: setting, or the names varied)
"""

import json
import sys

COLUMNS = ["runs", "length", "return", "discounted", "success", "dp", "budget", "seeds"]
DEFAULT = ["runs", "length", "return", "discounted", "success", "budget"]


def basin_table(chosen, documents):
    """One line per basin map: cells that succeed per controller, mean lengths."""
    labels = chosen["labels"] or [f"map {i + 1}" for i in range(len(documents))]
    if len(labels) != len(documents):
        sys.exit(f"--labels: expected {len(documents)} labels, one per map, not {len(labels)}")
    names = [c["name"] for c in documents[0]["controllers"]]
    head = [chosen["label_name"] or "map"]
    head += [f"{name}: cells that {chosen['success_name']}" for name in names]
    head += ["mean length, " + " / ".join(names)]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for label, document in zip(labels, documents):
        cells = [label]
        means = []
        for c in document["controllers"]:
            success = [s for row in c["success"] for s in row]
            lengths = [n for row in c["lengths"] for n in row]
            k, n = sum(success), len(success)
            share = f"{100 * k / n:.1f}".rstrip("0").rstrip(".")
            cells.append(f"{k}/{n} ({share}%)")
            means.append(f"{sum(lengths) / n:.0f}")
        cells.append(" / ".join(means))
        print("| " + " | ".join(cells) + " |")


def basin_document(path):
    """The basin map in a file, or None for a file of sweep rows."""
    with open(path, encoding="utf-8") as handle:
        try:
            document = json.load(handle)
        except json.JSONDecodeError:
            return None
    ok = isinstance(document, dict) and document.get("figure") == "basin"
    return document if ok else None


def read(paths):
    rows = []
    for path in paths or ["-"]:
        handle = sys.stdin if path == "-" else open(path, encoding="utf-8")
        part = [json.loads(line) for line in handle if line.strip()]
        rows += sorted(part, key=lambda row: row["index"])
    return rows


def text(value):
    if isinstance(value, list):
        return ",".join(text(v) for v in value)
    return "none" if value is None else str(value)


def number(value, digits):
    """A number as README prints it: a true minus sign."""
    shown = f"{value:.{digits}f}"
    if shown.startswith("-"):
        shown = "\u2212" + shown[1:]
    return "0.0" if shown in ("\u22120.0",) else shown


def options(argv):
    chosen = {"columns": DEFAULT, "runs_over": [], "labels": None,
              "success_name": "success", "label_name": None}
    files = []
    args = iter(argv)
    for arg in args:
        key = arg.lstrip("-").replace("-", "_")
        if arg.startswith("--") and key in chosen:
            value = next(args, None)
            if value is None:
                sys.exit(f"{arg}: expected a value after it")
            if key == "columns":
                value = value.split(",")
                unknown = [c for c in value if c not in COLUMNS]
                if unknown:
                    sys.exit(f"--columns {','.join(unknown)}: expected some of {', '.join(COLUMNS)}")
            elif key == "runs_over":
                value = value.split(",")
            elif key == "labels":
                value = value.split("|")
            chosen[key] = value
        else:
            files.append(arg)
    return chosen, files


def main():
    chosen, files = options(sys.argv[1:])
    documents = [basin_document(path) for path in files if path != "-"]
    documents = [d for d in documents if d is not None]
    if documents:
        if len(documents) != len(files):
            sys.exit("expected basin documents only, or sweep rows only")
        return basin_table(chosen, documents)
    rows = read(files)
    if not rows:
        sys.exit("no rows")
    apart = set(chosen["runs_over"]) | {"seed"}
    keys = [k for k in rows[0]["params"] if k not in apart]
    varied = [k for k in keys if len({text(r["params"].get(k)) for r in rows}) > 1]
    points = {}
    for row in rows:
        point = tuple(text(row["params"].get(k)) for k in varied)
        points.setdefault(point, []).append(row)
    labels = chosen["labels"]
    if labels is not None and len(labels) != len(points):
        sys.exit(f"--labels: expected {len(points)} labels, one per point, not {len(labels)}")
    # the dp controller's return from each start (system, seed, state), for the dp column
    start = lambda r: (r["params"]["system"], r["seed"], text(r["params"].get("state")))
    dp = {start(r): r["return"] for r in rows if r["params"].get("controller") == "dp"}
    columns = chosen["columns"]
    if "dp" in columns and not dp:
        sys.exit("--columns dp: expected rows of the dp controller among the input")
    width = max(len(runs) for runs in points.values())
    cap = rows[0]["params"]["steps"]
    head = [chosen["label_name"] or ("setting" if labels else " / ".join(varied) or "setting")]
    for column in columns:
        head += {
            "runs": ["episodes"],
            "length": ["mean length"],
            "return": ["mean return"],
            "discounted": ["mean discounted"],
            "success": [chosen["success_name"]],
            "dp": ["DP's return"],
            "budget": ["plans not certified"],
            "seeds": [f"s{i}" for i in range(width)] + [f"reaching {cap}"],
        }[column]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for p, (point, runs) in enumerate(points.items()):
        n = len(runs)
        mean = lambda key: sum(r[key] for r in runs) / n
        cells = [labels[p] if labels else ", ".join(point) or "all"]
        for column in columns:
            if column == "runs":
                cells.append(str(n))
            elif column == "length":
                cells.append(number(mean("length"), 1))
            elif column == "return":
                cells.append(number(mean("return"), 1))
            elif column == "discounted":
                cells.append(number(mean("discounted"), 4))
            elif column == "success":
                cells.append(f"{sum(r['success'] for r in runs)}/{n}")
            elif column == "dp":
                same = sum(dp.get(start(r)) == r["return"] for r in runs)
                cells.append(f"{same}/{n}")
            elif column == "budget":
                cells.append(str(sum(r["budget_hits"] for r in runs)))
            elif column == "seeds":
                lengths = [str(r["length"]) for r in runs]
                lengths += [""] * (width - n)
                reached = sum(r["length"] >= r["params"]["steps"] for r in runs)
                cells += lengths + [f"{reached}/{n}"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
