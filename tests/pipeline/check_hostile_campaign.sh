#!/usr/bin/env bash
# The campaign workflow runs what a config says and nothing else: an out_dir with a space and a
# shell command substitution in it is a folder name (dry run, and one real rule: a table's
# validation), an invalid campaign is refused with every problem at once before any work, and a
# run without --configfile says which file to pass.
# usage: check_hostile_campaign.sh BUILD_DIR WORKDIR
set -uo pipefail
build=$1 work=$2
repo=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work" && mkdir -p "$work"
cd "$work"
S=(snakemake -s "$repo/pipelines/Snakefile" --directory "$work" -j 1)
hostile="$work/out dir \$(touch $work/PWNED) \`touch $work/PWNED2\`"
fail() { echo "FAIL: $*"; exit 1; }

"${S[@]}" --configfile "$repo/pipelines/campaigns/smoke.yaml" --config out_dir="$hostile" bin_dir="$build" -n \
  > dry.log 2>&1 || { tail -20 dry.log; fail "dry run"; }
target="$hostile/tables/w7.validated"
"${S[@]}" "$target" --configfile "$repo/pipelines/campaigns/smoke.yaml" --config out_dir="$hostile" bin_dir="$build" \
  > real.log 2>&1 || { tail -20 real.log; fail "the validate_table rule"; }
[ -s "$target" ] || fail "the rule's output is not in the literal folder"
grep -q "valid" "$target" || fail "the validation log is not the output"
[ -e "$work/PWNED" ] || [ -e "$work/PWNED2" ] && fail "a command in out_dir was run"

"${S[@]}" --configfile "$repo/pipelines/campaigns/smoke.yaml" --config out_dir="../escape" threads_per_run=0 -n \
  > invalid.log 2>&1 && fail "an invalid campaign was accepted"
grep -q "invalid campaign" invalid.log && grep -q "out_dir: a path without '..'" invalid.log &&
  grep -q "threads_per_run: 1 to 256" invalid.log || { cat invalid.log | tail -10; fail "not every problem was named"; }
[ -e "$work/escape" ] || [ -e "$(dirname "$work")/escape" ] && fail "an invalid campaign created its out_dir"

"${S[@]}" -n > noconfig.log 2>&1 && fail "ran without a campaign"
grep -q "pass --configfile" noconfig.log || { tail -5 noconfig.log; fail "no hint to pass --configfile"; }
echo "hostile campaign values are data, invalid campaigns are refused at once"
