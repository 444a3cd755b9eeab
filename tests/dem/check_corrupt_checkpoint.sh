#!/bin/bash
# A checkpoint with an implausible field (step < 0, a NaN velocity) is refused by --restart with
# the field named, instead of continuing "successfully" with different results.
# usage: check_corrupt_checkpoint.sh MADEM_DEM CONFIG WORKDIR
set -u
dem=$1 config=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=1
for defect in step nan_velocity; do
  out="$work/$defect"
  "$dem" indent "$config" --quiet -o "$out" --stop-after-steps 2100 > "$work/$defect.stop.log" 2>&1
  [ $? -eq 3 ] || { cat "$work/$defect.stop.log"; echo "FAIL: no stopped run to corrupt"; exit 1; }
  /usr/bin/python3 - "$out/checkpoint.h5" "$defect" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    if sys.argv[2] == "step":
        f["engine"].attrs["step"] = np.int64(-5)
    else:
        v = f["engine/particles/velocity"]
        a = v[()]
        a[3, 1] = np.nan
        v[...] = a
PY
  "$dem" indent "$config" --quiet --restart -o "$out" > "$work/$defect.restart.log" 2>&1
  rc=$?
  expected=$([ $defect = step ] && echo "step -5 is negative" || echo "is not finite")
  [ $rc -eq 1 ] && grep -q "$expected" "$work/$defect.restart.log" ||
    { cat "$work/$defect.restart.log"; echo "FAIL: the corrupt checkpoint ($defect) was not refused (rc $rc)"; exit 1; }
  [ -e "$out/load_curve.csv" ] && { echo "FAIL: outputs written from a corrupt checkpoint"; exit 1; }
done
echo "corrupt checkpoints are refused with the field named"
