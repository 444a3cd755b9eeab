#!/usr/bin/python3
"""Are a table's radii close enough? For every pair of an FE table, a direct fe_contact run at
the geometric midpoint of every radius interval (the radii are log-spaced, so the midpoints of
count radii are count − 1 log-spaced radii: one run of the table's own specification with the
ranges moved), compared with what the DEM interpolates there (linear in R*^(1/3) in Maugis'
normalised variables, tables/FORMAT.md; the interpolant of tests/dem/check_contact_protocol.py):
the largest force difference along both branches, in πwR*, outside the jump zone, and the jump
points. Writes a Markdown table (stdout, and --out FILE).

usage: fe_contact/studies/radius_nodes.py BUILD/fe_contact TABLE.h5 SPEC.yaml [--np 2] [--out FILE] [--midpoints FILE]
"""
import math
import os
import sys
import tempfile

import h5py
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "dem"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_contact_protocol import Branch, branch_of, scales  # noqa: E402
from study_output import emit, second_table, table_comparison_args  # noqa: E402


def interpolated(g, k0, k1, R):
    """What the DEM sees at R between radii k0, k1: F(δ, bonded) by the blend in Maugis' variables."""
    E, w = float(g.attrs["effective_modulus_GPa"]), float(g.attrs["work_of_adhesion_J_per_m2"])
    radii = g["radius"][()]
    t = (R ** (1 / 3) - radii[k0] ** (1 / 3)) / (radii[k1] ** (1 / 3) - radii[k0] ** (1 / 3))
    sc = [scales(E, w, float(radii[k])) for k in (k0, k1)]
    refs = [branch_of(Branch(g[f"radius_{k:03d}/loading"]), Branch(g[f"radius_{k:03d}/retraction"])) for k in (k0, k1)]
    F, A = scales(E, w, R)

    def f(q, bonded):
        return F * sum(wt * br(q / A * ds, bonded)[0] / fs for wt, (fs, ds), br in zip((1 - t, t), sc, refs))

    blend = lambda name: sum(wt * float(g[name][k]) / s[1] for wt, k, s in zip((1 - t, t), (k0, k1), sc)) * A
    # the blend holds up to the smaller normalised end of the two radii (no extrapolation)
    top = min(min(g[f"radius_{k:03d}/{b}/approach"][-1] for b in ("loading", "retraction")) / s[1]
              for k, s in zip((k0, k1), sc)) * A
    return f, blend("jump_in_approach"), blend("pull_off_approach"), F, top


def main():
    a = table_comparison_args("midpoints", "keep the midpoint table here")
    spec = yaml.safe_load(open(a.spec))
    with h5py.File(a.table, "r") as t:
        for p in spec["pairs"]:
            r = t["pairs"][p["name"]]["radius"][()]
            p["radius_nm"] = {"min": float(math.sqrt(r[0] * r[1])), "max": float(math.sqrt(r[-2] * r[-1])), "count": len(r) - 1}
    lines = ["| pair | interval R\\* [nm] | midpoint [nm] | max ΔF/πwR\\* (loading, retraction) | max ΔF/max(πwR\\*, abs F) | "
             "jump-in δ direct / interpolated [nm] | "
             "pull-off δ direct / interpolated [nm] |", "|---|---|---|---|---|---|---|"]
    worst = worst_rel = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        out = second_table(a, spec, tmp, "mid")
        with h5py.File(a.table, "r") as t, h5py.File(out, "r") as m:
            for p in spec["pairs"]:
                g, gm = t["pairs"][p["name"]], m["pairs"][p["name"]]
                radii = g["radius"][()]
                for k in range(len(radii) - 1):
                    R = float(gm["radius"][k])
                    f, jin, poff, Fs, top = interpolated(g, k, k + 1, R)
                    d_in, d_off = float(gm["jump_in_approach"][k]), float(gm["pull_off_approach"][k])
                    zone = (min(jin, poff, d_in, d_off) - 0.01, max(jin, poff, d_in, d_off) + 0.01)
                    errs, rels = [], []
                    for br in ("loading", "retraction"):
                        x = gm[f"radius_{k:03d}/{br}/approach"][()]
                        y = gm[f"radius_{k:03d}/{br}/force"][()]
                        e = r_ = 0.0
                        for q, fy in zip(x, y):
                            if zone[0] <= q <= zone[1] or q < x[0] + 0.05 or q > top:
                                continue
                            # in contact the DEM follows the retraction branch, separated the loading one
                            d = abs(f(q, q > zone[1]) - fy)
                            e = max(e, d / Fs)
                            r_ = max(r_, d / max(Fs, abs(fy)))
                        errs.append(e)
                        rels.append(r_)
                    worst = max(worst, *errs)
                    worst_rel = max(worst_rel, *rels)
                    lines.append(f"| {p['name']} | {radii[k]:.4g}–{radii[k + 1]:.4g} | {R:.4g} | {errs[0]:.4f}, {errs[1]:.4f} | "
                                 f"{rels[0]:.4f}, {rels[1]:.4f} | "
                                 f"{d_in:.4f} / {jin:.4f} | {d_off:.4f} / {poff:.4f} |")
    lines.append(f"\nLargest force difference: {worst:.4f} πwR\\*, {worst_rel:.4f} of max(πwR\\*, abs F) (criterion 0.01); "
                 "the jump zone (both runs' and the blend's jump points ± 0.01 nm) left out.")
    emit(lines, a.out)


if __name__ == "__main__":
    sys.exit(main())
