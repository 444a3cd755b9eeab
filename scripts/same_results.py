#!/usr/bin/env python3
"""Whether two result folders of madem-dem hold the same results, bit for bit.

    same_results.py DIR_A DIR_B

Every file under DIR_A must be under DIR_B too (and no more): HDF5 files compare every
dataset's values bit for bit, with their names, shapes and types (attributes are provenance:
git revision, output folder); CSV and text files compare all lines but the '#' provenance
header; all other files (snapshots) byte for byte. Prints what differs; exit 1 if anything does.
"""
import os
import sys

import h5py
import numpy as np


def files(root):
    return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs)


def h5_datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, o: out.__setitem__(name, o[()]) if isinstance(o, h5py.Dataset) else None)
    return out


def same_array(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def body(path):
    with open(path, "rb") as f:
        return [line for line in f if not line.startswith(b"#")]


def compare(a_root, b_root):
    problems, checked = [], 0
    a_files, b_files = files(a_root), files(b_root)
    for rel in sorted(set(a_files) ^ set(b_files)):
        problems.append(f"{rel}: only in {a_root if rel in a_files else b_root}")
    for rel in sorted(set(a_files) & set(b_files)):
        a, b = os.path.join(a_root, rel), os.path.join(b_root, rel)
        checked += 1
        if rel.endswith(".h5"):
            da, db = h5_datasets(a), h5_datasets(b)
            for name in sorted(set(da) ^ set(db)):
                problems.append(f"{rel}: dataset {name} only in one file")
            for name in sorted(set(da) & set(db)):
                if not same_array(da[name], db[name]):
                    problems.append(f"{rel}: dataset {name} differs")
        elif rel.endswith((".csv", ".txt")):
            if body(a) != body(b):
                problems.append(f"{rel}: differs (beyond its '#' header)")
        else:
            with open(a, "rb") as fa, open(b, "rb") as fb:
                if fa.read() != fb.read():
                    problems.append(f"{rel}: differs")
    return checked, problems


def main():
    if len(sys.argv) != 3 or not all(os.path.isdir(d) for d in sys.argv[1:]):
        sys.exit("usage: same_results.py DIR_A DIR_B (two result folders)")
    checked, problems = compare(sys.argv[1], sys.argv[2])
    for p in problems:
        print(f"same_results: {p}")
    if checked == 0:
        sys.exit("same_results: no files to compare")
    print(f"same_results: {checked} files compared, {len(problems)} difference(s)")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
