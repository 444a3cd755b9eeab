#!/usr/bin/python3
"""Where the finite-strain FE departs from small-strain contact theory at the silica conditions:
for each pair of an FE table (first, middle and last radius), the retraction-branch force at
δ/R* = 0.02 … 0.8 beside Hertz + adhesion (DMT: Hertz at F + 2πwR) and JKR at the same δ.

usage: fe_contact/studies/large_deformation.py tables/silica_fe_w7.h5 [--out FILE]
"""
import argparse, math, sys
import h5py, numpy as np

def jkr_force(d, R, E, w):
    # δ = a²/R − √(2πwa/E*), F = 4E*a³/(3R) − √(8πwE*a³): solve δ(a) = d for a on the stable branch
    lo, hi = (0.5 * math.pi * w * R * R / E) ** (1 / 3) * 0.9, 10 * R  # a above the δ-minimum
    f = lambda a: a * a / R - math.sqrt(2 * math.pi * w * a / E) - d
    if f(lo) > 0: return float("nan")
    for _ in range(200):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if f(m) < 0 else (lo, m)
    a = 0.5 * (lo + hi)
    return 4 * E * a ** 3 / (3 * R) - math.sqrt(8 * math.pi * w * E * a ** 3)

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("table")
    ap.add_argument("--out")
    a = ap.parse_args()
    lines = []
    with h5py.File(a.table, "r") as f:
        for name, g in f["pairs"].items():
            E, w = g.attrs["effective_modulus_GPa"], g.attrs["work_of_adhesion_J_per_m2"]
            radii = g["radius"][:]
            lines += [f"\n**{name}** (E* = {E:.4g} GPa, w = {w:.4g} J/m²)\n",
                      "| R* [nm] | δ/R* | a/R* (FE) | F_FE [nN] | F_DMT [nN] | F_JKR [nN] | FE/DMT | FE/JKR |",
                      "|---|---|---|---|---|---|---|---|"]
            for k in sorted({0, len(radii) // 2, len(radii) - 1}):
                r = g[f"radius_{k:03d}/retraction"]
                d, F, cr = r["approach"][:], r["force"][:], r["contact_radius"][:]
                R = radii[k]
                for x in (0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8):
                    if x * R > d[-1]: break
                    ffe = np.interp(x * R, d, F)
                    fdmt = 4 / 3 * E * math.sqrt(R) * (x * R) ** 1.5 - 2 * math.pi * w * R
                    fjkr = jkr_force(x * R, R, E, w)
                    lines.append(f"| {R:.3g} | {x} | {np.interp(x * R, d, cr) / R:.3f} | {ffe:.4g} | {fdmt:.4g} | {fjkr:.4g} | "
                                 f"{ffe / fdmt:.3f} | {ffe / fjkr:.3f} |")
    text = "\n".join(lines)
    print(text)
    if a.out: open(a.out, "w").write(text + "\n")

if __name__ == "__main__":
    sys.exit(main())
