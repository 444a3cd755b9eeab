#!/bin/bash
# Output claims (madem/io/output_claim.hpp), tried as two users sharing a folder would:
#  - a finished run's results are refused without --overwrite (run and --check alike);
#  - --overwrite removes what the earlier run listed in its manifest and keeps a foreign file;
#  - a run whose output is locked by another process fails at once naming the holder's pid;
#  - --restart and --overwrite exclude each other;
#  - file outputs (export) follow the same rule.
# usage: check_output_claims.sh MADEM_DEM INDENT_CONFIG EXPORT_CONFIG WORKDIR
set -u
dem=$1 indent=$2 export_cfg=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=1
fail() { echo "FAIL: $*"; exit 1; }
out="$work/run"

"$dem" indent "$indent" --quiet -o "$out" > "$work/first.log" 2>&1 || { cat "$work/first.log"; fail "first run"; }
[ -s "$out/.madem-outputs" ] || fail "no manifest after a finished run"
grep -qx "load_curve.csv" "$out/.madem-outputs" || fail "manifest lacks load_curve.csv"
[ -e "$out/.madem.lock" ] && fail "lock left after the run"
cp "$out/load_curve.csv" "$work/load_curve.first"

# a second run into the finished directory: refused, by --check too, nothing touched
for mode in run check; do
  extra=""; [ $mode = check ] && extra="--check"
  "$dem" indent "$indent" --quiet -o "$out" $extra > "$work/again_$mode.log" 2>&1 && fail "$mode into a finished run's directory succeeded"
  grep -q "output directory is not empty (.*): it holds an earlier run's results; pass --overwrite" "$work/again_$mode.log" ||
    { cat "$work/again_$mode.log"; fail "$mode: no clear refusal"; }
done
cmp -s "$out/load_curve.csv" "$work/load_curve.first" || fail "a refused run changed the results"

# --overwrite: the earlier run's files go (a stale snapshot among them), a foreign file stays
echo "my notes" > "$out/notes.txt"
touch "$out/snapshots/snapshot_9999.vtk"  # not in the manifest: kept (not ours to remove)
echo "snapshots/snapshot_0999.vtk" >> "$out/.madem-outputs"; touch "$out/snapshots/snapshot_0999.vtk"  # listed: removed
mkdir -p "$work/victim" && echo "keep me" > "$work/victim/x.vtk"  # a listed path through a planted link: not followed
ln -s "$work/victim" "$out/planted" && echo "planted/x.vtk" >> "$out/.madem-outputs"
"$dem" indent "$indent" --quiet --overwrite -o "$out" > "$work/overwrite.log" 2>&1 || { cat "$work/overwrite.log"; fail "--overwrite"; }
[ "$(cat "$work/victim/x.vtk")" = "keep me" ] || fail "--overwrite followed a planted link out of the output directory"
[ "$(cat "$out/notes.txt")" = "my notes" ] || fail "--overwrite touched a file no madem run wrote"
[ -e "$out/snapshots/snapshot_9999.vtk" ] || fail "--overwrite removed an unlisted file"
[ -e "$out/snapshots/snapshot_0999.vtk" ] && fail "--overwrite kept a file the earlier run listed"
grep -q "keeps 3 entr.*notes.txt" "$work/overwrite.log" || { cat "$work/overwrite.log"; fail "--overwrite did not name what it kept"; }
cmp -s "$out/load_curve.csv" "$work/load_curve.first" || fail "--overwrite run differs from the first (same input)"

# --restart and --overwrite together
"$dem" indent "$indent" --quiet --restart --overwrite -o "$out" > "$work/both.log" 2>&1 && fail "--restart --overwrite accepted"
grep -q -- "--restart and --overwrite exclude each other" "$work/both.log" || { cat "$work/both.log"; fail "no message for --restart --overwrite"; }

# a lock held by another process (flock(1) stands in for a running madem): refused at once, pid named
locked="$work/locked"; mkdir -p "$locked"; echo 4242 > "$locked/.madem.lock"
( exec 9>> "$locked/.madem.lock"; flock 9; exec sleep 60 ) &
holder=$!
for i in $(seq 100); do flock -n "$locked/.madem.lock" true || break; sleep 0.1; done  # until it is held (no race: the test waits for the state)
"$dem" indent "$indent" --quiet -o "$locked" > "$work/locked.log" 2>&1; rc=$?
"$dem" indent "$indent" --quiet --check -o "$locked" > "$work/locked_check.log" 2>&1; rc_check=$?
kill $holder 2>/dev/null; wait $holder 2>/dev/null
[ $rc -eq 1 ] || { cat "$work/locked.log"; fail "run into a locked directory: exit $rc, not 1"; }
grep -q "another run is writing here (pid 4242" "$work/locked.log" || { cat "$work/locked.log"; fail "holder's pid not named"; }
[ $rc_check -eq 1 ] && grep -q "another run is writing here (pid 4242" "$work/locked_check.log" || { cat "$work/locked_check.log"; fail "--check missed the lock"; }
[ -e "$locked/load_curve.csv" ] && fail "a refused run wrote into a locked directory"

# file outputs: export refuses an existing file, replaces it with --overwrite
data="$work/packing.data"
"$dem" export "$export_cfg" -o "$data" > "$work/export1.log" 2>&1 || { cat "$work/export1.log"; fail "export"; }
echo "precious" > "$data"
"$dem" export "$export_cfg" -o "$data" > "$work/export2.log" 2>&1 && fail "export over an existing file succeeded"
grep -q "packing.data: exists (an earlier run's result); pass --overwrite" "$work/export2.log" || { cat "$work/export2.log"; fail "export: no clear refusal"; }
[ "$(cat "$data")" = "precious" ] || fail "a refused export changed the file"
"$dem" export "$export_cfg" -o "$data" --overwrite > "$work/export3.log" 2>&1 || { cat "$work/export3.log"; fail "export --overwrite"; }
grep -q " atoms$" "$data" || fail "export --overwrite did not replace the file"
[ -e "$data.lock" ] && fail "export left its lock"
echo "output claims hold (refusal, overwrite with manifest, lock with pid, file outputs)"
