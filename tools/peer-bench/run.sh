#!/usr/bin/env bash
# Peer benchmark: kinodyn generated code vs Pinocchio C++ vs CasADi-generated C
# vs the k crate vs kinodyn's own generic reference, on the same URDFs
# (robots/panda.urdf, robots/ur5.urdf) and the same 64 random inputs; and on
# floating bases (issue #16: Solo12 and ANYmal+Kinova on a free flyer given as
# an option) kinodyn generated vs Pinocchio C++ vs the reference.
#
#   tools/peer-bench/run.sh
#
# Needs: Linux, python3 (with venv), g++ and gcc, cargo. Not run by CI.
# Everything it installs or builds goes to tools/peer-bench/work/ (git-ignored)
# and tools/peer-bench/rust/target/.
#
# Environment:
#   PEER_BENCH_ROUNDS=N       timing rounds (default 1); the table shows each
#                             number's best round and the spread over rounds
#   PEER_BENCH_MEASURE_MS=MS  measuring time per function and engine (default 1500)
#   PEER_BENCH_ONLY=f,g,...   time only these functions (e.g.
#                             regressor,base_regressor,adaptive_regressor);
#                             every cross-check still runs, the table shows their rows
#   PEER_BENCH_ROBOTS=a,b,... only these robots (panda, ur5, solo12,
#                             anymal_kinova; default all): their builds,
#                             cross-checks and timings only
#   PEER_BENCH_CASADI=0       skip the CasADi column (second venv, pin 2.6.20)
#   PEER_BENCH_CLI=0          skip the `kinodyn eval` cross-check
#   PEER_BENCH_WHEEL=0        skip the "Pinocchio (wheel .so)" build of each
#                             harness (saves two g++ builds of 5-8 min each)
#   PEER_BENCH_WORK=DIR       work folder (default tools/peer-bench/work)
#   PEER_BENCH_REV=TEXT       kinodyn version shown (default: git describe of the tree)
#   RUSTFLAGS                 default "-C target-cpu=native" (as -march=native for C/C++)
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
WORK=${PEER_BENCH_WORK:-$HERE/work}
ROUNDS=${PEER_BENCH_ROUNDS:-1}
MEASURE_MS=${PEER_BENCH_MEASURE_MS:-1500}
CASADI=${PEER_BENCH_CASADI:-1}
CLI=${PEER_BENCH_CLI:-1}
WHEEL=${PEER_BENCH_WHEEL:-1}
ONLY=${PEER_BENCH_ONLY:-}
export PEER_BENCH_ONLY=$ONLY   # read by the C/C++ harnesses
ALL_ROBOTS=(panda ur5 solo12 anymal_kinova)
# Fixed bases (pinocchio/bench.cpp, CasADi, k, the CLI) and floating bases
# (pinocchio/bench_base.cpp: free flyer given as an option, as --base floating).
declare -A FLOATING=([solo12]=1 [anymal_kinova]=1)
if [ -n "${PEER_BENCH_ROBOTS:-}" ]; then
    IFS=, read -r -a ROBOTS <<< "$PEER_BENCH_ROBOTS"
    for robot in "${ROBOTS[@]}"; do
        [[ " ${ALL_ROBOTS[*]} " == *" $robot "* ]] || { echo "error: unknown robot $robot (${ALL_ROBOTS[*]})" >&2; exit 2; }
    done
else
    ROBOTS=("${ALL_ROBOTS[@]}")
fi
export PEER_BENCH_ROBOTS=$(IFS=,; echo "${ROBOTS[*]}")   # read by the criterion binary
FIXED_ROBOTS=() BASE_ROBOTS=()
for robot in "${ROBOTS[@]}"; do
    if [ -n "${FLOATING[$robot]:-}" ]; then BASE_ROBOTS+=("$robot"); else FIXED_ROBOTS+=("$robot"); fi
done
# The criterion filter: ids are <robot>/<function>/<engine>.
ROBOT_RE="(${PEER_BENCH_ROBOTS//,/|})"
CRITERION_FILTER=("^$ROBOT_RE/")
if [ -n "$ONLY" ]; then
    CRITERION_FILTER=("^$ROBOT_RE/(${ONLY//,/|})/")
