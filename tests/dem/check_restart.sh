#!/bin/bash
# Restart test: an uninterrupted indentation, and the same run stopped as a kill would
# (--stop-after-steps) after a checkpoint and continued with --restart, must give identical
# outputs (byte for byte: load curve, energy budget, bond events, snapshot index, summary and
# snapshot files); a real SIGKILL at an arbitrary moment leaves only valid state.
# usage: check_restart.sh MADEM_DEM CONFIG WORKDIR
set -u
dem=$1 config=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
"$dem" indent "$config" --quiet -o "$work/reference" > "$work/reference.log" 2>&1 || { cat "$work/reference.log"; echo "FAIL: reference run"; exit 1; }

# stopped as a kill would (no outputs, the last checkpoint kept) after a fixed number of steps:
# deterministic, no timing decides where (cycle 2 of 3; checkpoints every 1000 steps)
"$dem" indent "$config" --quiet -o "$work/killed" --stop-after-steps "${STOP_AFTER:-4321}" > "$work/killed.log" 2>&1
rc=$?
[ $rc -eq 3 ] || { cat "$work/killed.log"; echo "FAIL: --stop-after-steps ended with $rc, not 3"; exit 1; }
[ -e "$work/killed/checkpoint.h5" ] || { echo "FAIL: no checkpoint before the stop"; exit 1; }
[ -e "$work/killed/load_curve.csv" ] && { echo "FAIL: a stopped run left final outputs"; exit 1; }
h5dump -A "$work/killed/checkpoint.h5" > /dev/null || { echo "FAIL: checkpoint unreadable"; exit 1; }
echo "stopped after the checkpoint at step $(h5dump -a /engine/step "$work/killed/checkpoint.h5" | sed -n 's/^ *(0): *//p')"

# a real SIGKILL at an arbitrary moment: whatever it hits, what is left is valid — no final
# outputs and no temporary, and a readable checkpoint or none (the pass criterion does not depend
# on when the signal lands)
"$dem" indent "$config" --quiet -o "$work/sigkill" > "$work/sigkill.log" 2>&1 &
pid=$!
sleep 0.3
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
if [ ! -e "$work/sigkill/summary.txt" ]; then
  [ -e "$work/sigkill/load_curve.csv" ] && { echo "FAIL: SIGKILL left a partial set of outputs"; exit 1; }
  ls "$work/sigkill" 2>/dev/null | grep -q '\.tmp' && { echo "FAIL: SIGKILL left a temporary"; ls "$work/sigkill"; exit 1; }
  [ ! -e "$work/sigkill/checkpoint.h5" ] || h5dump -A "$work/sigkill/checkpoint.h5" > /dev/null ||
    { echo "FAIL: checkpoint unreadable after SIGKILL"; exit 1; }
fi

"$dem" indent "$config" --quiet --restart -o "$work/killed" > "$work/restart.log" 2>&1 || { cat "$work/restart.log"; echo "FAIL: restart"; exit 1; }
cat "$work/restart.log"
[ -e "$work/killed/checkpoint.h5" ] && { echo "FAIL: checkpoint left after completion"; exit 1; }
status=0
for f in load_curve.csv energy.csv bond_events.csv snapshots.csv summary.txt; do
  cmp -s "$work/reference/$f" "$work/killed/$f" || { echo "FAIL: $f differs"; diff "$work/reference/$f" "$work/killed/$f" | head -5; status=1; }
done
n=0
for f in "$work"/reference/snapshots/*; do
  cmp -s "$f" "$work/killed/snapshots/$(basename "$f")" || { echo "FAIL: $(basename "$f") differs"; status=1; }
  n=$((n + 1))
done
[ $n -gt 0 ] || { echo "FAIL: no snapshots"; status=1; }
[ $status -eq 0 ] && echo "restart reproduces the uninterrupted run ($n snapshot files and all curves identical)"
exit $status
