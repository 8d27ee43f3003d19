#!/usr/bin/env bash
# The engine now against the engine at a base commit (8b93954 by default),
# both built in release beside each other and run on the same flags in one run.
#
#   benches/compare.sh            # best of 5 runs per binary and workload
#   RUNS=9 benches/compare.sh     # more runs (a busy machine needs them)
#   BASE=<commit> benches/compare.sh
#
# The base is built once in a temporary git worktree, into its own target folder, and its
# binary is cached under target/compare/<commit>/, so reruns only build the current tree.
# Each workload writes `--json`; every member of the base's document must be in the current
# one with the same text (the "same bits" check: node values, samples, fits and trajectories
# all in it), where the current engine may add members the base did not have. Runs of the two
# binaries alternate, so a load change on the machine hits both; each time is the best of RUNS.
# The script exits 1 if any document differs.
#
# Load inflates the ratio (the old engine's many small rayon tasks suffer more from contention
# than the new one's), so after building, the script waits (up to five minutes) for the
# 1-minute load average to fall to 1 or below, and refuses to report when it does not (exit
# 2); FORCE=1 runs anyway and marks the table as measured on a busy machine. The load at the
# start of the measurements and at the end is printed with the table.
set -euo pipefail

runs=${RUNS:-5}
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
base=$(git -C "$root" rev-parse --verify "${BASE:-8b93954}^{commit}")
cache="$root/target/compare/$base"
old="$cache/scorelife-tui"
new="$root/target/release/scorelife-tui"

# name | flags (each workload writes --json FILE after these)
workloads=(
    "500-step approx-paper episode, seed 0|--preset approx-paper --seed 0 --steps 500"
    "exact-paper, optimizer global, seed 1, --steps 300|--preset exact-paper --optimizer global --seed 1 --steps 300"
    "order-14 nodes, horizon 200, origin, quadratic|--preset exact-paper --order 14 --horizon 200 --state 0,0,0,0"
)

# shellcheck source=benches/lib.sh
source "$root/benches/lib.sh"
build_binaries "$root" "$base" "$cache"
# the builds above raise it: wait for it to fall
for ((tries = 0; tries < 30; tries++)); do
    busy "$(load)" || break
    [[ $tries == 0 ]] && echo "waiting for the load average ($(load)) to fall to 1" >&2
    sleep 10
done
start_load=$(load)
if busy "$start_load" && [[ "${FORCE:-0}" != 1 ]]; then
    echo "benches/compare.sh: the load average is $start_load (above 1): ratios taken on a busy" >&2
    echo "machine overstate the speedup; wait for an idle machine, or FORCE=1 to mark the table" >&2
    exit 2
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Seconds of one run of binary $1 writing $2 with flags $3...
run_once() {
    local bin=$1 json=$2
    shift 2
    local start end
    start=$(date +%s.%N)
    "$bin" "$@" --json "$json"
    end=$(date +%s.%N)
    awk -v s="$start" -v e="$end" 'BEGIN { printf "%.4f", e - s }'
}

# Whether every member the base wrote is in the current document with the same text (its
# numbers compared as written, digit for digit): newer engines add members the base did not
# have (the parameters it lacked, each step's `truncated`, the certified minimum), but every
# number both compute must be the same.
base_within() {
    python3 - "$1" "$2" <<'PY'
import json, sys
def load(path):
    with open(path) as f:
        return json.load(f, parse_float=str, parse_int=str)
def within(old, new):
    if isinstance(old, dict):
        return isinstance(new, dict) and all(k in new and within(v, new[k]) for k, v in old.items())
    if isinstance(old, list):
        return isinstance(new, list) and len(old) == len(new) and all(map(within, old, new))
    return old == new
sys.exit(0 if within(load(sys.argv[1]), load(sys.argv[2])) else 1)
PY
}

min() { awk -v a="$1" -v b="$2" 'BEGIN { print (b == "" || a < b) ? a : b }'; }

status=0
table="| work | flags | ${base:0:7} (s) | now (s) | speedup | JSON |"$'\n'"|---|---|---|---|---|---|"
for workload in "${workloads[@]}"; do
    name=${workload%%|*}
    read -r -a flags <<<"${workload#*|}"
    best_old="" best_new=""
    for ((i = 0; i < runs; i++)); do
        best_old=$(min "$(run_once "$old" "$out/old.json" "${flags[@]}")" "$best_old")
        best_new=$(min "$(run_once "$new" "$out/new.json" "${flags[@]}")" "$best_new")
        if cmp -s "$out/old.json" "$out/new.json"; then
            same="identical"
        elif base_within "$out/old.json" "$out/new.json"; then
            same="the base's members identical"
        else
            same="**differs**"
            status=1
            break
        fi
    done
    speedup=$(awk -v o="$best_old" -v n="$best_new" 'BEGIN { printf "%.2f×", o / n }')
    table+=$'\n'"| $name | \`${flags[*]}\` | $best_old | $best_new | $speedup | $same |"
    echo "$name: $best_old s -> $best_new s ($speedup), JSON $same" >&2
done

model=$(lscpu | sed -n 's/^Model name: *//p' | head -n 1)
end_load=$(load)
echo
echo "Best of $runs runs each, alternating; $(nproc) cores, ${model:-unknown CPU}; load average"
echo "$start_load at the start, $end_load at the end."
if busy "$start_load"; then
    echo
    echo "**Measured on a busy machine (load $start_load, FORCE=1): the ratios overstate.**"
fi
echo
echo "$table"
exit "$status"
