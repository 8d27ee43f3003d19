#!/usr/bin/env bash
# What the certified search of min S costs whole processes (release builds, one run each):
#  - the growth of a plain `--json` run (default budget) against the engine at a base commit
#    from before the search (197e70e by default), both built beside each other;
#  - the whole-process times of the workloads docs/performance.md states targets for, with a budget
#    large enough to certify.
#
#   benches/search_cost.sh          # best of 5 runs per binary and workload
#   RUNS=9 BASE=<commit> benches/search_cost.sh
#
# The base is built once in a temporary git worktree and cached under target/compare/<commit>/
# (as benches/compare.sh does). Runs of the two binaries alternate, and the measurements wait
# (up to five minutes) for the 1-minute load average to fall to 1 or below; FORCE=1 runs anyway
# and marks the table as measured on a busy machine.
set -euo pipefail

runs=${RUNS:-5}
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
base=$(git -C "$root" rev-parse --verify "${BASE:-197e70e}^{commit}")
cache="$root/target/compare/$base"
old="$cache/scorelife-tui"
new="$root/target/release/scorelife-tui"

# shellcheck source=benches/lib.sh
source "$root/benches/lib.sh"
build_binaries "$root" "$base" "$cache"
for ((tries = 0; tries < 30; tries++)); do
    busy "$(load)" || break
    sleep 10
done
start_load=$(load)
note=""
if busy "$start_load"; then
    [[ -n "${FORCE:-}" ]] || { echo "the load average is $start_load (> 1): not measuring (FORCE=1 to run anyway)" >&2; exit 2; }
    note=" (measured on a busy machine)"
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# the best wall time of `runs` runs of a binary with flags, in milliseconds
best() {
    local bin=$1; shift
    local best=""
    for ((i = 0; i < runs; i++)); do
        local t0 t1 ms
        t0=$(date +%s%N)
        "$bin" "$@" >/dev/null 2>&1
        t1=$(date +%s%N)
        ms=$(( (t1 - t0) / 1000000 ))
        if [[ -z "$best" || $ms -lt $best ]]; then best=$ms; fi
    done
    echo "$best"
}

echo
echo "| plain \`--json\` run (default budget) | ${base:0:7} ms | now ms | growth ms |"
echo "|---|---|---|---|"
for flags in "--preset approx-paper" "--preset exact-paper"; do
    # shellcheck disable=SC2086
    a=$(best "$old" $flags --json "$out/a.json")
    # shellcheck disable=SC2086
    b=$(best "$new" $flags --json "$out/b.json")
    echo "| \`$flags\` | $a | $b | $((b - a)) |"
done

echo
echo "| workload (whole \`--json\` run, certified) | target | best ms |"
echo "|---|---|---|"
target() {
    local name=$1 goal=$2; shift 2
    echo "| $name | $goal | $(best "$new" "$@") |"
}
target "exact-paper from seed 0 (γ 0.5, H 100)" "≤ 50" --preset exact-paper --budget 4000000 --json "$out/c.json"
target "exact-paper, γ 0.8, from (0.01, 0.02, 0.03, 0.04)" "≤ 1500" --preset exact-paper --gamma 0.8 --state 0.01,0.02,0.03,0.04 --budget 4000000 --json "$out/c.json"
target "Taxi from 314, γ 0.9, H 60" "≤ 300" --system Taxi-v4 --state 314 --gamma 0.9 --horizon 60 --budget 4000000 --json "$out/c.json"
target "CliffWalking's every state, γ 0.9, H 100 (--figure bound)" "≤ 1000" --system CliffWalking-v1 --figure bound --gamma 0.9 --horizon 100 --export "$out/b.svg"
echo
echo "load average $start_load at the start, $(load) at the end$note; $(nproc) cores"
