#!/usr/bin/env bash
# Quick start, step 2: the test suite (everything but the `slow` label; pass `--all` to include it,
# or any ctest arguments, e.g. `-L unit` for the fast subset).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
if [ ! -d "$BUILD_DIR" ]; then
  echo "run-tests: no build in $BUILD_DIR — run scripts/quickstart.sh first" >&2
  exit 1
fi
cmake --build "$BUILD_DIR" -j "$(nproc)"
if [ "${1:-}" = "--all" ]; then
  shift
  exec ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
fi
exec ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -LE slow "$@"
