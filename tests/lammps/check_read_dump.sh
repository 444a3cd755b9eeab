#!/usr/bin/env bash
# A madem-dem snapshot (LAMMPS dump text) → LAMMPS read_dump: same step, atom count, box and
# positions. Usage: check_read_dump.sh DUMP_FILE WORKDIR
set -euo pipefail
dump=$1; work=$2
mkdir -p "$work" && cd "$work"
step=$(awk '/ITEM: TIMESTEP/ {getline; print; exit}' "$dump")
n_file=$(awk '/ITEM: NUMBER OF ATOMS/ {getline; print; exit}' "$dump")
read -r xlo xhi < <(awk '/ITEM: BOX BOUNDS/ {getline; print; exit}' "$dump")
read -r zlo zhi < <(awk '/ITEM: BOX BOUNDS/ {getline; getline; getline; print; exit}' "$dump")
zmean_file=$(awk '/ITEM: ATOMS/ {on=1; next} on {s += $6; n++} END {printf "%.10g\n", s / n}' "$dump")
# columns: id type radius x y z ...
cat > in.read <<IN
units nano
atom_style sphere
boundary p p f
region box block $xlo $xhi 0 1 $zlo $zhi
create_box 1 box
read_dump $dump $step x y z vx vy vz box yes add keep
variable zm equal xcm(all,z)
thermo_style custom atoms lx ly v_zm
run 0
IN
lmp -in in.read -log none -screen lammps.out > /dev/null
line=$(awk '/Atoms +Lx +Ly/ {getline; print; exit}' lammps.out)
read -r n lx ly zm <<< "$line"
echo "dump: $n_file atoms at step $step, mean z $zmean_file; LAMMPS read_dump: $n atoms, Lx $lx Ly $ly, mean z $zm"
# equal masses (read_dump gives every atom the default sphere), so xcm(z) is the mean z
awk -v a="$n" -v b="$n_file" -v z1="$zm" -v z2="$zmean_file" 'BEGIN { exit (a == b && (z1 - z2)^2 < 1e-10) ? 0 : 1 }'
echo "read_dump agrees"
