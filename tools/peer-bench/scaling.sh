#!/usr/bin/env bash
# The scaling table (issue #13): kinodyn generated code vs kinodyn's reference
# vs Pinocchio 4.1 C++ on synthetic robots of 2 to 200 DoF, for `fk_jacobian`,
# τ (`inverse_dynamics`), H (`mass_matrix`) and forward dynamics.
#
#   tools/peer-bench/scaling.sh
#   SCALING_REV=HEAD tools/peer-bench/scaling.sh   # a commit, not the working tree
#
# What it does:
#  1. builds the crate tools/peer-bench/scaling (its own workspace): build.rs
#     writes the robots of scaling/robots.rs with kinodyn::synthetic::random_urdf
#     (fixed seeds; serial chains of 2, 4, 8, 16, 32, 64, 128, 200 revolute
#     joints and trees of 32, 64, 128, random non-aligned axes and rpy
#     origins, no mimic, prismatic, continuous or massless joints) and
#     generates each with kinodyn_codegen::Builder (the four functions,
#     emission SCALING_EMISSION, default auto);
#  2. `kinodyn-scaling export`: the URDFs the code was generated from, the
#     64 inputs, kinodyn generated's results, checked against kinodyn's
#     reference first (1e-9), into $SCALING_WORK/out;
#  3. compiles pinocchio/scaling.cpp against the Pinocchio 4.1 wheel of
#     $SCALING_VENV_PIN (created from requirements-pin.txt if missing) and
#     checks Pinocchio's pose, J, H, τ and ABA against kinodyn generated on
#     every sample (compare.py, |a-b|/max(1,|b|) <= 1e-9), and the looped
#     variant's τ, H and ABA (each robot is also generated with those three
#     `Emission::Looped`, the table's "looped" column): a disagreement stops
#     the run before any timing;
#  4. SCALING_ROUNDS rounds; in each, per robot, the Rust process (generated,
#     looped variant where the generated function is unrolled, reference,
#     function by function) and then the Pinocchio process;
#  5. prints the table (scaling_table.py: best round's median per number, the
#     range of the per-round ratios) and keeps it in $SCALING_WORK/out/table.md.
#
# Needs: Linux, cargo, g++, python3 (with venv), git (for the version shown
# and SCALING_REV). Not run by CI. Everything it builds goes to
# $SCALING_WORK (default tools/peer-bench/work/scaling, git-ignored) and the
# crate's target folder (tools/peer-bench/scaling/target, or
# $SCALING_WORK/target with SCALING_REV).
# Time on 2 cores (measured, load 2.4-2.7 from other builds): ~4 min for
# the Pinocchio harness (once), ~3.5 min for the Rust crate from scratch (22
# generated files, 20 MB of source; rustc takes 15 s and 0.8 GB for the
# largest, chain32), then ~4 min per round at SCALING_MEASURE_MS=1000: the
# default 3 rounds took 825 s in all with the crate already built once.
#
# Environment:
#   SCALING_ROUNDS=N        timing rounds (default 3)
#   SCALING_MEASURE_MS=MS   measuring time per function and engine (default 1000)
#   SCALING_ROBOTS=a,b,...  only these robots of scaling/robots.rs (default all;
#                           also what the crate generates and compiles)
#   SCALING_EMISSION=E      auto (default), looped or unrolled: Builder::emission
#   SCALING_REV=REV         measure commit REV (`git archive` into
#                           $SCALING_WORK/src, with this tree's scaling files
#                           copied in) instead of the working tree
#   SCALING_WORK=DIR        work folder (default tools/peer-bench/work/scaling)
#   SCALING_VENV_PIN=DIR    Pinocchio 4.1 venv (default tools/peer-bench/work/venv-pin,
#                           the one run.sh makes)
#   RUSTFLAGS               default "-C target-cpu=native" (as -march=native for C++)
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
WORK=${SCALING_WORK:-$HERE/work/scaling}
VENV=${SCALING_VENV_PIN:-$HERE/work/venv-pin}
ROUNDS=${SCALING_ROUNDS:-3}
MEASURE_MS=${SCALING_MEASURE_MS:-1000}
export SCALING_EMISSION=${SCALING_EMISSION:-auto}
export RUSTFLAGS=${RUSTFLAGS:--C target-cpu=native}
PYTHON=${PYTHON:-python3}
OUT=$WORK/out
BUILD=$WORK/build
started=$(date +%s)

