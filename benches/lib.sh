# What the comparison scripts share (sourced, not run): the base engine built once into a
# cache beside the current one, and the load average they wait on.

# Builds the binary of commit $base into $cache/scorelife-tui (once, in a temporary git
# worktree with its own target folder), then the current tree's release binary.
build_binaries() {
    local root=$1 base=$2 cache=$3
    local old="$cache/scorelife-tui"
    if [[ ! -x "$old" ]]; then
        echo "building ${base:0:7} (once; cached in ${cache#"$root"/})" >&2
        mkdir -p "$cache"
        local tree
        tree=$(mktemp -d)
        git -C "$root" worktree add --quiet --detach "$tree/src" "$base"
        # shellcheck disable=SC2064
        trap "git -C '$root' worktree remove --force '$tree/src'; rm -rf '$tree'" EXIT
        cargo build --quiet --release --locked --bin scorelife-tui \
            --manifest-path "$tree/src/Cargo.toml" --target-dir "$cache/target"
        cp "$cache/target/release/scorelife-tui" "$old.tmp"
        mv "$old.tmp" "$old"
        git -C "$root" worktree remove --force "$tree/src"
        rm -rf "$tree"
        trap - EXIT
    fi
    echo "building the current tree" >&2
    cargo build --quiet --release --bin scorelife-tui --manifest-path "$root/Cargo.toml"
}

# The 1-minute load average, from /proc/loadavg; busy above 1.
load() { cut -d' ' -f1 /proc/loadavg; }
busy() { awk -v l="$1" 'BEGIN { exit !(l > 1.0) }'; }
