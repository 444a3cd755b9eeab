#!/usr/bin/python3
"""Every stored number of a table that is not deflate-compressed, halved or doubled in place (its
lowest exponent bit flipped in the file's bytes, as bit rot or a bad copy would): madem-table
must refuse the file, naming it, exit 1 — except for the fields no reader can check without the
FE (the mesh error estimates and the node checks' errors), which must be the only ones accepted.
A new uncompressed field is thereby either checked or added to UNCHECKABLE with its reason.
usage: check_table_bit_flips.py MADEM_TABLE TABLE.h5 WORKDIR"""
import re
import subprocess
import sys
from pathlib import Path

import h5py

exe, table, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
work.mkdir(parents=True, exist_ok=True)
# estimates of the FE's own error (FORMAT.md "Error estimates"): reported, not re-derivable here
UNCHECKABLE = re.compile(r"/(mesh_error_[a-z_]+|node_check/(force_error|force_error_approach|jump_in_error|pull_off_error))$")

fields = []  # (dataset path, byte offset of element 0 and of the last element)
with h5py.File(table, "r") as f:
    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype == "f8" and obj.size > 0 and obj.id.get_offset() is not None:
            offset = obj.id.get_offset()
            fields.append((name, [offset, offset + 8 * (obj.size - 1)]))
    f.visititems(visit)

original = table.read_bytes()
failed = checked = accepted = 0
for name, offsets in fields:
    for k, at in enumerate(offsets):
        data = bytearray(original)
        data[at + 6] ^= 0x10  # bit 52: the exponent's lowest bit (x2 or /2)
        path = work / f"flip_{name.replace('/', '_')}_{k}.h5"
        path.write_bytes(data)
        r = subprocess.run([exe, "summary", str(path)], capture_output=True, text=True, timeout=60)
        uncheckable = UNCHECKABLE.search("/" + name) is not None
        if uncheckable:
            ok = r.returncode in (0, 1)
            accepted += r.returncode == 0
        else:
            ok = r.returncode == 1 and str(path) in r.stderr
            checked += 1
        if not ok:
            failed += 1
            print(f"FAIL {name} (element {'last' if k else 0}): rc {r.returncode}: {r.stderr.strip()[:200]}")
        path.unlink()
if checked < 50:  # (the table has 114 such numbers: a reader that read nothing would pass)
    print(f"FAIL only {checked} checked fields found")
    failed += 1
print(f"{checked} flips of checked fields, {accepted} of uncheckable ones accepted; {failed} failed")
sys.exit(1 if failed else 0)
