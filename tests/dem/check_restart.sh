#!/bin/bash
# Restart test: an uninterrupted indentation, and the same run killed with SIGKILL right
# after a checkpoint and continued with --restart, must give identical outputs (byte for byte:
# load curve, energy budget, bond events, snapshot index, summary and snapshot files).
# usage: check_restart.sh MADEM_DEM CONFIG WORKDIR
set -u
dem=$1 config=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
"$dem" indent "$config" --quiet -o "$work/reference" > "$work/reference.log" 2>&1 || { cat "$work/reference.log"; echo "FAIL: reference run"; exit 1; }

"$dem" indent "$config" --quiet -o "$work/killed" > "$work/killed.log" 2>&1 &
pid=$!
for _ in $(seq 1 2000); do
  [ -e "$work/killed/checkpoint.h5" ] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.01
done
sleep "${KILL_DELAY:-0.5}"  # let it run past the first checkpoint (into a later cycle)
if ! kill -9 $pid 2>/dev/null; then
  echo "FAIL: the run ended before it could be killed (make the fixture longer)"; exit 1
fi
wait $pid 2>/dev/null
[ -e "$work/killed/checkpoint.h5" ] || { echo "FAIL: no checkpoint before the kill"; exit 1; }
[ -e "$work/killed/load_curve.csv" ] && { echo "FAIL: a killed run left final outputs"; exit 1; }
h5dump -A "$work/killed/checkpoint.h5" > /dev/null || { echo "FAIL: checkpoint unreadable after SIGKILL"; exit 1; }
echo "killed after the checkpoint at step $(h5dump -a /engine/step "$work/killed/checkpoint.h5" | sed -n 's/^ *(0): *//p')"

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
