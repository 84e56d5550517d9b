#!/usr/bin/env bash
# Batch throughput, one run: the Panda over 4096 configurations through
# kinodyn's batch helpers (generated-example/benches/batch.rs: the scalar
# generated loop, `kinodyn::batch::run` over 4 and 8 lanes, `par_run` on rayon
# pools of one and two threads) and through Pinocchio's own parallel path
# (`ModelPool` with `rneaInParallel`/`abaInParallel`, OpenMP, the pin wheel:
# pinocchio/parallel.py), then the table with ratios (batch_table.py).
#
#   tools/peer-bench/batch.sh          # ~3 min a round once built; 3 rounds
#
# Environment: BATCH_BENCH_ROUNDS (3), PEER_BENCH_WORK (tools/peer-bench/work),
# PIN_PYTHON (a Python with pin 4.1 and numpy; default: run.sh's venv-pin,
# created when missing),
# RUSTFLAGS (default "-C target-cpu=native"), CARGO_TARGET_DIR (default
# <workspace>/target/native, so the workspace's target/ keeps its flags).
# Not run by CI.
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
WORK=${PEER_BENCH_WORK:-$HERE/work}
ROUNDS=${BATCH_BENCH_ROUNDS:-3}
PYTHON=${PYTHON:-python3}
OUT=$WORK/batch
export RUSTFLAGS=${RUSTFLAGS:--C target-cpu=native}
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$ROOT/target/native}

step() { printf '\n== %s\n' "$*" >&2; }
rm -rf "$OUT"
mkdir -p "$OUT"

if [ -z "${PIN_PYTHON:-}" ]; then
    step "Pinocchio 4.1: virtual environment $WORK/venv-pin"
    if [ ! -x "$WORK/venv-pin/bin/python" ]; then
        "$PYTHON" -m venv "$WORK/venv-pin"
    fi
    "$WORK/venv-pin/bin/pip" install -q --disable-pip-version-check -r "$HERE/requirements-pin.txt"
    PIN_PYTHON=$WORK/venv-pin/bin/python
fi

step "kinodyn: bench batch (RUSTFLAGS=$RUSTFLAGS, CARGO_TARGET_DIR=$CARGO_TARGET_DIR)"
cargo bench -q --manifest-path "$ROOT/Cargo.toml" -p generated-example --bench batch --no-run

loads=()
for round in $(seq 1 "$ROUNDS"); do
    dir=$OUT/round-$round
    mkdir -p "$dir"
    loads+=("$(cut -d' ' -f1 /proc/loadavg)")
    step "Round $round/$ROUNDS (load average ${loads[-1]})"
    rm -rf "$CARGO_TARGET_DIR"/criterion/panda_batch_*
    cargo bench -q --manifest-path "$ROOT/Cargo.toml" -p generated-example --bench batch -- --noplot >&2
    mkdir -p "$dir/criterion"
    cp -r "$CARGO_TARGET_DIR"/criterion/panda_batch_* "$dir/criterion/"
    "$PIN_PYTHON" "$HERE/pinocchio/parallel.py" "$ROOT/robots/panda.urdf" "$dir/pinocchio.json" >&2
done
loads+=("$(cut -d' ' -f1 /proc/loadavg)")

REV=$(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null || echo '?')$(git -C "$ROOT" diff --quiet HEAD -- . 2>/dev/null || echo '+changes')
"$PYTHON" - "$OUT/env.json" <<PY
import json, sys
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
flags = next((l.split(":", 1)[1].split() for l in open("/proc/cpuinfo") if l.startswith("flags")), [])
isa = [f for f in ["avx2", "fma", "avx512f"] if f in flags]
if isa:
    cpu += ", " + "/".join(isa)
json.dump({
    "cpu": cpu,
    "cores": "$(nproc)",
    "date": "$(date -u '+%Y-%m-%d %H:%M UTC')",
    "load": "${loads[*]}",
    "rustc": "$(rustc -V)",
    "rustflags": "$RUSTFLAGS",
    "kinodyn": "$REV",
}, open(sys.argv[1], "w"), indent=1)
PY
step "Table (also in $OUT/table.md)"
"$PYTHON" "$HERE/batch_table.py" "$OUT" --markdown "$OUT/table.md"
