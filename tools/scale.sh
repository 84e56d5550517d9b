#!/usr/bin/env bash
# Measures generation and rustc on the scale robots, one function at a time.
#
#   tools/scale.sh [OUT.tsv] [SPEC...]     SPEC = "chain 50" (default: a built-in matrix)
#
# For each robot and function: the generator (tests/scale.rs `scale_generate`,
# one process each) under /usr/bin/time — wall time and peak RSS — then rustc
# compiling the emitted file as a library, release (opt-level 3, 16 codegen
# units: cargo's release profile) and debug (opt-level 0, full debuginfo,
# 256 units: cargo's dev profile), each under /usr/bin/time with a timeout
# (KINODYN_SCALE_TIMEOUT seconds, default 900). Columns:
#   shape dof function ops lets lines gen_s gen_rss_mb release_s release_rss_mb debug_s debug_rss_mb
# (`lets`: temporaries, one `let` each, in the function's body). A timeout
# shows as `>T`, rustc overflowing its stack (SIGSEGV, "rustc has overflowed
# its stack") as `overflow`. Run it on a quiet machine: timings are wall clock.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
out=${1:-target/scale.tsv}
shift || true
timeout_s=${KINODYN_SCALE_TIMEOUT:-900}
functions=${KINODYN_SCALE_FUNCTIONS:-fk jacobian jdot_qd mass_matrix coriolis gravity inverse_dynamics forward_dynamics}
if [ $# -eq 0 ]; then
    set -- "chain 10" "chain 20" "chain 30" "chain 50" "tree 198"
fi

bin=$(cargo test --release -p kinodyn-tests --test scale --no-run 2>&1 \
    | sed -n 's/.*Executable .*(\(.*\)).*/\1/p' | tail -1)
[ -x "$bin" ] || { echo "could not build the scale tool" >&2; exit 1; }
deps=$root/target/release/deps
kinodyn=$(ls -t "$deps"/libkinodyn-*.rlib | head -1)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# rustc FILE MODE -> "seconds rss_mb" or ">T -"
compile() {
    local flags
    if [ "$2" = release ]; then
        flags="-C opt-level=3 -C codegen-units=16"
    else
        flags="-C opt-level=0 -C debuginfo=2 -C codegen-units=256"
    fi
    printf '#![allow(dead_code, unused)]\ninclude!("%s");\n' "$1" > "$work/lib.rs"
    if /usr/bin/time -f "%e %M" -o "$work/time" timeout "$timeout_s" \
        rustc --edition 2024 --crate-type lib --crate-name scaled $flags \
        --extern kinodyn="$kinodyn" -L dependency="$deps" \
        -o "$work/libscaled.rlib" "$work/lib.rs" > "$work/rustc.log" 2>&1; then
        tail -1 "$work/time" | awk '{printf "%s %.0f", $1, $2 / 1024}'
    else
        local rc=$?
        if [ $rc = 124 ]; then
            echo ">$timeout_s -"
        elif [ $rc = 139 ] || grep -q "overflowed its stack" "$work/rustc.log"; then
            echo "overflow $(tail -1 "$work/time" | awk '{printf "%.0f", $2 / 1024}')"
        else
            echo "error -"
            tail -3 "$work/rustc.log" >&2
        fi
    fi
}

printf 'shape\tdof\tfunction\tops\tlets\tlines\tgen_s\tgen_rss_mb\trelease_s\trelease_rss_mb\tdebug_s\tdebug_rss_mb\n' | tee "$out"
for spec in "$@"; do
    for f in $functions; do
        file=$work/gen.rs
        line=$(KINODYN_SCALE="$spec" KINODYN_SCALE_FUNCTIONS=$f KINODYN_SCALE_OUT=$file \
            /usr/bin/time -f "TIME %e %M" -o "$work/gen.time" \
            "$bin" --ignored --exact scale_generate --nocapture 2>&1 | grep '^SCALE') || {
            echo "generation failed: $spec $f" >&2; continue; }
        read -r _ dof _links _nodes ops lines _bytes _build total <<< "$line"
        read -r _ _gen_wall gen_kb < "$work/gen.time"
        lets=$(grep -c '^ *let t[0-9]' "$file" || true)
        read -r rel_s rel_mb <<< "$(compile "$file" release)"
        read -r dbg_s dbg_mb <<< "$(compile "$file" debug)"
        printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "${spec% *}" "$dof" "$f" "$ops" \
            "$lets" "$lines" "$total" "$((gen_kb / 1024))" "$rel_s" "$rel_mb" "$dbg_s" "$dbg_mb" | tee -a "$out"
    done
done
