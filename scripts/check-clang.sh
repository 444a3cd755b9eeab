#!/usr/bin/env bash
# A second compiler (run by CI after the quick start): the DEM side (shared/, dem/, bench/, tests)
# built with clang 14 and -Werror, its test suite without the `slow` label, and the quick main job
# run by both builds, whose results must be the same bits (scripts/same_results.py). A clang build
# has found what g++ let pass: undefined behaviour (dangling references), and random draws whose
# order was the compiler's. Needs the g++ build of scripts/quickstart.sh (BUILD_DIR, default build).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
CLANG_BUILD_DIR=${CLANG_BUILD_DIR:-build-clang}
[ -x "$BUILD_DIR/dem/madem-dem" ] || { echo "check-clang: no g++ build in $BUILD_DIR — run scripts/quickstart.sh first" >&2; exit 1; }
scripts/install-deps.sh clang libomp-dev
CC=clang CXX=clang++ cmake -S . -B "$CLANG_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DMADEM_WERROR=ON -DMADEM_BUILD_FE_CONTACT=OFF
cmake --build "$CLANG_BUILD_DIR" -j "$(nproc)"
ctest --test-dir "$CLANG_BUILD_DIR" --output-on-failure -j "$(nproc)" -LE "slow|slurm"  # (Slurm: the g++ run has it)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for b in gcc:"$BUILD_DIR" clang:"$CLANG_BUILD_DIR"; do
  "${b#*:}"/dem/madem-dem indent pipelines/configs/silica_fe_w7_indent_quick.yaml -o "$work/${b%%:*}" --quiet
done
/usr/bin/python3 scripts/same_results.py "$work/gcc" "$work/clang"
echo "check-clang: clang build, tests and the quick main job's bits agree with g++'s"
