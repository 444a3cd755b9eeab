#!/usr/bin/env bash
# The smoke campaign end to end (tables checked, packings, indents, figures, report) into
# WORKDIR with the programs of BUILD_DIR; passes when the report is complete.
# usage: run_smoke.sh BUILD_DIR WORKDIR
set -euo pipefail
build=$1 work=$2
repo=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work" && mkdir -p "$work"
start=$(date +%s)
snakemake -s "$repo/pipelines/Snakefile" --configfile "$repo/pipelines/campaigns/smoke.yaml" \
  --config out_dir="$work/results" bin_dir="$build" --directory "$work" -j 2 --quiet > "$work/snakemake.log" 2>&1 ||
  { tail -40 "$work/snakemake.log"; echo "FAIL: snakemake"; exit 1; }
report="$work/results/report.md"
cat "$report"
for f in fig1b fig2a fig2b fig3 fig4 fig5 packing_fraction sensitivity; do
  [ -s "$work/results/figures/$f.png" ] || { echo "FAIL: figure $f missing"; exit 1; }
done
grep -q "Fig. 1b: maximum depth at" "$report" && grep -q "Fig. 3: sliding friction dissipates most" "$report" && grep -q "## Spread over the Fig. 2a spots" "$report" && grep -q "## Sensitivity to the contact-law" "$report" ||
  { echo "FAIL: report incomplete"; exit 1; }
# a second invocation has nothing to do: only what changed reruns
snakemake -s "$repo/pipelines/Snakefile" --configfile "$repo/pipelines/campaigns/smoke.yaml" \
  --config out_dir="$work/results" bin_dir="$build" --directory "$work" -j 2 -n > "$work/rerun.log" 2>&1
grep -q "Nothing to be done" "$work/rerun.log" || { cat "$work/rerun.log" | tail -20; echo "FAIL: a rerun would redo steps"; exit 1; }
echo "smoke campaign: report and 8 figures in $(( $(date +%s) - start )) s; a rerun has nothing to do"