fi
PYTHON=${PYTHON:-python3}
export RUSTFLAGS=${RUSTFLAGS:--C target-cpu=native}
OUT=$WORK/out
BUILD=$WORK/build
MANIFEST=$HERE/rust/Cargo.toml
declare -A URDF=([panda]=$ROOT/robots/panda.urdf [ur5]=$ROOT/robots/ur5.urdf
    [solo12]=$ROOT/robots/extra/base/solo12.urdf [anymal_kinova]=$ROOT/robots/extra/base/anymal_kinova.urdf)

step() { printf '\n== %s\n' "$*" >&2; }
mkdir -p "$OUT" "$BUILD"
rm -rf "$OUT"/round-*

site_packages() { "$1/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])'; }

# ---------------------------------------------------------------- Pinocchio
step "Pinocchio 4.1: virtual environment $WORK/venv-pin"
if [ ! -x "$WORK/venv-pin/bin/python" ]; then
    "$PYTHON" -m venv "$WORK/venv-pin"
fi
"$WORK/venv-pin/bin/pip" install -q --disable-pip-version-check -r "$HERE/requirements-pin.txt"
PIN_PREFIX=$(site_packages "$WORK/venv-pin")/cmeel.prefix
PIN_VERSION=$("$WORK/venv-pin/bin/python" -c 'import importlib.metadata as m; print(m.version("pin"))')

# The wheel's libraries were built with 16-byte Eigen alignment; -march=native
# (AVX) would otherwise make Eigen assume 32 and crash in free().
# PINOCCHIO_URDFDOM_*: as in the wheel's pinocchioTargets.cmake.
PIN_FLAGS=(-std=c++17 -O3 -march=native -DNDEBUG
    -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1
    -DPINOCCHIO_WITH_URDFDOM -DPINOCCHIO_URDFDOM_HEADERS_MAJOR_VERSION=3
    -DPINOCCHIO_URDFDOM_HEADERS_MINOR_VERSION=0 -DPINOCCHIO_URDFDOM_HEADERS_PATCH_VERSION=0
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12
    -I"$PIN_PREFIX/include" -I"$PIN_PREFIX/include/eigen3" -I"$PIN_PREFIX/include/urdfdom_headers")
PIN_LINK=(-L"$PIN_PREFIX/lib" -lpinocchio_parsers -lpinocchio_default -Wl,-rpath,"$PIN_PREFIX/lib")
# Two builds of the same harness:
#   pinocchio      algorithms compiled here from the headers, -O3 -march=native (the table's column)
#   pinocchio-lib  PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION: calls the wheel's precompiled algorithms
build_pin() { # source name extra-flags...
    local src=$HERE/pinocchio/$1 bin=$BUILD/$2; shift 2
    if [ ! -x "$bin" ] || [ "$src" -nt "$bin" ] || [ "$HERE/requirements-pin.txt" -nt "$bin" ]; then
        step "g++: $bin (takes minutes: Pinocchio is header-heavy)"
        # (Eigen's AVX-512 paths print pages of -Wstringop-overread warnings: kept in a log)
        g++ "${PIN_FLAGS[@]}" "$@" "$src" -o "$bin" "${PIN_LINK[@]}" 2> "$bin.log" \
            || { tail -n 40 "$bin.log" >&2; exit 1; }
    fi
}
if [ ${#FIXED_ROBOTS[@]} -gt 0 ]; then
    build_pin bench.cpp pinocchio_bench
    if [ "$WHEEL" = 1 ]; then build_pin bench.cpp pinocchio_bench_lib -DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION; fi
fi
if [ ${#BASE_ROBOTS[@]} -gt 0 ]; then
    build_pin bench_base.cpp pinocchio_bench_base
    if [ "$WHEEL" = 1 ]; then build_pin bench_base.cpp pinocchio_bench_base_lib -DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION; fi
fi
# The harness of a robot: bench.cpp (fixed base) or bench_base.cpp (free flyer).
pin_bin() { # robot [suffix]
    if [ -n "${FLOATING[$1]:-}" ]; then echo "$BUILD/pinocchio_bench_base${2:-}"; else echo "$BUILD/pinocchio_bench${2:-}"; fi
}

# ---------------------------------------------------------------- kinodyn and k
step "Rust: kinodyn generated, reference and k 0.32 (RUSTFLAGS=$RUSTFLAGS)"
cargo build -q --release --manifest-path "$MANIFEST" --bins --benches
"$HERE/rust/target/release/kinodyn-peer-bench" export "$OUT"
for robot in "${ROBOTS[@]}"; do
    gen=$(ls -t "$HERE"/rust/target/release/build/kinodyn-peer-bench-*/out/"$robot".rs | head -1)
    "$PYTHON" "$HERE/counts.py" "$gen" -o "$OUT/counts_$robot.json"
done

# ---------------------------------------------------------------- CasADi
if [ "$CASADI" = 1 ] && [ ${#FIXED_ROBOTS[@]} -gt 0 ]; then
    step "CasADi: virtual environment $WORK/venv-casadi (cmeel-casadi-kin-dyn, pin 2.6.20)"
    if [ ! -x "$WORK/venv-casadi/bin/python" ]; then
        "$PYTHON" -m venv "$WORK/venv-casadi"
    fi
    "$WORK/venv-casadi/bin/pip" install -q --disable-pip-version-check -r "$HERE/requirements-casadi.txt"
    CAS_PREFIX=$(site_packages "$WORK/venv-casadi")/cmeel.prefix
    CAS_VERSION=$(LD_LIBRARY_PATH="$CAS_PREFIX/lib" "$WORK/venv-casadi/bin/python" -c 'import casadi; print(casadi.__version__)')
    for robot in "${FIXED_ROBOTS[@]}"; do
        dir=$BUILD/casadi/$robot
        # The wheel's Python module finds libcasadi.so.3.7 only on LD_LIBRARY_PATH.
        LD_LIBRARY_PATH="$CAS_PREFIX/lib" "$WORK/venv-casadi/bin/python" "$HERE/casadi/generate.py" \
            --urdf "${URDF[$robot]}" --inputs "$OUT/inputs_$robot.txt" -o "$dir"
        gcc -O3 -march=native -I"$dir" "$HERE/casadi/bench.c" "$dir/casadi_gen.c" -lm -o "$dir/casadi_bench"
        cp "$dir/casadi_stats.json" "$OUT/casadi_stats_$robot.json"
    done
fi

# ---------------------------------------------------------------- cross-checks
step "Cross-checks against kinodyn generated (|a-b|/max(1,|b|) <= 1e-9 per scalar)"
check_failed=0
check() { "$PYTHON" "$HERE/compare.py" "$OUT/kinodyn_$2.json" "$1" --label "$3" "${@:4}" || check_failed=1; }
for robot in "${ROBOTS[@]}"; do
    # Fixed bases: the regressor Y is required; floating: the centroidal map A_g.
    if [ -n "${FLOATING[$robot]:-}" ]; then required=(--require Ag --require nle); else required=(--require Y); fi
    "$(pin_bin "$robot")" "${URDF[$robot]}" "$OUT/inputs_$robot.txt" "$OUT/pinocchio_${robot}_results.json" -
    check "$OUT/pinocchio_${robot}_results.json" "$robot" "$robot: Pinocchio $PIN_VERSION" "${required[@]}"
    if [ "$WHEEL" = 1 ]; then
        "$(pin_bin "$robot" _lib)" "${URDF[$robot]}" "$OUT/inputs_$robot.txt" "$OUT/pinocchio-lib_${robot}_results.json" -
        check "$OUT/pinocchio-lib_${robot}_results.json" "$robot" "$robot: Pinocchio $PIN_VERSION (wheel .so)" "${required[@]}"
    fi
    if [ "$CASADI" = 1 ] && [ -z "${FLOATING[$robot]:-}" ]; then
        "$BUILD/casadi/$robot/casadi_bench" "$OUT/inputs_$robot.txt" "$OUT/casadi_${robot}_results.json" -
        check "$OUT/casadi_${robot}_results.json" "$robot" "$robot: CasADi $CAS_VERSION C"
    fi
done
if [ "$CLI" = 1 ] && [ ${#FIXED_ROBOTS[@]} -gt 0 ]; then
    # Own target folder and default flags: leaves the workspace's target/ alone.
    if CARGO_TARGET_DIR=$WORK/cli-target RUSTFLAGS= cargo build -q --release \
        --manifest-path "$ROOT/Cargo.toml" -p kinodyn-cli 2>/dev/null; then
        declare -A EE=([panda]=panda_hand_tcp [ur5]=tool0)
        for robot in "${FIXED_ROBOTS[@]}"; do
            for engine in generated reference; do
                if "$WORK/cli-target/release/kinodyn" eval "${URDF[$robot]}" --ee "${EE[$robot]}" \
                    --input "$OUT/inputs_$robot.json" --engine "$engine" > "$OUT/cli_${engine}_$robot.json"; then
                    check "$OUT/cli_${engine}_$robot.json" "$robot" "$robot: kinodyn eval --engine $engine"
                else
                    echo "$robot: kinodyn eval --engine $engine failed (CLI cross-check skipped)"
                fi
            done
        done
    else
        echo "kinodyn CLI does not build here: its cross-check is skipped"
    fi
fi
if [ "$check_failed" != 0 ]; then
    echo "error: a peer disagrees with kinodyn beyond 1e-9 (see above); no timings taken" >&2
    exit 1
fi

# ---------------------------------------------------------------- timings
loads=()
for round in $(seq 1 "$ROUNDS"); do
    dir=$OUT/round-$round
    mkdir -p "$dir"
    loads+=("$(cut -d' ' -f1 /proc/loadavg)")
    step "Round $round/$ROUNDS (load average ${loads[-1]})"
    for robot in "${ROBOTS[@]}"; do
        echo "$robot: Pinocchio" >&2
        "$(pin_bin "$robot")" "${URDF[$robot]}" "$OUT/inputs_$robot.txt" \
            "$OUT/pinocchio_${robot}_results.json" "$dir/pinocchio_${robot}_timings.json" "$MEASURE_MS"
        if [ "$WHEEL" = 1 ]; then
            echo "$robot: Pinocchio (wheel .so)" >&2
            "$(pin_bin "$robot" _lib)" "${URDF[$robot]}" "$OUT/inputs_$robot.txt" \
                "$OUT/pinocchio-lib_${robot}_results.json" "$dir/pinocchio-lib_${robot}_timings.json" "$MEASURE_MS"
        fi
        if [ "$CASADI" = 1 ] && [ -z "${FLOATING[$robot]:-}" ]; then
            echo "$robot: CasADi" >&2
            "$BUILD/casadi/$robot/casadi_bench" "$OUT/inputs_$robot.txt" \
                "$OUT/casadi_${robot}_results.json" "$dir/casadi_${robot}_timings.json" "$MEASURE_MS"
        fi
    done
    echo "Rust: kinodyn generated, reference, k (criterion)" >&2
    rm -rf "$HERE/rust/target/criterion"
    PEER_BENCH_MEASURE_MS=$MEASURE_MS cargo bench -q --manifest-path "$MANIFEST" --bench peers -- --noplot \
        "${CRITERION_FILTER[@]}" >&2
    cp -r "$HERE/rust/target/criterion" "$dir/criterion"
done
loads+=("$(cut -d' ' -f1 /proc/loadavg)")

# ---------------------------------------------------------------- table
# PEER_BENCH_REV names the kinodyn version when the tree is not a git checkout.
REV=${PEER_BENCH_REV:-$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$ROOT" diff --quiet HEAD -- . 2>/dev/null || echo '+changes')}
K_VERSION=$(grep -A1 '^name = "k"$' "$HERE/rust/Cargo.lock" | sed -n 's/^version = "\(.*\)"/\1/p')
"$PYTHON" - "$OUT/env.json" <<EOF
import json, sys
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
flags = next((l.split(":", 1)[1].split() for l in open("/proc/cpuinfo") if l.startswith("flags")), [])
isa = [f for f in ["avx2", "fma", "avx512f"] if f in flags]
if isa:
    cpu += ", " + "/".join(isa)
env = {
    "cpu": cpu,
    "cores": "$(nproc)",
    "date": "$(date -u '+%Y-%m-%d %H:%M UTC')",
    "load": "${loads[*]}",
    "only": "$ONLY",
    "robots": "$PEER_BENCH_ROBOTS",
    "rustc": "$(rustc -V)",
    "rustflags": "$RUSTFLAGS",
    "gxx": "$(g++ --version | head -1)",
    "gcc": "$(gcc --version | head -1)",
    "versions": "kinodyn $REV, "
                "pin $PIN_VERSION, casadi ${CAS_VERSION:-(skipped)} via cmeel-casadi-kin-dyn 1.6.14 (pin 2.6.20), k $K_VERSION",
}
json.dump(env, open(sys.argv[1], "w"), indent=1)
EOF
step "Table (also in $OUT/table.md)"
"$PYTHON" "$HERE/table.py" "$OUT" --markdown "$OUT/table.md"
