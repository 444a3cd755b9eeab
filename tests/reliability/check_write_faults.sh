#!/bin/bash
# Failed writes, every program and every kind of output: a write that fails as on a full disk
# (the one write path's test-only fault point, MADEM_FAULT_WRITE=[SUBSTRING:]N — the N-th atomic
# write of a file whose name contains SUBSTRING fails with ENOSPC after half its bytes) must give
# exit status 1 (not a signal), a message naming the file and "No space left on device", no
# temporary, no file under that final name, the previous final file untouched; a checkpoint
# write that fails leaves the previous checkpoint, and --restart from it reproduces the
# uninterrupted run; a failed run leaves no empty directory it made (the output directory, its
# parents, snapshots/). With root and tmpfs, the same on a real full file system (ENOSPC), where
# indent, which knows a lower bound of its snapshots' size, refuses in its validation pass.
# usage: check_write_faults.sh MADEM_DEM MADEM_TABLE FIXTURES_DIR TABLE_SPEC WORKDIR
set -u
dem=$1 table=$2 fixtures=$3 spec=$4 work=$5
rm -rf "$work" && mkdir -p "$work"
export OMP_NUM_THREADS=1
fail() { echo "FAIL: $*"; exit 1; }
n=0
# expect_fault NAME DIR_TO_SCAN COMMAND... : exit 1, ENOSPC message, no temporary in DIR_TO_SCAN
expect_fault() {
  local name=$1 dir=$2; shift 2
  "$@" > "$work/$name.log" 2>&1; local rc=$?
  [ $rc -eq 1 ] || { cat "$work/$name.log"; fail "$name: exit $rc, not 1"; }
  grep -q "No space left on device" "$work/$name.log" || { cat "$work/$name.log"; fail "$name: no ENOSPC reason"; }
  if find "$dir" -name '*.tmp*' 2>/dev/null | grep -q .; then find "$dir" -name '*.tmp*'; fail "$name: temporary left"; fi
  n=$((n + 1))
}

# madem-table write: the previous table survives a failed --overwrite
"$table" write "$spec" -o "$work/t.h5" > /dev/null 2>&1 || fail "table write"
cp "$work/t.h5" "$work/t.before"
MADEM_FAULT_WRITE=1 expect_fault table_write "$work" "$table" write "$spec" --overwrite -o "$work/t.h5"
cmp -s "$work/t.h5" "$work/t.before" || fail "table_write: the previous table changed"
grep -q "t.h5: write failed: No space left on device" "$work/table_write.log" || fail "table_write: file not named"

# madem-dem export: LAMMPS data, then XYZ
cat > "$work/export.yaml" <<YAML
$(sed '/^export:/,$d' "$fixtures/small_export.yaml" | sed "s|^table: |table: $fixtures/|")
export:
  packing: $fixtures/small_packing.h5
  lammps_data: $work/export/p.data
  xyz: $work/export/p.xyz
YAML
mkdir -p "$work/export"
MADEM_FAULT_WRITE=p.data:1 expect_fault export_data "$work/export" "$dem" export "$work/export.yaml"
[ -e "$work/export/p.data" ] && fail "export_data: partial file under the final name"
MADEM_FAULT_WRITE=p.xyz:1 expect_fault export_xyz "$work/export" "$dem" export "$work/export.yaml" --overwrite
[ -e "$work/export/p.xyz" ] && fail "export_xyz: partial file under the final name"

# madem-dem indent: every kind of result (CSV, HDF5, summary, VTK, LAMMPS dump, manifest)
for what in load_curve.csv energy.csv bond_events.csv indent.h5 summary.txt snapshot_0001.vtk snapshot_0001.dump .madem-outputs; do
  d="$work/indent_$what"
  MADEM_FAULT_WRITE=$what:1 expect_fault "indent_$what" "$d" "$dem" indent "$fixtures/small_indent.yaml" --quiet -o "$d"
  [ -e "$d/$what" ] || [ -e "$d/snapshots/$what" ] && fail "indent_$what: partial file under the final name"
  [ -e "$d/.madem.lock" ] && fail "indent_$what: lock left"
  if find "$d" -type d -empty 2>/dev/null | grep -q .; then find "$d" -type d -empty; fail "indent_$what: empty directory left"; fi
done

