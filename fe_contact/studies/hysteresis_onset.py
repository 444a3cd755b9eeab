#!/usr/bin/python3
"""Where does the FE's adhesive hysteresis set in, and is that numerical? One silica pair
(E* = 37.07 GPa) near the onset at w = 7 w0, traced with
  - the production controls (surface cells z0/3, path step 0.04, pole step 0.1 z0),
  - a finer mesh (z0/6), smaller path steps (0.01, 0.025 z0), a steeper path control (κ = 32),
  - the small-strain control law (`fe_material: linear_elastic`), on the same mesh,
and, at the same Tabor parameter μ, larger spheres (R*/z0 = 31 → 100 → 300; w scaled as
√(μ³E*²z0³/R*)) — the finite-sphere question. Reports, per case, whether the displacement-
controlled path folds (jump-in and pull-off), the two jump points, the loop width, the
pull-off force, dofs and time. Writes a Markdown table (stdout, and --out FILE) and, with
--figure FILE, the force near the onset of every case (both branches) as a PNG.

usage: fe_contact/studies/hysteresis_onset.py BUILD/fe_contact [--np 2] [--out FILE] [--figure PNG] [--only NAME ...]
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
        curves = {b: (r[b + "/approach"][()], r[b + "/force"][()] / (math.pi * c["w"] * c["R"]))
                  for b in ("loading", "retraction")}
    return dict(curves=curves, name=name, R=c["R"], mu=tabor(c["R"], c["w"]), Rz0=c["R"] / Z0, jump=jin and poff, d_in=d_in,
                d_off=d_off, width=(d_in - d_off) if (jin and poff) else 0.0, f_po=f_po, dofs=dofs, wall=wall)


def draw(axis, r, colour, window=None, lw=1.2, label=None):
    """Both branches of case r on axis (loading solid, retraction dashed), within window (δ range)."""
    for b, style in (("loading", "-"), ("retraction", "--")):
        d, f = r["curves"][b]
        if window:
            m = (d >= window[0]) & (d <= window[1])
            d, f = d[m], f[m]
        axis.plot(d, f, style, color=colour, lw=lw, label=label if b == "loading" else None)


def figure(rows, path):
    """F/πwR* against δ near the onset: (a, b) the controls at R* = 5.07 and 6.5 nm (w = 7 w0),
    (c) the same Tabor μ at growing R*/z0; loading solid, retraction dashed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [("R5.074", "R* = 5.07 nm, w = 7 w0 (mu = 0.785): the controls"),
              ("R6.5", "R* = 6.5 nm, w = 7 w0 (mu = 0.853): the controls"),
              ("same", "the same mu = 0.785 at R*/z0 = 31, 100, 300")]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6), constrained_layout=True)
    for ax, (key, title) in zip(axes, panels):
        chosen = [r for r in rows if (r["name"].startswith(key + " ") if key != "same"
                                      else (r["name"] == "R5.074 production" or r["name"].endswith("same mu")))]
        for i, r in enumerate(chosen):
            draw(ax, r, f"C{i}", label=r["name"] if key != "same" else f"R*/z0 = {r['Rz0']:.0f}")
        lo, hi = -0.30, -0.05
        inside = [f[(d >= lo) & (d <= hi)] for r in chosen for d, f in r["curves"].values()]
        inside = [v for v in inside if len(v)]
        ax.set_xlim(lo, hi)
        if inside:
            y0, y1 = min(v.min() for v in inside), max(v.max() for v in inside)
            ax.set_ylim(y0 - 0.05 * (y1 - y0), y1 + 0.05 * (y1 - y0))
        ax.set_xlabel("approach δ [nm]")
        ax.set_ylabel("F / πwR*")
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
        # the loops are thousandths of a nm wide: an inset around the jumps of the chosen cases
        looped = [r for r in chosen if r["jump"]]
        if looped:
            centre = sum(0.5 * (r["d_in"] + r["d_off"]) for r in looped) / len(looped)
            half = max(0.004, 0.6 * (max(r["d_in"] for r in looped) - min(r["d_off"] for r in looped)))
            box = ax.inset_axes([0.08, 0.08, 0.38, 0.38])
            for i, r in enumerate(chosen):
                draw(box, r, f"C{i}", (centre - half, centre + half), lw=1.0)
            box.set_xlim(centre - half, centre + half)
            box.tick_params(labelsize=7)
            box.set_title("the jumps, zoomed", fontsize=7)
            box.grid(alpha=0.3)
    fig.suptitle("Hysteresis onset in the FE (fe_contact/studies/hysteresis_onset.py): loading solid, retraction dashed",
                 fontsize=10)
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fe_contact")
    ap.add_argument("--np", type=int, default=2, help="MPI ranks (the two radii of each case in parallel)")
    ap.add_argument("--out")
    ap.add_argument("--only", nargs="*", help="case names to run (default: all)")
    ap.add_argument("--figure", help="PNG of the force near the onset, every case")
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
    if a.figure:
        figure(rows, a.figure)


if __name__ == "__main__":
    sys.exit(main())
