#!/usr/bin/env bash
# Generation and release compile time per robot (issue #13's table): for each
# robot, `kinodyn gen` (wall time) and rustc compiling the emitted file as a
# library against the workspace's `kinodyn` in release (opt-level 3, 16
# codegen units: cargo's release profile), each under /usr/bin/time.
#
#   tools/compile_times.sh [OUT.md]      (default target/compile_times.md)
#
# Robots: the Panda with every function and every control law (pose task,
# the joint-limit constraint), the UR5 with the defaults, Solo12 on a free
# flyer with the defaults, the 60-joint chain and the 120-joint tree of
# tests/fixtures/looped with every function (looped where Emission::Auto
# loops them). Needs cargo; builds the CLI and the kinodyn rlib in release
# first. About 4 minutes on 2 cores. Run it on a quiet machine: wall clock.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-target/compile_times.md}
cargo build --release -q -p kinodyn-cli -p kinodyn
kinodyn=$(ls -t target/release/deps/libkinodyn-*.rlib | head -1)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
all=kinematics,dynamics,energy,derivatives,identification,centroidal
robots=(
    "panda|robots/panda.urdf --ee panda_hand_tcp --functions $all --control all --constraint limits=joint_limits()"
    "ur5|robots/ur5.urdf --ee tool0"
    "solo12 (floating)|robots/extra/base/solo12.urdf --ee FR_FOOT --base floating"
    "chain60|tests/fixtures/looped/chain60.urdf --ee fixed_link62 --functions $all"
    "tree120|tests/fixtures/looped/tree120.urdf --ee ee_mount0 --functions $all"
)
{
    echo "$(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, $(rustc --version | cut -d' ' -f1-2), kinodyn $(git rev-parse --short HEAD), $(date -u '+%Y-%m-%d %H:%M UTC'), load $(cut -d' ' -f1 /proc/loadavg)"
    echo
    echo "| robot | functions (looped) | generated source | generation | release compile | rustc peak memory |"
    echo "|---|---:|---:|---:|---:|---:|"
} > "$out"
for entry in "${robots[@]}"; do
    name=${entry%%|*}
    read -r -a args <<< "${entry#*|}"
    /usr/bin/time -f "%e" -o "$work/gen.time" target/release/kinodyn gen "${args[@]}" -o "$work/gen.rs"
    functions=$(grep '^    pub fn ' "$work/gen.rs" | grep -vc 'LeftOut' || true)
    looped=$(grep -c 'looped over the bodies' "$work/gen.rs" || true)
    printf '#![allow(dead_code, unused)]\ninclude!("%s");\n' "$work/gen.rs" > "$work/lib.rs"
    /usr/bin/time -f "%e %M" -o "$work/rustc.time" rustc --edition 2024 --crate-type lib \
        --crate-name timed -C opt-level=3 -C codegen-units=16 \
        --extern kinodyn="$kinodyn" -L dependency=target/release/deps \
        -o "$work/libtimed.rlib" "$work/lib.rs"
    read -r rs rkb < "$work/rustc.time"
    size=$(du -k "$work/gen.rs" | cut -f1)
    printf '| %s | %s (%s) | %s KB | %s s | %s s | %s MB |\n' "$name" "$functions" "$looped" \
        "$size" "$(cat "$work/gen.time")" "$rs" "$((rkb / 1024))" | tee -a "$out"
done
echo "written: $out"
