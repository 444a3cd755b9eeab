#!/usr/bin/env bash
# madem-dem export → LAMMPS read_data: same particle count, radii and box.
# Usage: check_read_data.sh MADEM_DEM CONFIG WORKDIR
set -euo pipefail
dem=$1; config=$2; work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$dem" export "$config" -o packing.data > /dev/null
n_file=$(awk '/ atoms$/ {print $1}' packing.data)
read -r rmin rmax < <(awk '/^Atoms/ {on=1; next} /^Velocities/ {on=0} on && NF >= 7 {d=$3/2; if (min=="" || d<min) min=d; if (d>max) max=d} END {printf "%.10g %.10g\n", min, max}' packing.data)
lx_file=$(awk '/xlo xhi/ {print $2 - $1}' packing.data)
cat > in.read <<IN
units nano
atom_style sphere
boundary p p f
read_data packing.data
compute r all property/atom radius
compute rmin all reduce min c_r
compute rmax all reduce max c_r
thermo_style custom atoms lx ly c_rmin c_rmax
run 0
IN
lmp -in in.read -log none -screen lammps.out > /dev/null
line=$(awk '/Atoms +Lx +Ly/ {getline; print; exit}' lammps.out)
read -r n lx ly lrmin lrmax <<< "$line"
echo "file: $n_file atoms, Lx $lx_file, radius $rmin..$rmax; LAMMPS: $n atoms, Lx $lx Ly $ly, radius $lrmin..$lrmax"
awk -v a="$n" -v b="$n_file" -v lx="$lx" -v lxf="$lx_file" -v r1="$lrmin" -v r2="$lrmax" -v f1="$rmin" -v f2="$rmax" \
  'BEGIN { ok = (a == b) && (lx - lxf < 1e-9 && lxf - lx < 1e-9) && ((r1 - f1)^2 < 1e-12) && ((r2 - f2)^2 < 1e-12); exit ok ? 0 : 1 }'
echo "read_data agrees"