# a checkpoint write that fails: the previous checkpoint stays and --restart completes the run
ref="$work/ckpt_reference"
"$dem" indent "$fixtures/small_indent_restart.yaml" --quiet -o "$ref" > "$work/ckpt_ref.log" 2>&1 || fail "reference run"
d="$work/ckpt"
MADEM_FAULT_WRITE=checkpoint.h5:3 expect_fault indent_checkpoint "$d" "$dem" indent "$fixtures/small_indent_restart.yaml" --quiet -o "$d"
h5dump -A "$d/checkpoint.h5" > /dev/null 2>&1 || fail "indent_checkpoint: the previous checkpoint is unreadable"
step=$(h5dump -a /engine/step "$d/checkpoint.h5" | sed -n 's/^ *(0): *//p')
[ "$step" = 2000 ] || fail "indent_checkpoint: the checkpoint left is at step '$step', not the second one (2000)"
"$dem" indent "$fixtures/small_indent_restart.yaml" --quiet --restart -o "$d" > "$work/ckpt_restart.log" 2>&1 ||
  { cat "$work/ckpt_restart.log"; fail "restart after a failed checkpoint write"; }
for f in load_curve.csv energy.csv bond_events.csv summary.txt; do
  cmp -s "$ref/$f" "$d/$f" || fail "indent_checkpoint: $f after the restart differs from the uninterrupted run"
done

# madem-dem prepare: the packing, and a checkpoint of the preparation
cfg="$fixtures/small_prepare_restart.yaml"
d="$work/prepare"; mkdir -p "$d"
MADEM_FAULT_WRITE=packing.h5:1 expect_fault prepare_packing "$d" "$dem" prepare "$cfg" --quiet -o "$d/packing.h5"
[ -e "$d/packing.h5" ] && fail "prepare_packing: partial packing"
MADEM_FAULT_WRITE=checkpoint.h5:2 expect_fault prepare_checkpoint "$d" "$dem" prepare "$cfg" --quiet --overwrite -o "$d/packing.h5"
h5dump -A "$d/packing.checkpoint.h5" > /dev/null 2>&1 || fail "prepare_checkpoint: the previous checkpoint is unreadable"
"$dem" prepare "$cfg" --quiet --restart -o "$d/packing.h5" > "$work/prepare_restart.log" 2>&1 ||
  { cat "$work/prepare_restart.log"; fail "prepare --restart after a failed checkpoint write"; }
h5dump -A "$d/packing.h5" > /dev/null 2>&1 || fail "prepare --restart: no readable packing"

# a real full file system (root and tmpfs only; otherwise the fault point above stands in)
if [ "$(id -u)" = 0 ] && mkdir -p "$work/tmpfs" && mount -t tmpfs -o size=256k tmpfs "$work/tmpfs" 2>/dev/null; then
  trap 'umount "$work/tmpfs" 2>/dev/null' EXIT
  dd if=/dev/zero of="$work/tmpfs/filler" bs=4k 2>/dev/null  # fills it (dd ends with ENOSPC)
  expect_fault tmpfs_export "$work/tmpfs" "$dem" export "$work/export.yaml" --overwrite -o "$work/tmpfs/p.data"
  [ -e "$work/tmpfs/p.data" ] && fail "tmpfs_export: partial file"
  expect_fault tmpfs_table "$work/tmpfs" "$table" write "$spec" -o "$work/tmpfs/t.h5"
  # indent knows a lower bound of what its snapshots need: refused by the validation pass, at once
  # (file:line:col, the space free and needed), nothing created; run and --check alike
  for extra in --quiet --check; do
    "$dem" indent "$fixtures/small_indent.yaml" $extra -o "$work/tmpfs/indent/run" > "$work/tmpfs_indent.log" 2>&1; rc=$?
    [ $rc -eq 1 ] || { cat "$work/tmpfs_indent.log"; fail "tmpfs_indent ($extra): exit $rc, not 1"; }
    grep -q "small_indent.yaml:[0-9]*:[0-9]*: indent.output_dir: .*not enough free space: 0.00 MB free" "$work/tmpfs_indent.log" ||
      { cat "$work/tmpfs_indent.log"; fail "tmpfs_indent ($extra): no clear message"; }
    [ -e "$work/tmpfs/indent" ] && { find "$work/tmpfs/indent"; fail "tmpfs_indent ($extra): it created directories"; }
  done
  n=$((n + 1))
  echo "real ENOSPC on a full tmpfs: 2 programs fail cleanly, indent refuses before any work"
  # a read-only file system: refused by the validation pass (run and --check), nothing written
  mkdir -p "$work/ro" && mount -t tmpfs -o ro,size=64k tmpfs "$work/ro" && trap 'umount "$work/tmpfs" "$work/ro" 2>/dev/null' EXIT
  for extra in --check --quiet; do
    "$dem" indent "$fixtures/small_indent.yaml" $extra -o "$work/ro/indent" > "$work/ro.log" 2>&1 && fail "indent into a read-only file system ($extra) passed"
    grep -q "indent.output_dir: .*ro/indent: output directory is on a read-only file system" "$work/ro.log" || { cat "$work/ro.log"; fail "read-only: no clear message"; }
  done
fi
echo "failed writes are clean errors ($n cases)"
