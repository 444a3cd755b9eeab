#!/usr/bin/python3
"""Mesh convergence of fe_contact: one silica pair radius (R* = 5 nm, w = 7 w0) traced at several
surface cell sizes h/z0; reports pull-off, forces at fixed approaches, jump points and cost,
each relative to the finest mesh. Writes a Markdown table (stdout, and --out FILE).

usage: fe_contact/studies/mesh_convergence.py BUILD/fe_contact [--sizes 0.66 0.5 0.33 0.25] [--out FILE]
"""
import argparse, os, subprocess, sys, tempfile, time
import h5py, numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_output import emit  # noqa: E402

SPEC = """version: 1
description: "mesh study h = {h} z0"
adhesion: {{work_of_adhesion_mJ_per_m2: 109.62, work_of_adhesion_scale: 7, equilibrium_gap_nm: 0.165}}
materials:
  silica: {{youngs_modulus_GPa: 72.0, poisson_ratio: 0.17}}
pairs:
  - name: particle-particle
    body1: silica
    body2: silica
    radius_nm: {{min: 5.0, max: 5.05, count: 2}}
    max_approach_over_radius: 0.3
mesh: {{surface_element_over_z0: {h}}}
"""

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fe_contact")
    ap.add_argument("--sizes", type=float, nargs="+", default=[0.66, 0.5, 0.33, 0.25])
    ap.add_argument("--out")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for h in a.sizes:
            spec, table = os.path.join(tmp, f"h{h}.yaml"), os.path.join(tmp, f"h{h}.h5")
            open(spec, "w").write(SPEC.format(h=h))
            t0 = time.time()
            subprocess.run([a.fe_contact, "run", spec, "-o", table, "--quiet"], check=True)
            wall = time.time() - t0
            with h5py.File(table, "r") as f:
                g = f["pairs/particle-particle/radius_000"]
                d, F = g["retraction/approach"][:], g["retraction/force"][:]
                info = g.attrs["convergence_info"]
                info = info.decode() if isinstance(info, bytes) else info
                dofs = int(info.split(" dofs")[0].split()[-1])
            rows.append(dict(h=h, dofs=dofs, wall=wall / 2, pull=F.min(),
                             f0=np.interp(0.0, d, F), f05=np.interp(0.5, d, F), f1=np.interp(1.0, d, F)))
    ref = rows[-1] if a.sizes[-1] == min(a.sizes) else min(rows, key=lambda r: r["h"])
    lines = ["| h/z0 | dofs | s per radius | pull-off [nN] | F(δ=0) [nN] | F(δ=0.5 nm) [nN] | F(δ=1 nm) [nN] |",
             "|---|---|---|---|---|---|---|"]
    rel = lambda r, k: f"{r[k]:.4g} ({100 * (r[k] / ref[k] - 1):+.2f} %)"
    for r in rows:
        lines.append(f"| {r['h']} | {r['dofs']} | {r['wall']:.0f} | {rel(r, 'pull')} | {rel(r, 'f0')} | {rel(r, 'f05')} | {rel(r, 'f1')} |")
    emit(lines, a.out)

if __name__ == "__main__":
    sys.exit(main())
