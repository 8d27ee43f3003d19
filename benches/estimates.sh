#!/usr/bin/env bash
# What heavy work announces against what it takes, on every system: for each workload below,
# the seconds `scorelife-tui` works out before it starts (printed by examples/estimate.rs for
# the same flags, whether or not the note would be said aloud) and the wall time of the run
# itself, with their ratio. docs/performance.md promises the two within a factor of 3.
#
#   benches/estimates.sh                     # release builds, best of 3 runs per workload
#   RUNS=1 ONLY=Taxi-v4 benches/estimates.sh # one system's rows, one run each
#   PROFILE=dev FORCE=1 benches/estimates.sh # the script itself tried on debug builds
#
# The estimates are calibrated on release builds: only those are the table.
# The measurements wait (up to five minutes) for the 1-minute load average to fall to 1 or
# below; FORCE=1 runs anyway and marks the table as measured on a busy machine.
set -euo pipefail

runs=${RUNS:-3}
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
# shellcheck source=benches/lib.sh
source "$root/benches/lib.sh"

profile=${PROFILE:-release}
folder=$profile
[[ "$profile" == dev ]] && folder=debug
echo "building the binary and examples/estimate.rs ($profile)" >&2
cargo build --quiet --profile "$profile" --bin scorelife-tui --example estimate \
    --manifest-path "$root/Cargo.toml"
bin="$root/target/$folder/scorelife-tui"
estimate="$root/target/$folder/examples/estimate"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# system | flags (OUT stands for a file in the temporary folder); each a few seconds or more
workloads=(
    "CartPole-v1|--order 16 --json OUT.json"
    "CartPole-v1|--preset exact-paper --order 14 --steps 20 --json OUT.json"
    "CartPole-v1|--figure basin --cells 40x40 --json OUT.json"
    "Pendulum-v1|--order 16 --json OUT.json"
    "Pendulum-v1|--figure basin --cells 10x10 --json OUT.json"
    "MountainCar-v0|--order 12 --json OUT.json"
    "MountainCar-v0|--figure basin --cells 12x12 --json OUT.json"
    "Acrobot-v1|--order 10 --json OUT.json"
    "Acrobot-v1|--figure basin --cells 6x6 --json OUT.json"
    "CliffWalking-v1|--order 12 --json OUT.json"
    "CliffWalking-v1|--figure dp --order 12 --export OUT.svg"
    "CliffWalking-v1|--figure basin --json OUT.json"
    "Taxi-v4|--order 8 --json OUT.json"
    "Taxi-v4|--figure dp --order 6 --export OUT.svg"
    "Taxi-v4|--figure basin --json OUT.json"
    "FrozenLake-v1|--order 11 --json OUT.json"
    "FrozenLake-v1|--figure basin --json OUT.json"
    "FrozenLake8x8-v1|--order 10 --json OUT.json"
    "FrozenLake8x8-v1|--figure basin --json OUT.json"
    "CliffWalkingSlippery-v1|--order 8 --json OUT.json"
    "CliffWalkingSlippery-v1|--figure basin --steps 100 --json OUT.json"
)

for ((tries = 0; tries < 30; tries++)); do
    busy "$(load)" || break
    [[ -n "${FORCE:-}" ]] && break
    sleep 10
done
start_load=$(load)
note=""
if busy "$start_load"; then
    [[ -n "${FORCE:-}" ]] || { echo "the load average is $start_load (> 1): not measuring (FORCE=1 to run anyway)" >&2; exit 2; }
    note=" (measured on a busy machine, load $start_load)"
fi

# the best wall time of `runs` runs of the binary with flags, in seconds
best() {
    local best=""
    for ((i = 0; i < runs; i++)); do
        local t0 t1 ms
        t0=$(date +%s%N)
        "$bin" "$@" >/dev/null 2>&1 || { echo "failed: scorelife-tui $*" >&2; exit 1; }
        t1=$(date +%s%N)
        ms=$(( (t1 - t0) / 1000000 ))
        if [[ -z "$best" || $ms -lt $best ]]; then best=$ms; fi
    done
    awk -v ms="$best" 'BEGIN { printf "%.2f", ms / 1000 }'
}

echo
echo "Estimates against the time taken, $(nproc) threads, $profile builds$note:"
echo
echo "| system | flags | announced s | taken s | announced / taken |"
echo "|---|---|---|---|---|"
for row in "${workloads[@]}"; do
    system=${row%%|*}
    flags=${row#*|}
    [[ -n "${ONLY:-}" && "$ONLY" != "$system" ]] && continue
    # shellcheck disable=SC2206
    args=(--system "$system" ${flags//OUT/$out/run})
    announced=$("$estimate" "${args[@]}" | cut -d' ' -f1)
    taken=$(best "${args[@]}")
    ratio=$(awk -v a="$announced" -v t="$taken" 'BEGIN { printf "%.2f", (t > 0 ? a / t : 0) }')
    printf '| %s | `%s` | %.2f | %s | %s |\n' "$system" "$flags" "$announced" "$taken" "$ratio"
done
