#!/usr/bin/env bash
# Quick start, step 1: install dependencies, configure, build (Release), run the main job.
# Main job (for now): build the analytic Maugis–Dugdale contact table of the paper's silica
# system at w = 7 w0 from tables/silica_md_w7.yaml and summarise it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DMADEM_WERROR=ON
cmake --build "$BUILD_DIR" -j "$(nproc)"
mkdir -p out/tables
"$BUILD_DIR"/shared/madem-table write tables/silica_md_w7.yaml -o out/tables/silica_md_w7.h5
"$BUILD_DIR"/shared/madem-table summary out/tables/silica_md_w7.h5 | tee out/tables/silica_md_w7.summary.txt
cat <<MSG

Main job done.
  table:    out/tables/silica_md_w7.h5   (HDF5, layout in tables/FORMAT.md; h5dump -A shows provenance)
  summary:  out/tables/silica_md_w7.summary.txt
  programs: $BUILD_DIR/shared/madem-table (write|check|summary --help)
Run the test suite with: scripts/run-tests.sh
MSG
