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
# Each workload writes `--json`; the old and new documents must be byte-identical (the
# "same bits" check: node values, samples, fits and trajectories all in it), but for the
# `params` member when the current engine records parameters the base did not have. Runs of the two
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

# The document without its "params" member (an object of plain values and arrays): newer
# engines record parameters the base did not have (such as the action set), but every
# computed number must be the same.
# Newer engines also write `truncated` beside `terminated` in each trajectory step.
without_params() { sed -E -e 's/"params":\{[^{}]*\},?//' -e 's/,"truncated":(true|false)//g' "$1"; }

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
        elif cmp -s <(without_params "$out/old.json") <(without_params "$out/new.json"); then
            same="identical but params, truncated"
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
