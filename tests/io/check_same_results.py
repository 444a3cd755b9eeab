#!/usr/bin/python3
"""scripts/same_results.py, which CI's second-compiler check relies on, on constructed result
folders: the same results with other provenance (a '#' header, HDF5 attributes) pass; a value one
ulp off, a dataset of another type or shape, an extra or missing dataset or file, a changed CSV
line and a changed snapshot byte each fail, naming the file (and dataset).
usage: check_same_results.py SAME_RESULTS.py WORKDIR"""
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

tool, work = sys.argv[1], Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)


def make(root, header="# madem-dem (git aaaa), config x.yaml\n", output_dir="/tmp/a"):
    (root / "snapshots").mkdir(parents=True)
    with h5py.File(root / "indent.h5", "w") as f:
        f.attrs["output_dir"] = output_dir
        g = f.create_group("curve")
        g.create_dataset("depth_nm", data=np.linspace(0.0, 6.82, 50))
        g.create_dataset("cycle", data=np.ones(50, dtype=np.int64))
    (root / "load_curve.csv").write_text(header + "cycle,depth_nm\n1,0.5\n1,0.75\n")
    (root / "snapshots" / "s.dump").write_bytes(b"ITEM: TIMESTEP\n7160\n")


def run(a, b):
    p = subprocess.run([sys.executable, tool, str(a), str(b)], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


reference = work / "reference"
make(reference)
cases = []  # (name, how the copy is changed, expected rc, text the report must name)


def case(name, change, rc, names=""):
    cases.append((name, change, rc, names))


def h5(fn):
    def change(root):
        with h5py.File(root / "indent.h5", "r+") as f:
            fn(f)
    return change


def one_ulp(f):
    d = f["curve/depth_nm"][()]
    d[7] = np.nextafter(d[7], np.inf)
    f["curve/depth_nm"][...] = d


def as_float32(f):
    d = f["curve/depth_nm"][()]
    del f["curve/depth_nm"]
    f.create_dataset("curve/depth_nm", data=d.astype(np.float32))


def shorter(f):
    d = f["curve/depth_nm"][()]
    del f["curve/depth_nm"]
    f.create_dataset("curve/depth_nm", data=d[:-1])


case("other provenance", lambda r: None, 0)
case("a value one ulp off", h5(one_ulp), 1, "indent.h5: dataset curve/depth_nm differs")
case("a dataset as float32", h5(as_float32), 1, "curve/depth_nm differs")
case("a dataset one shorter", h5(shorter), 1, "curve/depth_nm differs")
case("an extra dataset", h5(lambda f: f.create_dataset("curve/extra", data=[1.0])), 1, "curve/extra only in one")
case("a missing dataset", h5(lambda f: f.__delitem__("curve/cycle")), 1, "curve/cycle only in one")
case("a changed CSV line", lambda r: (r / "load_curve.csv").write_text("# h\ncycle,depth_nm\n1,0.5\n1,0.76\n"), 1,
     "load_curve.csv: differs")
case("a changed snapshot byte", lambda r: (r / "snapshots" / "s.dump").write_bytes(b"ITEM: TIMESTEP\n7161\n"), 1,
     "snapshots/s.dump: differs")
case("a missing file", lambda r: (r / "snapshots" / "s.dump").unlink(), 1, "snapshots/s.dump: only in")
case("an extra file", lambda r: (r / "extra.txt").write_text("x\n"), 1, "extra.txt: only in")

passed = failed = 0
for k, (name, change, rc, names) in enumerate(cases):
    copy = work / f"case{k}"
    make(copy, header="# madem-dem (git bbbb), config y.yaml\n# another line\n", output_dir=str(copy))
    change(copy)
    got, text = run(reference, copy)
    if got == rc and names in text:
        passed += 1
    else:
        failed += 1
        print(f"FAIL {name}: rc {got} (expected {rc}), output:\n{text}")
print(f"same_results: {passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
