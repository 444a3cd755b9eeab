#!/usr/bin/python3
"""Mesh error bars of a table, per radius: the table's own specification run again with surface
cells twice as large (2h), compared with the table (h) on both branches at the table's nodes;
Richardson's estimate of the table's error for an order-p method, |F_h − F_2h| / (2^p − 1)
(p = 2 assumed; the mesh study in VALIDATION.md converges at least that fast), of the force
(in πwR* and relative to max(πwR*, |F|)) away from the jumps, and of the jump-in and pull-off
points. Writes a Markdown table (stdout, and --out FILE).

usage: fe_contact/studies/mesh_error_bars.py BUILD/fe_contact TABLE.h5 SPEC.yaml [--np 2] [--out FILE] [--coarse FILE]
"""
import math
import os
import sys
import tempfile

import h5py
import numpy as np
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_output import emit, second_table, table_comparison_args  # noqa: E402

P = 2.0


def main():
    a = table_comparison_args("coarse", "keep the 2h table here")
    spec = yaml.safe_load(open(a.spec))
    h = float(spec.get("mesh", {}).get("surface_element_over_z0", 0.33))
    spec.setdefault("mesh", {})["surface_element_over_z0"] = 2 * h
    factor = 1.0 / (2.0**P - 1.0)
    lines = ["| pair | R\\* [nm] | force error / πwR\\* | force error / max(πwR\\*, abs F) | jump-in δ error [nm] | "
             "pull-off δ error [nm] | pull-off force error / πwR\\* |", "|---|---|---|---|---|---|---|"]
    worst = [0.0, 0.0, 0.0]
    with tempfile.TemporaryDirectory() as tmp:
        coarse = second_table(a, spec, tmp, "coarse")
        with h5py.File(a.table, "r") as t, h5py.File(coarse, "r") as c:
            for name, g in t["pairs"].items():
                gc = c["pairs"][name]
                w = float(g.attrs["work_of_adhesion_J_per_m2"])
                for k, R in enumerate(g["radius"][()]):
                    Fs = math.pi * w * R
                    jumps = [float(x["jump_in_approach"][k]) for x in (g, gc)] + [float(x["pull_off_approach"][k]) for x in (g, gc)]
                    zone = (min(jumps) - 0.01, max(jumps) + 0.01)
                    e_abs = e_rel = 0.0
                    for br in ("loading", "retraction"):
                        x, F = g[f"radius_{k:03d}/{br}/approach"][()], g[f"radius_{k:03d}/{br}/force"][()]
                        xc, Fc = gc[f"radius_{k:03d}/{br}/approach"][()], gc[f"radius_{k:03d}/{br}/force"][()]
                        top = min(x[-1], xc[-1])
                        keep = (x < top) & ((x < zone[0]) | (x > zone[1])) & (x > max(x[0], xc[0]) + 0.05)
                        if not keep.any():
                            continue
                        d = np.abs(F[keep] - np.interp(x[keep], xc, Fc)) * factor
                        e_abs = max(e_abs, float(np.max(d)) / Fs)
                        e_rel = max(e_rel, float(np.max(d / np.maximum(Fs, np.abs(F[keep])))))
                    d_in = abs(float(g["jump_in_approach"][k]) - float(gc["jump_in_approach"][k])) * factor
                    d_off = abs(float(g["pull_off_approach"][k]) - float(gc["pull_off_approach"][k])) * factor
                    f_po = abs(float(g[f"radius_{k:03d}/retraction/force"][()].min())
                               - float(gc[f"radius_{k:03d}/retraction/force"][()].min())) * factor / Fs
                    worst = [max(worst[0], e_rel), max(worst[1], d_in, d_off), max(worst[2], f_po)]
                    lines.append(f"| {name} | {R:.4g} | {e_abs:.2e} | {e_rel:.2e} | {d_in:.1e} | {d_off:.1e} | {f_po:.1e} |")
    lines.append(f"\nLargest: force {worst[0]:.2e} of max(πwR\\*, abs F), jump points {worst[1]:.1e} nm, "
                 f"pull-off force {worst[2]:.1e} πwR\\* (Richardson, p = {P:g}, from h = {h} z0 and 2h).")
    emit(lines, a.out)


if __name__ == "__main__":
    sys.exit(main())
