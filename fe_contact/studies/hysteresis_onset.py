#!/usr/bin/python3
"""Where does the FE's adhesive hysteresis set in, and is that numerical? One silica pair
(E* = 37.07 GPa) near the onset at w = 7 w0, traced with
  - the production controls (surface cells z0/3, path step 0.04, pole step 0.1 z0),
  - a finer mesh (z0/6), smaller path steps (0.01, 0.025 z0), a steeper path control (κ = 32),
  - the small-strain control law (`fe_material: linear_elastic`), on the same mesh,
and, at the same Tabor parameter μ, larger spheres (R*/z0 = 31 → 100 → 300; w scaled as
√(μ³E*²z0³/R*)) — the finite-sphere question. Reports, per case, whether the displacement-
controlled path folds (jump-in and pull-off), the two jump points, the loop width, the
pull-off force, dofs and time. Writes a Markdown table (stdout, and --out FILE).

usage: fe_contact/studies/hysteresis_onset.py BUILD/fe_contact [--np 2] [--out FILE] [--only NAME ...]
"""
import argparse
import math
import os
import sys
import tempfile
import time

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_output import emit, run_fe_contact  # noqa: E402

Z0 = 0.165
E_STAR = 37.07136237  # silica on silica, GPa
W7 = 7 * 0.10962       # J/m²

SPEC = """version: 1
description: "hysteresis onset study: {name}"
adhesion: {{work_of_adhesion_mJ_per_m2: {w_mJ}, work_of_adhesion_scale: 1, equilibrium_gap_nm: {z0}}}
materials:
  silica: {{youngs_modulus_GPa: 72.0, poisson_ratio: 0.17}}
pairs:
  - name: particle-particle
    body1: silica
    body2: silica
    radius_nm: {{min: {R}, max: {R2}, count: 2}}
    max_approach_over_radius: 0.05
    fe_material: {law}
mesh: {{surface_element_over_z0: {h}}}
solver: {{step_arclength: {arc}, max_pole_step_over_z0: {pole}, path_control_kappa: {kappa}}}
"""


def tabor(R, w):
    return (R * w * w / (E_STAR**2 * Z0**3)) ** (1 / 3)


def cases():
    base = dict(law="neo_hookean", h=0.33, arc=0.04, pole=0.1, kappa=4)
    out = []
    for R in (5.074, 6.5):  # no jump in the w7 table at 5.07 (μ = 0.785), a narrow one at 6.5 (μ = 0.85)
        w = W7
        out.append((f"R{R} production", dict(base, R=R, w=w)))
        out.append((f"R{R} mesh z0/6", dict(base, R=R, w=w, h=0.165)))
        out.append((f"R{R} steps /4", dict(base, R=R, w=w, arc=0.01, pole=0.025)))
        out.append((f"R{R} kappa 32", dict(base, R=R, w=w, kappa=32)))
        out.append((f"R{R} small strain", dict(base, R=R, w=w, law="linear_elastic")))
    mu = tabor(5.074, W7)
    for R in (16.5, 49.5):  # R*/z0 = 100, 300 at the same μ
        w = math.sqrt(mu**3 * E_STAR**2 * Z0**3 / R)
        out.append((f"R{R} same mu", dict(base, R=R, w=w)))
    return out


def run(fe, tmp, name, c, n_procs):
    spec = os.path.join(tmp, name.replace(" ", "_").replace("/", "_") + ".yaml")
    table = spec[:-5] + ".h5"
    open(spec, "w").write(SPEC.format(name=name, w_mJ=c["w"] * 1e3, z0=Z0, R=c["R"], R2=c["R"] * 1.0001,
                                      law=c["law"], h=c["h"], arc=c["arc"], pole=c["pole"], kappa=c["kappa"]))
    t0 = time.time()
    run_fe_contact(fe, spec, table, n_procs)
    wall = time.time() - t0
    with h5py.File(table, "r") as f:
        g = f["pairs/particle-particle"]
        k = 0
        r = g[f"radius_{k:03d}"]
        info = r.attrs["convergence_info"]
        info = info.decode() if isinstance(info, bytes) else info
        dofs = int(info.split(" dofs")[0].split()[-1])
        jin = bool(g["jump_in_present"][k])
        poff = bool(g["pull_off_present"][k])
        d_in, d_off = float(g["jump_in_approach"][k]), float(g["pull_off_approach"][k])
        f_po = float(r["retraction/force"][()].min()) / (math.pi * c["w"] * c["R"])
    return dict(name=name, R=c["R"], mu=tabor(c["R"], c["w"]), Rz0=c["R"] / Z0, jump=jin and poff, d_in=d_in,
                d_off=d_off, width=(d_in - d_off) if (jin and poff) else 0.0, f_po=f_po, dofs=dofs, wall=wall)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fe_contact")
    ap.add_argument("--np", type=int, default=2, help="MPI ranks (the two radii of each case in parallel)")
    ap.add_argument("--out")
    ap.add_argument("--only", nargs="*", help="case names to run (default: all)")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, c in cases():
            if a.only and name not in a.only:
                continue
            r = run(a.fe_contact, tmp, name, c, a.np)
            rows.append(r)
            print(f"{name}: jump {r['jump']}, in {r['d_in']:.4f} nm, off {r['d_off']:.4f} nm, width {r['width']:.4f} nm, "
                  f"F_po {r['f_po']:.4f} piwR, {r['dofs']} dofs, {r['wall']:.0f} s", file=sys.stderr)
    lines = ["| case | R\\* [nm] | R\\*/z0 | Tabor μ | jumps | jump-in δ [nm] | pull-off δ [nm] | loop width [nm] | "
             "F_po/πwR\\* | dofs | s |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['name']} | {r['R']:.4g} | {r['Rz0']:.0f} | {r['mu']:.3f} | {'yes' if r['jump'] else 'no'} | "
                     f"{r['d_in']:.4f} | {r['d_off']:.4f} | {r['width']:.4f} | {r['f_po']:.4f} | {r['dofs']} | "
                     f"{r['wall']:.0f} |")
    emit(lines, a.out)


if __name__ == "__main__":
    sys.exit(main())
