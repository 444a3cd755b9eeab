#!/bin/bash
# Restart test of `prepare`: an uninterrupted preparation, and the same run stopped as a kill
# would (--stop-after-steps STOP: deterministic, no timing) once its checkpoint is in the given
# stage (0 compaction, 1 relaxation), continued with --restart, must write the same packing
# (particles, contact histories: h5diff, exact).
# usage: check_prepare_restart.sh MADEM_DEM CONFIG WORKDIR STAGE STOP
set -u
dem=$1 config=$2 work=$3 stage=$4 stop_after=$5
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
"$dem" prepare "$config" --quiet -o "$work/reference.h5" > "$work/reference.log" 2>&1 || { cat "$work/reference.log"; echo "FAIL: reference run"; exit 1; }

ckpt="$work/killed.checkpoint.h5"
checkpoint_stage() { h5dump -a /stage "$ckpt" 2>/dev/null | sed -n 's/^ *(0): *//p'; }
"$dem" prepare "$config" --quiet -o "$work/killed.h5" --stop-after-steps "$stop_after" > "$work/killed.log" 2>&1
rc=$?
[ $rc -eq 3 ] || { cat "$work/killed.log"; echo "FAIL: --stop-after-steps ended with $rc, not 3"; exit 1; }
[ "$(checkpoint_stage)" = "$stage" ] || { echo "FAIL: no stage-$stage checkpoint before the stop"; exit 1; }
[ -e "$work/killed.h5" ] && { echo "FAIL: a stopped run left the packing"; exit 1; }
echo "stopped in stage $stage at step $(h5dump -a /engine/step "$ckpt" | sed -n 's/^ *(0): *//p')"
"$dem" prepare "$config" --quiet --restart -o "$work/killed.h5" > "$work/restart.log" 2>&1 || { cat "$work/restart.log"; echo "FAIL: restart"; exit 1; }
cat "$work/restart.log"
[ -e "$ckpt" ] && { echo "FAIL: checkpoint left after completion"; exit 1; }
status=0
for g in /particles /contacts /substrate_contacts; do
  h5diff -r "$work/reference.h5" "$work/killed.h5" $g $g > "$work/h5diff.log" 2>&1 || { echo "FAIL: $g differs"; head -5 "$work/h5diff.log"; status=1; }
done
[ $status -eq 0 ] && echo "restart reproduces the uninterrupted preparation (stage $stage; particles and contact histories identical)"
exit $status
