#!/usr/bin/python3
"""How much of the FE's departure from small-strain contact theory at the silica conditions is
large deformation and how much the finite sphere: one silica pair (R* = 5 nm) at w = 7, 9 and
11 w0, traced to δ = 0.3 R* with the production Neo-Hookean law and with the small-strain
control law (`fe_material: linear_elastic`) on the same mesh. Per w: pull-off force and the
force at δ/R* = 0.1 and 0.2 for both laws — their ratio is the large-deformation share — and,
beside them, JKR at the same δ with the finite sphere's approach offset, F = F_JKR(δ + kF/(E*R)),
k = (1+ν)(3−2ν)(1−ν²)/(4π) (VALIDATION.md, "Large deformation"): what a small-strain finite
sphere would give if JKR held. Writes a Markdown table (stdout, and --out FILE) and, with
--figure FILE, the retraction curves of both laws beside plain JKR and JKR with the offset (PNG).

usage: fe_contact/studies/strain_vs_size.py BUILD/fe_contact [--np 2] [--out FILE] [--figure PNG]
"""
import argparse
import math
import os
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_output import emit, run_fe_contact  # noqa: E402

NU = 0.17
E_STAR = 37.07136237
R = 5.0
SPEC = """version: 1
adhesion: {{work_of_adhesion_mJ_per_m2: 109.62, work_of_adhesion_scale: {scale}, equilibrium_gap_nm: 0.165}}
materials:
  silica: {{youngs_modulus_GPa: 72.0, poisson_ratio: 0.17}}
pairs:
  - name: particle-particle
    body1: silica
    body2: silica
    radius_nm: {{min: {R}, max: {R2}, count: 2}}
    max_approach_over_radius: 0.3
    fe_material: {law}
"""


def jkr_force(d, w):
    lo, hi = (math.pi * w * R * R / (8 * E_STAR)) ** (1 / 3), 10 * R
    f = lambda a: a * a / R - math.sqrt(2 * math.pi * w * a / E_STAR) - d
    for _ in range(200):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if f(m) < 0 else (lo, m)
    a = 0.5 * (lo + hi)
    return 4 * E_STAR * a**3 / (3 * R) - math.sqrt(8 * math.pi * w * E_STAR * a**3)


def jkr_sphere(d, w):
    k = (1 + NU) * (3 - 2 * NU) * (1 - NU * NU) / (4 * math.pi)
    F = jkr_force(d, w)
    for _ in range(100):
        F = jkr_force(d + k * F / (E_STAR * R), w)
    return F


def deviation(d, f, d_ref, f_ref, w):
    """(F − F_ref) / max(πwR*, |F_ref|) at the δ of F (F_ref interpolated linearly)."""
    ref = np.interp(d, d_ref, f_ref)
    return (f - ref) / np.maximum(math.pi * w * R, np.abs(ref))


def figure(curves, path):
    """Per w: F(δ) of the retraction branch, Neo-Hookean and small strain, with plain JKR and JKR
    with the finite-sphere offset; below, each one's difference from the small-strain curve."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, len(curves), figsize=(5 * len(curves), 7), sharex=True, constrained_layout=True)
    for col, (scale, got) in enumerate(sorted(curves.items())):
        w = scale * 0.10962
        top, bottom = axes[0][col], axes[1][col]
        d_le, f_le = got["linear_elastic"]
        grid = np.linspace(0.0, 0.3 * R, 61)
        references = {"JKR": [jkr_force(x, w) for x in grid], "JKR, finite-sphere offset": [jkr_sphere(x, w) for x in grid]}
        for law, style in (("neo_hookean", "-"), ("linear_elastic", "--")):
            d, f = got[law]
            top.plot(d / R, f, style, lw=1.4, label=f"FE {law.replace('_', ' ')}")
            m = d <= 0.3 * R
            bottom.plot(d[m] / R, 100 * deviation(d[m], f[m], d_le, f_le, w), style, lw=1.4,
                        label=f"FE {law.replace('_', ' ')}")
        for (name, f), style in zip(references.items(), (":", "-.")):
            top.plot(grid / R, f, style, color="k", lw=1.0, label=name)
            bottom.plot(grid / R, 100 * deviation(grid, np.array(f), d_le, f_le, w), style, color="k", lw=1.0, label=name)
        top.set_xlim(-0.01, 0.3)
        top.set_ylim(min(f_le.min(), -1.8 * math.pi * w * R) * 1.1, max(f_le[d_le <= 0.3 * R].max(), 10) * 1.1)
        top.set_title(f"R* = {R} nm, w = {scale} w0 (retraction)", fontsize=10)
        top.set_ylabel("F [nN]")
        bottom.set_ylabel("(F − F_small strain) / max(πwR*, |F_small strain|) [%]", fontsize=8)
        bottom.set_xlabel("δ / R*")
        for ax in (top, bottom):
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
    fig.suptitle("Large deformation against the finite sphere (fe_contact/studies/strain_vs_size.py)", fontsize=10)
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fe_contact")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--out")
    ap.add_argument("--figure", help="PNG of the curves")
    a = ap.parse_args()
    curves = {}
    lines = ["| w/w0 | law | F_po/πwR\\* | F(δ=0.1R\\*) [nN] | F(δ=0.2R\\*) [nN] |", "|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for scale in (7, 9, 11):
            w = scale * 0.10962
            got = {}
            for law in ("neo_hookean", "linear_elastic"):
                spec = os.path.join(tmp, f"w{scale}_{law}.yaml")
                table = spec[:-5] + ".h5"
                open(spec, "w").write(SPEC.format(scale=scale, R=R, R2=R * 1.0001, law=law))
                run_fe_contact(a.fe_contact, spec, table, a.np)
                with h5py.File(table, "r") as f:
                    g = f["pairs/particle-particle/radius_000/retraction"]
                    d, F = g["approach"][()], g["force"][()]
                curves.setdefault(scale, {})[law] = (d, F)
                got[law] = (F.min() / (math.pi * w * R), np.interp(0.1 * R, d, F), np.interp(0.2 * R, d, F))
                lines.append(f"| {scale} | {law} | {got[law][0]:.4f} | {got[law][1]:.2f} | {got[law][2]:.2f} |")
            nh, le = got["neo_hookean"], got["linear_elastic"]
            lines.append(f"| {scale} | Neo-Hookean / small strain − 1 | {100 * (nh[0] / le[0] - 1):+.2f} % | "
                         f"{100 * (nh[1] / le[1] - 1):+.2f} % | {100 * (nh[2] / le[2] - 1):+.2f} % |")
            js = (-1.5, jkr_sphere(0.1 * R, w), jkr_sphere(0.2 * R, w))
            lines.append(f"| {scale} | JKR, finite-sphere offset | {js[0]:.4f} | {js[1]:.2f} | {js[2]:.2f} |")
            lines.append(f"| {scale} | small strain / that − 1 | {100 * (le[0] / js[0] - 1):+.2f} % | "
                         f"{100 * (le[1] / js[1] - 1):+.2f} % | {100 * (le[2] / js[2] - 1):+.2f} % |")
            print("\n".join(lines[-5:]), file=sys.stderr)
    emit(lines, a.out)
    if a.figure:
        figure(curves, a.figure)


if __name__ == "__main__":
    sys.exit(main())
