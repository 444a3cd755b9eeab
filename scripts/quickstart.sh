#!/usr/bin/env bash
# Quick start, step 1: install dependencies, configure, build (Release), run the main job.
# Main job: one nanoindentation (diamond tip R = 8 nm, 1 m/s, to 800 nN, then withdrawn) of the
# shipped default packing (4000 silica particles, μs = 0.3, w = 7 w0) with the FE (Sauer–Li,
# fe_contact) contact table, with its load curve, energy budget, bond events, snapshots and plots.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DMADEM_WERROR=ON
cmake --build "$BUILD_DIR" -j "$(nproc)"
OUT=out/indent_default
# --overwrite: the quick start owns this folder; a second quick start replaces its results
"$BUILD_DIR"/dem/madem-dem indent pipelines/configs/silica_fe_w7_indent_quick.yaml -o "$OUT" --overwrite
/usr/bin/python3 pipelines/scripts/plot_indent.py "$OUT"
cat "$OUT/summary.txt"
cat <<MSG

Main job done. Results in $OUT/:
  load_curve.csv, load_curve.png   load–depth curve (depth from first contact, load on the indenter)
  energy.csv, energy.png           energy budget over time (aJ; stored, dissipated by channel, work)
  bond_events.csv                  bond formation/breakage, f_n sign switches, stick/slip switches (with depth)
  snapshots/*.dump, *.vtk          particles at maximum load and after withdrawal: OVITO (LAMMPS dump:
                                   u_z, von Mises strain, coordination) and ParaView (VTK, contact network)
  indent.h5                        all curves in HDF5 with units and provenance
  summary.txt                      maximum and residual depth, energy totals, provenance
Inputs: pipelines/configs/silica_fe_w7_indent_quick.yaml (1 m/s), tables/default_packing_silica_w7_mu0.3.h5,
        tables/silica_fe_w7.h5 (FE table made by fe_contact from tables/silica_fe_w7.yaml).
Run the test suite with: scripts/run-tests.sh
MSG
