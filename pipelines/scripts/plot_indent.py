#!/usr/bin/python3
"""Plots of one `madem-dem indent` run: load-depth curve and energy budget (PNG).

usage: plot_indent.py OUTPUT_DIR      (reads load_curve.csv and energy.csv written there)
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, data = rows[0], rows[1:]
    return {h: [row[i] for row in data] for i, h in enumerate(header)}


def main(out_dir: Path) -> int:
    curve = read(out_dir / "load_curve.csv")
    energy = read(out_dir / "energy.csv")
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    cycles = sorted(set(curve["cycle"]), key=int)
    for c in cycles:
        idx = [i for i, v in enumerate(curve["cycle"]) if v == c]
        ax.plot([float(curve["depth_nm"][i]) for i in idx], [float(curve["load_nN"][i]) for i in idx],
                label=f"cycle {c}")
    ax.set_xlabel("depth (nm)")
    ax.set_ylabel("load (nN)")
    ax.set_title("Load–depth curve")
    ax.axhline(0.0, color="0.7", lw=0.8)
    if len(cycles) > 1:
        ax.legend()
    fig.tight_layout()
    fig.savefig(out_dir / "load_curve.png", dpi=150)

    t = [float(v) for v in energy["time_ns"]]
    to_keV = 6.241509e-3  # 1 aJ = 6.2415 eV
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for key, label in [("sliding_dissipated", "sliding plastic"), ("rolling_dissipated", "rolling plastic"),
                       ("twisting_dissipated", "twisting plastic"), ("hysteresis_dissipated", "normal hysteresis"),
                       ("sliding_stored", "sliding elastic"), ("rolling_stored", "rolling elastic"),
                       ("twisting_stored", "twisting elastic"), ("kinetic_translational", "kinetic"),
                       ("indenter_work", "indenter work")]:
        ax.plot(t, [float(v) * to_keV for v in energy[key]], label=label)
    normal = [float(v) for v in energy["normal_stored"]]
    ax.plot(t, [(v - normal[0]) * to_keV for v in normal], label="normal elastic (change)")
    ax.set_xlabel("time (ns)")
    ax.set_ylabel("energy (keV)")
    ax.set_title("Energy budget")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out_dir / "energy.png", dpi=150)
    print(f"wrote {out_dir / 'load_curve.png'} and {out_dir / 'energy.png'}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(Path(sys.argv[1])))
