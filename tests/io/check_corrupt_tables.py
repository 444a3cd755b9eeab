#!/usr/bin/python3
"""Corrupt copies of a shipped table, one defect each: madem-table must refuse every one with a
message naming the file and the reason, exit 1 (never a crash, never a table accepted).
TABLE.h5: a table whose first pair's radii all have jumps (the analytic Maugis-Dugdale one);
ONSET_TABLE.h5: one whose first pair has a radius without a jump (a jump record marking the
contact onset: the FE table), for the cases on such records.
usage: check_corrupt_tables.py MADEM_TABLE TABLE.h5 WORKDIR ONSET_TABLE.h5"""
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

exe, table, work, onset_table = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]), Path(sys.argv[4])
work.mkdir(parents=True, exist_ok=True)


def first_pair(f):
    return f["pairs"][sorted(f["pairs"])[0]]


def set_value(path, index, value):
    def do(f):
        d = first_pair(f)[path]
        a = d[()]
        a[index] = value
        d[...] = a
    return do


def set_attr(name, value):
    def do(f):
        first_pair(f).attrs[name] = value
    return do


def huge_extent(f):  # a dataset whose extent is absurd (storage not written)
    g = first_pair(f)["radius_000"]["loading"]
    del g["force"]
    d = g.create_dataset("force", shape=(10**11,), dtype="f8", chunks=(1024,))
    d.attrs["unit"] = "nN"


def scale_value(path, index, factor, offset=0.0):
    def do(f):
        d = first_pair(f)[path]
        a = d[()]
        a[index] = a[index] * factor + offset
        d[...] = a
    return do


def first_radius(f, kind, present):  # the first radius whose jump record has `present`
    flags = first_pair(f)[kind + "_present"][()]
    hits = [i for i, v in enumerate(flags) if v == present]
    if not hits:
        raise SystemExit(f"FAIL fixture: no radius with {kind}_present = {present}")
    return hits[0]


def off_curve(kind, field, factor):  # a jump record's value no longer its curve's sample(s)
    def do(f):
        present = 0.0 if field == "approach" else 1.0
        scale_value(f"{kind}_{field}", first_radius(f, kind, present), factor)(f)
    return do


# (the records' cases: FORMAT.md's jumps — what the DEM bonds, breaks and books as hysteresis)
record_cases = [
    ("jump-in onset moved off its curve", off_curve("jump_in", "approach", 2.0),
     "jump-in record without a jump marks the contact onset", onset_table),
    ("pull-off onset moved off its curve", off_curve("pull_off", "approach", 0.5),
     "pull-off record without a jump marks the contact onset", onset_table),
    ("jump-in force after changed", off_curve("jump_in", "force_after", 1.5), "jump-in record's force after", table),
    ("pull-off energy before changed", off_curve("pull_off", "energy_before", 1.001), "pull-off record's energy before",
     table),
    ("Tabor parameter doubled", scale_value("tabor_parameter", 1, 2.0), "disagree with their definitions", table),
    ("Maugis parameter off by 1e-6", scale_value("maugis_parameter", 0, 1.0 + 1e-6), "disagree with their definitions",
     table),
]
cases = [
    ("NaN pull-off energy before", set_value("pull_off_energy_before", 0, np.nan), "non-finite"),
    ("NaN pull-off force before", set_value("pull_off_force_before", 1, np.nan), "non-finite"),
    ("NaN Tabor parameter", set_value("tabor_parameter", 2, np.nan), "Tabor and Maugis parameters must be finite"),
    ("NaN z0", set_attr("lj_equilibrium_gap_nm", np.nan), "LJ parameters must be finite"),
    ("negative contact radius", set_value("radius_000/loading/contact_radius", -1, -0.5), "contact_radius must be >= 0"),
    ("jump flag 0.5", set_value("jump_in_present", 0, 0.5), "a flag must be 0 or 1"),
    ("energy inconsistent with the force", set_value("radius_000/retraction/energy", -3, 1e30), "energy disagrees with the integral"),
    ("E* inconsistent with the moduli", set_attr("effective_modulus_GPa", 1.0), "disagrees with the bodies' moduli"),
    ("dataset extent 1e11", huge_extent, "not plausible"),
]
cases = [(name, corrupt, expected, table) for name, corrupt, expected in cases] + record_cases
failed = 0
for name, corrupt, expected, source in cases:
    path = work / (name.replace(" ", "_").replace("*", "star") + ".h5")
    shutil.copy(source, path)
    with h5py.File(path, "r+") as f:
        corrupt(f)
    r = subprocess.run([exe, "summary", str(path)], capture_output=True, text=True, timeout=60)
    ok = r.returncode == 1 and expected in r.stderr and str(path) in r.stderr
    failed += not ok
    print(f"{'ok  ' if ok else 'FAIL'} {name}: rc {r.returncode}: {r.stderr.strip()[:200]}")
print(f"{len(cases) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