step() { printf '\n== %s\n' "$*" >&2; }
die() { echo "error: $*" >&2; exit 1; }
[[ "$ROUNDS" =~ ^[1-9][0-9]*$ ]] || die "SCALING_ROUNDS=$ROUNDS: a positive integer"
[[ "$MEASURE_MS" =~ ^[1-9][0-9]*$ ]] || die "SCALING_MEASURE_MS=$MEASURE_MS: a positive integer"
case "$SCALING_EMISSION" in auto|looped|unrolled) ;; *) die "SCALING_EMISSION=$SCALING_EMISSION: auto, looped or unrolled" ;; esac
mkdir -p "$OUT" "$BUILD"
rm -rf "$OUT"/round-* "$OUT"/*.json "$OUT"/*.txt "$OUT"/*.urdf "$OUT"/table.md

# ---------------------------------------------------------------- sources
CRATE=$HERE/scaling
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$CRATE/target}
if [ -n "${SCALING_REV:-}" ]; then
    REV=$(git -C "$ROOT" rev-parse --short "$SCALING_REV") || die "SCALING_REV=$SCALING_REV is not a commit"
    step "Sources: kinodyn $REV (git archive into $WORK/src) with this tree's tools/peer-bench/scaling"
    rm -rf "$WORK/src"
    mkdir -p "$WORK/src"
    git -C "$ROOT" archive "$REV" | tar -x -C "$WORK/src"
    rm -rf "$WORK/src/tools/peer-bench/scaling"
    mkdir -p "$WORK/src/tools/peer-bench/scaling"
    (cd "$CRATE" && cp -rp Cargo.toml Cargo.lock build.rs robots.rs src "$WORK/src/tools/peer-bench/scaling/")
    CRATE=$WORK/src/tools/peer-bench/scaling
    CARGO_TARGET_DIR=$WORK/target
else
    REV=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')
    # Uncommitted changes to what the generated code and the reference come from.
    if [ -n "$(git -C "$ROOT" status --porcelain -- model codegen runtime macros 2>/dev/null)" ]; then
        REV="$REV+uncommitted changes in model/codegen/runtime/macros"
    fi
fi

# ---------------------------------------------------------------- Pinocchio
step "Pinocchio 4.1: $VENV"
if [ ! -x "$VENV/bin/python" ]; then
    "$PYTHON" -m venv "$VENV"
    "$VENV/bin/pip" install -q --disable-pip-version-check -r "$HERE/requirements-pin.txt"
fi
PIN_PREFIX=$("$VENV/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix
PIN_VERSION=$("$VENV/bin/python" -c 'import importlib.metadata as m; print(m.version("pin"))')
[ -d "$PIN_PREFIX/include/pinocchio" ] || die "no Pinocchio headers in $PIN_PREFIX/include (requirements-pin.txt brings them)"
# As run.sh: the wheel's libraries use 16-byte Eigen alignment (-march=native
# alone would make Eigen assume 32 and crash in free()).
PIN_FLAGS=(-std=c++17 -O3 -march=native -DNDEBUG
    -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1
    -DPINOCCHIO_WITH_URDFDOM -DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3
    -DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0 -DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12
    -I"$PIN_PREFIX/include" -I"$PIN_PREFIX/include/eigen3" -I"$PIN_PREFIX/include/urdfdom_headers")
PIN_LINK=(-L"$PIN_PREFIX/lib" -lpinocchio_parsers -lpinocchio_default -Wl,-rpath,"$PIN_PREFIX/lib")
PIN=$BUILD/pinocchio_scaling
if [ ! -x "$PIN" ] || [ "$HERE/pinocchio/scaling.cpp" -nt "$PIN" ] || [ "$HERE/requirements-pin.txt" -nt "$PIN" ]; then
    step "g++: $PIN (~4 min: Pinocchio is header-heavy; warnings in $PIN.log)"
    g++ "${PIN_FLAGS[@]}" "$HERE/pinocchio/scaling.cpp" -o "$PIN" "${PIN_LINK[@]}" 2> "$PIN.log" \
        || { tail -n 40 "$PIN.log" >&2; exit 1; }
fi

# ---------------------------------------------------------------- kinodyn
step "Rust: generate and compile the synthetic robots (RUSTFLAGS=$RUSTFLAGS, emission $SCALING_EMISSION)"
t0=$(date +%s)
cargo build -q --release --manifest-path "$CRATE/Cargo.toml"
build_s=$(( $(date +%s) - t0 ))
echo "cargo build: ${build_s} s (0 when nothing changed)" >&2
BIN=$CARGO_TARGET_DIR/release/kinodyn-scaling
"$BIN" export "$OUT"
ROBOTS=$("$PYTHON" -c 'import json,sys; print(",".join(r["name"] for r in json.load(open(sys.argv[1]))))' "$OUT/robots.json")
IFS=, read -r -a ROBOT_LIST <<< "$ROBOTS"
[ ${#ROBOT_LIST[@]} -gt 0 ] || die "no robot exported"
GEN_DIR=$(dirname "$(ls -t "$CARGO_TARGET_DIR"/release/build/kinodyn-scaling-*/out/scaling_robots.rs | head -1)")
du -b "$GEN_DIR"/*.rs | grep -v scaling_robots > "$OUT/generated_sizes.txt"

# ---------------------------------------------------------------- cross-checks
step "Cross-check: Pinocchio $PIN_VERSION vs kinodyn generated (|a-b|/max(1,|b|) <= 1e-9 per scalar)"
failed=0
for robot in "${ROBOT_LIST[@]}"; do
    "$PIN" "$OUT/$robot.urdf" "$OUT/inputs_$robot.txt" "$OUT/pinocchio_${robot}_results.json" - \
        2> "$OUT/pinocchio_${robot}_check.log" || { cat "$OUT/pinocchio_${robot}_check.log" >&2; failed=1; continue; }
    : > "$OUT/check_$robot.txt"
    # kinodyn generated (the table's form), then the looped variant (τ, H,
    # forward dynamics looped; its file carries the main build's pose and J).
    for variant in "" looped_; do
        line=$("$PYTHON" "$HERE/compare.py" "$OUT/kinodyn_$variant$robot.json" "$OUT/pinocchio_${robot}_results.json" \
            --label "$robot${variant:+ (looped variant)}: Pinocchio $PIN_VERSION" --require H) || failed=1
        echo "$line"
        echo "$line" >> "$OUT/check_$robot.txt"
        # Every quantity must have been compared (compare.py skips one missing in both files).
        for q in ee_pos ee_rot jacobian H tau fd_qdd; do
            [[ "$line" == *" $q "* ]] || { echo "error: $robot: $q was not compared" >&2; failed=1; }
        done
    done
    cat "$OUT/pinocchio_${robot}_check.log" >> "$OUT/check_$robot.txt"
done
[ "$failed" = 0 ] || die "Pinocchio disagrees with kinodyn generated (see above): no timings taken"

# ---------------------------------------------------------------- timings
loads=()
for round in $(seq 1 "$ROUNDS"); do
    dir=$OUT/round-$round
    mkdir -p "$dir"
    loads+=("$(cut -d' ' -f1 /proc/loadavg)")
    step "Round $round/$ROUNDS (load average ${loads[-1]})"
    for robot in "${ROBOT_LIST[@]}"; do
        echo "$robot: kinodyn generated and reference" >&2
        "$BIN" time "$dir" "$MEASURE_MS" "$robot"
        echo "$robot: Pinocchio" >&2
        "$PIN" "$OUT/$robot.urdf" "$OUT/inputs_$robot.txt" "$OUT/pinocchio_${robot}_results.json" \
            "$dir/pinocchio_${robot}_timings.json" "$MEASURE_MS"
    done
done
loads+=("$(cut -d' ' -f1 /proc/loadavg)")

# ---------------------------------------------------------------- table
"$PYTHON" - "$OUT/env.json" <<EOF
import json, subprocess, sys
cpu = next((l.split(":", 1)[1].strip() for l in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines()
            if l.startswith("Model name")), "?")
flags = next((l.split(":", 1)[1].split() for l in open("/proc/cpuinfo") if l.startswith("flags")), [])
isa = [f for f in ["avx2", "fma", "avx512f"] if f in flags]
env = {
    "cpu": cpu + (", " + "/".join(isa) if isa else ""),
    "cores": "$(nproc)",
    "date": "$(date -u '+%Y-%m-%d %H:%M UTC')",
    "loads": "${loads[*]}",
    "rounds": "$ROUNDS",
    "measure_ms": "$MEASURE_MS",
    "rustc": "$(rustc -V)",
    "rustflags": "$RUSTFLAGS",
    "gxx": "$(g++ --version | head -1)",
    "gxx_flags": "-O3 -march=native -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1",
    "kinodyn": "$REV",
    "pin": "$PIN_VERSION",
    "emission": "$SCALING_EMISSION",
    "cargo_build_s": $build_s,
    "elapsed_s": $(( $(date +%s) - started )),
}
json.dump(env, open(sys.argv[1], "w"), indent=1)
EOF
step "Table (also in $OUT/table.md)"
"$PYTHON" "$HERE/scaling_table.py" "$OUT" --markdown "$OUT/table.md"
