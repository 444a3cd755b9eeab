#!/bin/bash
# A checkpoint with an implausible field (step < 0, a NaN velocity, a location the run does not
# have) is refused by --restart with the field named, instead of continuing "successfully" with
# different results; the file sealed
# again after the edit (its SHA-256 seal in the user block made anew), as a writer that wrote
# such a field would have sealed it. A checkpoint with a flipped byte and its old seal (bit rot,
# a bad copy: an indenter velocity no check could tell wrong) is refused by the seal, and so is
# one whose seal was removed; --check --restart refuses them as the run does.
# usage: check_corrupt_checkpoint.sh MADEM_DEM CONFIG WORKDIR
set -u
dem=$1 config=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=1
for defect in step nan_velocity location flipped_byte no_seal; do
  out="$work/$defect"
  "$dem" indent "$config" --quiet -o "$out" --stop-after-steps 2100 > "$work/$defect.stop.log" 2>&1
  [ $? -eq 3 ] || { cat "$work/$defect.stop.log"; echo "FAIL: no stopped run to corrupt"; exit 1; }
  /usr/bin/python3 - "$out/checkpoint.h5" "$defect" <<'PY'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1], "r+") as f:
    if sys.argv[2] == "step":
        f["engine"].attrs["step"] = np.int64(-5)
    elif sys.argv[2] == "location":
        f.attrs["location"] = np.int64(7)  # (the config has one location)
    elif sys.argv[2] == "nan_velocity":
        v = f["engine/particles/velocity"]
        a = v[()]
        a[3, 1] = np.nan
        v[...] = a
    else:
        offset = f["engine/indenter/velocity"].id.get_offset()  # (contiguous: its bytes in the file)
data = bytearray(open(sys.argv[1], "rb").read())
assert data.startswith(b"MADEM-SHA256 "), "the checkpoint is not sealed"
if sys.argv[2] == "flipped_byte":
    data[offset + 6] ^= 0x10  # the indenter's velocity doubled or halved; the old seal kept
elif sys.argv[2] == "no_seal":
    data[:512] = bytes(512)
else:  # sealed again, as the writer seals it
    import hashlib
    seal = b"MADEM-SHA256 " + hashlib.sha256(bytes(data[512:])).hexdigest().encode() + b"\n"
    data[:512] = seal + bytes(512 - len(seal))
open(sys.argv[1], "wb").write(data)
PY
  "$dem" indent "$config" --quiet --restart --check -o "$out" > "$work/$defect.check.log" 2>&1
  rc_check=$?
  "$dem" indent "$config" --quiet --restart -o "$out" > "$work/$defect.restart.log" 2>&1
  rc=$?
  case $defect in
    step) expected="step -5 is negative" ;;
    nan_velocity) expected="is not finite" ;;
    location) expected="location index out of range" ;;
    flipped_byte) expected="its SHA-256 seal does not match" ;;
    no_seal) expected="without its seal" ;;
  esac
  [ $rc -eq 1 ] && grep -q "$expected" "$work/$defect.restart.log" ||
    { cat "$work/$defect.restart.log"; echo "FAIL: the corrupt checkpoint ($defect) was not refused (rc $rc)"; exit 1; }
  [ $rc_check -eq 1 ] && grep -q "$expected" "$work/$defect.check.log" ||
    { cat "$work/$defect.check.log"; echo "FAIL: --check --restart accepted the corrupt checkpoint ($defect) (rc $rc_check)"; exit 1; }
  [ -e "$out/load_curve.csv" ] && { echo "FAIL: outputs written from a corrupt checkpoint"; exit 1; }
done
echo "corrupt checkpoints are refused with the field named, changed bytes by the seal"
