#!/usr/bin/env bash
# Runs the cargo-fuzz targets on the stable toolchain (RUSTC_BOOTSTRAP=1
# unlocks the sanitizer flags cargo-fuzz passes), seeded from the URDF corpus.
#
#   tools/fuzz.sh parse 600      # target, seconds (default 300)
#   tools/fuzz.sh generate 600
#   tools/fuzz.sh names 600      # names and paths -> generated file audit
#
# Needs `cargo install cargo-fuzz` and a C++ compiler (libFuzzer is built
# from source by libfuzzer-sys). Findings land in fuzz/artifacts/TARGET/;
# reproduce one with `RUSTC_BOOTSTRAP=1 cargo fuzz run TARGET FILE`.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: tools/fuzz.sh TARGET [SECONDS] [extra libFuzzer flags]}
seconds=${2:-300}
shift $(( $# < 2 ? $# : 2 ))
corpus=fuzz/corpus/$target
mkdir -p "$corpus"
# Seeds: every URDF the repository ships (bad and good corpus, bundled and
# fixture robots, synthetic trees). libFuzzer dedups them by coverage.
for f in tests/corpus/bad/*.urdf tests/corpus/good/*.urdf robots/*.urdf \
    robots/extra/*.urdf tests/fixtures/synthetic/*.urdf; do
    [ -s "$f" ] || continue
    cp -n "$f" "$corpus/seed-$(basename "$f")" 2>/dev/null || true
done
if [ "$target" = names ]; then
    # Seeds: names separated by NUL (robot, three links, two joints, path).
    printf 'x\npub fn injected() {}\n//\0base\0upper\0tip\0shoulder\0elbow\0a.urdf' > "$corpus/seed-newline"
    printf 'arm\0b */ x /*\0u \342\200\256x\0t"#\0s\\\0e\342\200\250\0p\r\n' > "$corpus/seed-mixed"
fi
cd fuzz
# Debug assertions and overflow checks come from fuzz/Cargo.toml's profile.
RUSTC_BOOTSTRAP=1 exec cargo fuzz run --release "$target" \
    "corpus/$target" -- -dict=urdf.dict -max_total_time="$seconds" \
    -max_len=262144 -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 "$@"
