#!/bin/bash
# fe_contact's outputs under faults: a failed path CSV (first radius) and a failed table write
# (after every radius) each end with exit 1 and "No space left on device", no table, no
# temporary; an existing table is refused without --overwrite before any radius is computed,
# and a finished --paths directory carries the manifest of its path files.
# usage: check_fe_faults.sh FE_CONTACT SPEC WORKDIR
set -u
fe=$1 spec=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
check_clean() {  # NAME RC: exit 1 with ENOSPC, no table, no temporary
  [ "$2" -eq 1 ] || { cat "$work/$1.log"; fail "$1: exit $2, not 1"; }
  grep -q "No space left on device" "$work/$1.log" || { cat "$work/$1.log"; fail "$1: no ENOSPC reason"; }
  [ -e "$work/$1.h5" ] && fail "$1: a table was written"
  if find "$work" -name '*.tmp*' | grep -q .; then fail "$1: temporary left"; fi
  return 0
}
MADEM_FAULT_WRITE=.csv:1 "$fe" run "$spec" -q -o "$work/csv.h5" --paths "$work/csv_paths" > "$work/csv.log" 2>&1
check_clean csv $?
MADEM_FAULT_WRITE=table.h5:1 "$fe" run "$spec" -q -o "$work/table.h5" --paths "$work/paths" > "$work/table.log" 2>&1
check_clean table $?
[ "$(ls "$work/paths"/*.csv | wc -l)" -ge 1 ] || fail "no path CSVs before the failed table write"
"$fe" run "$spec" -q -o "$work/good.h5" --paths "$work/good_paths" > "$work/good.log" 2>&1 || { cat "$work/good.log"; fail "run"; }
[ "$(wc -l < "$work/good_paths/.madem-outputs")" = "$(ls "$work/good_paths"/*.csv | wc -l)" ] || fail "manifest does not list every path CSV"
"$fe" run "$spec" -q -o "$work/good.h5" > "$work/again.log" 2>&1 && fail "a run over an existing table succeeded"
grep -q "good.h5: exists (an earlier run's result); pass --overwrite" "$work/again.log" || { cat "$work/again.log"; fail "no clear refusal"; }
"$fe" check "$spec" -o "$work/good.h5" > "$work/again_check.log" 2>&1 && fail "check passed an existing table"
echo "fe_contact: failed writes are clean errors, existing outputs refused"
