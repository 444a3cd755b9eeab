#!/usr/bin/python3
"""Figures, table validation and the report of a campaign (pipelines/Snakefile).

usage: campaign_plots.py FIGURE --campaign OUT/campaign.json --out OUT --png FILE
       campaign_plots.py report --campaign OUT/campaign.json --out OUT      (Markdown on stdout)
       campaign_plots.py validate-table TABLE.h5
FIGURE: fig1b fig2a fig2b fig3 fig4 fig5 packing_fraction sensitivity
Reads the HDF5 outputs of madem-dem (indent.h5, packings) and contact tables; units as stored.
"""
import argparse
import json
import math
import sys
from pathlib import Path

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow"))
import campaign as C  # noqa: E402

TO_KEV = 6.241509e-3  # 1 aJ = 6.2415 eV


# ------------------------------------------------------------------ reading results
def indent_files(run_dir):
    """indent.h5 of a run (one location) or of each location (location_NN/)."""
    d = Path(run_dir)
    if (d / "indent.h5").exists():
        return [d / "indent.h5"]
    return sorted(d.glob("location_*/indent.h5"))


def curves(h5file):
    """[(cycle, depth, load)] per cycle."""
    out = []
    with h5py.File(h5file, "r") as f:
        for name in sorted(f["load_curve"]):
            g = f["load_curve"][name]
            out.append((int(name.split("_")[1]), g["depth"][()], g["load"][()]))
    return out


def cycles(h5file):
    with h5py.File(h5file, "r") as f:
        g = f["cycles"]
        return {k: g[k][()] for k in ("max_depth", "max_load", "residual_depth", "release_depth")}


def spot_results(run_dir):
    """One dict per location of a run (cycle 1 unless noted): depths, loads at the measure depths,
    energies, the spot (particle, first touched, others in the footprint at the maximum depth)."""
    out = []
    for h5 in indent_files(run_dir):
        with h5py.File(h5, "r") as f:
            g = f["cycles"]
            depths = [float(x) for x in f["measure_depths"][()]] if "measure_depths" in f else []
            loads = g["loads_at_depths"][()].reshape(len(g["max_depth"][()]), -1) if depths else None
            out.append(dict(
                max_depth=g["max_depth"][()], residual=g["residual_depth"][()], max_load=g["max_load"][()],
                dissipated=g["dissipated"][()] if "dissipated" in g else None,
                work=g["indenter_work"][()] if "indenter_work" in g else None,
                loads={d: loads[:, k] for k, d in enumerate(depths)} if depths else {},
                particle=int(f.attrs["particle_id"]),
                first_touched=int(f.attrs["first_touched_particle_id"]) if "first_touched_particle_id" in f.attrs else None,
                footprint=[int(x) for x in f["footprint_particles_at_max_depth"][()]]
                if "footprint_particles_at_max_depth" in f else []))
    return out


def spread(values):
    """(n, min, median, max, mean, sd) of the finite values."""
    v = np.array([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if v.size == 0:
        return (0, math.nan, math.nan, math.nan, math.nan, math.nan)
    return (v.size, v.min(), float(np.median(v)), v.max(), v.mean(), v.std(ddof=1) if v.size > 1 else 0.0)


def spread_text(values, unit, digits=2):
    n, lo, med, hi, mean, sd = spread(values)
    if n == 0:
        return "—"
    f = f"{{:.{digits}f}}"
    return (f"median {f.format(med)} {unit} (range {f.format(lo)}–{f.format(hi)}, mean {f.format(mean)} ± "
            f"{f.format(sd)}, n = {n})")


def energy(h5file):
    with h5py.File(h5file, "r") as f:
        return {k: f["energy"][k][()] for k in f["energy"]}


def snapshots(h5file):
    with h5py.File(h5file, "r") as f:
        g = f["snapshots"]
        return [dict(index=int(i), reason=int(r), depth=d, load=l)
                for i, r, d, l in zip(g["index"][()], g["reason"][()], g["depth"][()], g["load"][()])]


def read_vtk(path):
    """Our legacy VTK PolyData snapshot: points, line connectivity, named point and cell arrays."""
    lines = Path(path).read_text().split("\n")
    k, points, conn, pdata, cdata, mode, n_vert = 0, None, None, {}, {}, None, 0
    while k < len(lines):
        w = lines[k].split()
        if not w:
            k += 1
            continue
        if w[0] == "POINTS":
            n = int(w[1])
            points = np.array([[float(v) for v in lines[k + 1 + i].split()] for i in range(n)])
            k += n + 1
        elif w[0] == "VERTICES":
            n_vert = int(w[1])
            k += n_vert + 1
        elif w[0] == "LINES":
            n = int(w[1])
            conn = np.array([[int(v) for v in lines[k + 1 + i].split()[1:]] for i in range(n)], dtype=int).reshape(-1, 2)
            k += n + 1
        elif w[0] in ("POINT_DATA", "CELL_DATA"):
            mode, count = (pdata if w[0] == "POINT_DATA" else cdata), int(w[1])
            k += 1
        elif w[0] == "SCALARS":
            vals = np.array([float(lines[k + 2 + i]) for i in range(count)])
            mode[w[1]] = vals
            k += count + 2
        elif w[0] == "VECTORS":
            k += count + 1
        else:
            k += 1
    cell = {name: v[n_vert:] for name, v in cdata.items()}  # line cells follow the vertex cells
    return points, conn, pdata, cell


# ------------------------------------------------------------------ figures
def fig1b(cfg, out, png):
    h5 = indent_files(out / "indents" / "fig1b")[0]
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    for _, d, l in curves(h5):
        ax.plot(d, l, color="C0")
    names = ["before yield", "inflection", "maximum", "withdrawn"]
    for i, s in enumerate(snapshots(h5)[:4]):
        ax.plot(s["depth"], s["load"], "o", color="C3")
        ax.annotate(f"{i + 1}: {names[i] if i < 4 else ''}", (s["depth"], s["load"]), textcoords="offset points",
                    xytext=(6, -10), fontsize=8)
    r = cfg["reference"]
    ax.set(xlabel="depth (nm)", ylabel="load (nN)",
           title=f"Fig. 1b: μs = {r['mu']}, w = {r['w']} w0, {cfg['indent']['velocity_m_per_s']} m/s")
    ax.axhline(0, color="0.7", lw=0.8)
    fig.tight_layout()
    fig.savefig(png, dpi=150)


def fig2a(cfg, out, png):
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    for k, h5 in enumerate(indent_files(out / "indents" / "fig2a")):
        c = curves(h5)[0]
        with h5py.File(h5, "r") as f:
            pid = int(f.attrs["particle_id"])
        ax.plot(c[1], c[2], label=f"spot {k + 1} (particle {pid}): {cycles(h5)['max_depth'][0]:.1f} nm")
    ax.set(xlabel="depth (nm)", ylabel="load (nN)", title="Fig. 2a: first-touch spots on one packing")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=150)


def fig2b(cfg, out, png):
    h5 = indent_files(out / "indents" / "fig2b")[0]
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    for c, d, l in curves(h5):
        ax.plot(d, l, label=f"cycle {c}")
    ax.set(xlabel="depth (nm)", ylabel="load (nN)", title="Fig. 2b: repeated indents at one location")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=150)


def fig3(cfg, out, png):
    e = energy(indent_files(out / "indents" / "fig2b")[0])
    t = e["time"]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for key, label in [("sliding_dissipated", "sliding plastic"), ("twisting_dissipated", "twisting plastic"),
                       ("rolling_dissipated", "rolling plastic"), ("sliding_stored", "sliding elastic"),
                       ("twisting_stored", "twisting elastic"), ("rolling_stored", "rolling elastic"),
                       ("hysteresis_dissipated", "normal hysteresis")]:
        ax.plot(t, e[key] * TO_KEV, label=label)
    ax.plot(t, (e["normal_stored"] - e["normal_stored"][0]) * TO_KEV, label="normal elastic (change)")
    ax.plot(t, (e["kinetic_translational"] + e["kinetic_rotational"]) * TO_KEV, label="kinetic")
    ax.set(xlabel="time (ns)", ylabel="energy (keV)", title="Fig. 3: energy over the repeated cycles")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(png, dpi=150)


def fig4(cfg, out, png):
    """Normal and sliding force chains under the indenter (slab through its axis, x–z view)."""
    run = out / "indents" / "fig1b"
    h5 = indent_files(run)[0]
    with h5py.File(h5, "r") as f:
        x_ind, y_ind = f.attrs["indenter_x_nm"], f.attrs["indenter_y_nm"]
        lx, ly = f.attrs["box_x_nm"], f.attrs["box_y_nm"]
    snaps = snapshots(h5)[:3]
    fig, axes = plt.subplots(2, len(snaps), figsize=(4.2 * len(snaps), 7.5), squeeze=False)
    for col, s in enumerate(snaps):
        pts, conn, pdata, cell = read_vtk(run / "snapshots" / f"snapshot_{s['index']:04d}.vtk")
        fn, fs = cell["normal_force_nN"], cell["sliding_force_nN"]
        top = pts[:, 2].max()
        dx = pts[:, 0] - x_ind - lx * np.round((pts[:, 0] - x_ind) / lx)  # minimum image around the axis
        dy = pts[:, 1] - y_ind - ly * np.round((pts[:, 1] - y_ind) / ly)
        near = (np.abs(dy) < 15.0) & (np.abs(dx) < 60.0) & (top - pts[:, 2] < 80.0)
        for row, (values, title) in enumerate([(fn, "normal f_n (red repulsive, blue attractive)"),
                                               (fs, "sliding |f_s|")]):
            ax = axes[row][col]
            ax.scatter(dx[near], pts[near, 2], s=4, color="0.75")
            scale = max(np.abs(values).max(), 1e-12)
            for (a, b), v in zip(conn, values):
                if not (near[a] and near[b]) or abs(dx[a] - dx[b]) > 40:
                    continue
                color = ("C3" if v > 0 else "C0") if row == 0 else "C2"
                ax.plot(dx[[a, b]], pts[[a, b], 2], color=color, lw=0.3 + 3.0 * abs(v) / scale)
            ax.set_aspect("equal")
            ax.set_title(f"snapshot {s['index']}: depth {s['depth']:.1f} nm, {s['load']:.0f} nN\n{title}", fontsize=8)
            ax.set(xlabel="x − x_indenter (nm)", ylabel="z (nm)")
    fig.suptitle("Fig. 4: force chains under the indenter (VTK files in indents/fig1b/snapshots/)")
    fig.tight_layout()
    fig.savefig(png, dpi=130)


def fig5(cfg, out, png):
    panels = []
    for scan, key, fixed_key in (("mu_scan", "mu", "w"), ("w_scan", "w", "mu")):
        for fixed in cfg["fig5"][scan][fixed_key]:
            panels.append((scan, key, fixed_key, fixed))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.3 * len(panels), 4.0), squeeze=False)
    for ax, (scan, key, fixed_key, fixed) in zip(axes[0], panels):
        for v in cfg["fig5"][scan]["values"]:
            w, mu = (fixed, v) if scan == "mu_scan" else (v, fixed)
            name = f"depth_{C.run_name(w, mu)}"
            c = curves(indent_files(out / "indents" / name)[0])[0]
            ax.plot(c[1], c[2], label=f"{'μs' if key == 'mu' else 'w/w0'} = {v:g}")
        ax.set(xlabel="depth (nm)", ylabel="load (nN)",
               title=f"{'w/w0' if fixed_key == 'w' else 'μs'} = {fixed:g}")
        ax.legend(fontsize=7)
    fig.suptitle("Fig. 5: depth-controlled indents to the Fig. 1b depth")
    fig.tight_layout()
    fig.savefig(png, dpi=130)


def packing_fraction_data(cfg, out):
    rows = []
    for w in cfg["packing_fraction_scan"]["w"]:
        p = out / "packings" / f"{C.packing_name(w)}.h5"
        with h5py.File(p, "r") as f:
            st = f["statistics"].attrs
            rows.append((w, float(st["packing_fraction"]), float(st["coordination"])))
    return rows


def packing_fraction(cfg, out, png):
    rows = packing_fraction_data(cfg, out)
    fig, ax = plt.subplots(figsize=(5.0, 3.8))
    ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-")
    ax.axhline(cfg["paper"]["random_close_packing"], color="0.6", ls="--", label="random close packing")
    ax.set_xscale("log")
    ax.set(xlabel="w / w0", ylabel="packing fraction", title="Packing fraction vs w (relaxed without friction)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=150)


def sensitivity_data(cfg, out):
    def depth(key, v):
        return cycles(indent_files(out / "indents" / C.sensitivity_run(cfg, key, v))[0])["max_depth"][0]

    return ([(r, depth("radius_nm", r)) for r in cfg["sensitivity"]["radius_nm"]],
            [(v, depth("velocity_m_per_s", v)) for v in cfg["sensitivity"]["velocity_m_per_s"]])


def law_sensitivity_data(cfg, out):
    """[(variant, spot results)] for the baseline (Fig. 2a) and each contact-law variant."""
    rows = [("baseline", spot_results(out / "indents" / "fig2a"))]
    for name in cfg["sensitivity"].get("contacts", {}):
        rows.append((name, spot_results(out / "indents" / f"law_{name}")))
    return rows


def sensitivity(cfg, out, png):
    rad, vel = sensitivity_data(cfg, out)
    laws = law_sensitivity_data(cfg, out)
    fig, axes = plt.subplots(1, 3, figsize=(13.5, 3.8))
    for k, (name, spots) in enumerate(laws):
        d = [s["max_depth"][0] for s in spots]
        axes[2].plot([k] * len(d), d, "o", color="0.6", ms=3)
        axes[2].plot([k], [np.median(d)], "s", color="C3")
    axes[2].set_xticks(range(len(laws)), [n for n, _ in laws], rotation=30, fontsize=7)
    axes[2].set(ylabel=f"depth at {cfg['indent']['max_load_nN']:g} nN (nm)", title="contact-law variants (spots, median)")
    axes[0].plot(*zip(*rad), "o-")
    axes[0].set(xlabel="indenter radius (nm)", ylabel=f"depth at {cfg['indent']['max_load_nN']:g} nN (nm)")
    axes[1].plot(*zip(*vel), "o-")
    axes[1].set_xscale("log")
    axes[1].set(xlabel="velocity (m/s)", ylabel=f"depth at {cfg['indent']['max_load_nN']:g} nN (nm)")
    fig.suptitle("Indenter radius and velocity sensitivity")
    fig.tight_layout()
    fig.savefig(png, dpi=150)


# ------------------------------------------------------------------ table validation
# Maugis–Dugdale load-controlled pull-off −P̄c(λ) (P̄ = P/πwR), computed table of
# ../shared/reference (fe_contact_notes.md): the independent reference of the check.
MD_LAMBDA = [0.01, 0.1, 0.3, 0.5, 1, 2, 5, 10]
MD_PULL_OFF = [1.998, 1.951, 1.816, 1.718, 1.601, 1.535, 1.506, 1.502]


def validate_table(path):
    """Per pair and radius: the retraction minimum (load-controlled pull-off) against
    Maugis–Dugdale at the table's λ within 10 % (the LJ and Dugdale cohesive laws differ by 4–6 %,
    finite z0/R adds 1–2 %; silica FE tables: up to 3.8 % (1 w0), 6.6 % (7 w0), 7.5 % (11 w0)), inside the DMT–JKR
    bounds, and repulsion at the largest approach."""
    bad = 0
    with h5py.File(path, "r") as f:
        for pair in f["pairs"]:
            g = f["pairs"][pair]
            w = float(g.attrs["work_of_adhesion_J_per_m2"])  # J/m² = nN/nm
            radii, lam = g["radius"][()], g["maugis_parameter"][()]
            for k, R in enumerate(radii):
                r = g[f"radius_{k:03d}"]
                f_min = r["retraction"]["force"][()].min() / (math.pi * w * R)
                md = float(np.interp(np.log(lam[k]), np.log(MD_LAMBDA), MD_PULL_OFF))
                err = abs(-f_min - md) / md
                repulsive = r["loading"]["force"][()][np.argmax(r["loading"]["approach"][()])] > 0
                ok = err < 0.10 and 1.45 < -f_min < 2.05 and repulsive
                bad += not ok
                print(f"{pair} R* = {R:7.3f} nm  λ = {lam[k]:6.3f}  pull-off {-f_min:.3f} πwR*  (Maugis–Dugdale {md:.3f}, "
                      f"{100 * err:.1f} %)  {'ok' if ok else 'FAIL'}")
    print(f"{path}: {'valid' if bad == 0 else f'{bad} radius checks failed'}")
    return 0 if bad == 0 else 1


# ------------------------------------------------------------------ report
def verdict(ok):
    return "**pass**" if ok else "**FAIL**"


def report(cfg, out):
    """Each paper quantity with the campaign's value and spread, and a pass/fail against a band
    stated in the campaign (`paper:`); a band missed is said so."""
    paper = cfg["paper"]
    load = cfg["indent"]["max_load_nN"]
    band = paper.get("depth_band_nm", [6.0, 14.0])
    ref = indent_files(out / "indents" / "fig1b")[0]
    fig1b_spot = spot_results(out / "indents" / "fig1b")[0]
    spots = spot_results(out / "indents" / "fig2a")
    depths = [s["max_depth"][0] for s in spots]
    rep = cycles(indent_files(out / "indents" / "fig2b")[0])
    e = energy(indent_files(out / "indents" / "fig2b")[0])
    diss = {k: e[k][-1] for k in ("sliding_dissipated", "rolling_dissipated", "twisting_dissipated",
                                   "hysteresis_dissipated", "contact_damping_dissipated", "global_damping_dissipated")}
    total = sum(diss.values())
    dominant = max(diss, key=diss.get)
    kinetic_max = float(np.max(e["kinetic_translational"] + e["kinetic_rotational"]))
    work = float(e["indenter_work"][-1])
    imbalance = e["kinetic_translational"][-1] + e["kinetic_rotational"][-1] + sum(
        e[k][-1] for k in ("normal_stored", "sliding_stored", "rolling_stored", "twisting_stored")) + total - \
        e["initial_content"][-1] - e["indenter_work"][-1]

    def load_at_depth(name):  # the depth-controlled run's load at its turning point (the Fig. 1b depth)
        return float(cycles(indent_files(out / "indents" / name)[0])["max_load"][0])

    f5 = cfg["fig5"]
    mu_rows = [(w, [(mu, load_at_depth(f"depth_{C.run_name(w, mu)}")) for mu in f5["mu_scan"]["values"]])
               for w in f5["mu_scan"]["w"]]
    w_rows = [(mu, [(w, load_at_depth(f"depth_{C.run_name(w, mu)}")) for w in f5["w_scan"]["values"]])
              for mu in f5["w_scan"]["mu"]]
    phi = packing_fraction_data(cfg, out)
    rad, vel = sensitivity_data(cfg, out)
    seconds = 0.0
    for b in (out / "benchmarks").glob("*.tsv"):
        seconds += float(b.read_text().split("\n")[1].split("\t")[0])

    def rising(rows):
        return all(b[1] >= a[1] for a, b in zip(rows, rows[1:]))

    def ordering(rows):
        return ", ".join(f"{x:g}: {l:.0f} nN" for x, l in rows)

    r = cfg["reference"]
    p = print
    p(f"# Campaign `{cfg['name']}`: results beside the paper\n")
    p(f"Packings of {cfg['packing']['count']} particles in {cfg['packing']['box_x_nm']} × {cfg['packing']['box_y_nm']} nm, "
      f"one per w for every μs (relaxed without friction), indenter R = {cfg['indent']['radius_nm']} nm at "
      f"{cfg['indent']['velocity_m_per_s']} m/s to {load:g} nN, every spot by first touch. Reference μs = {r['mu']}, "
      f"w = {r['w']} w0. Sum of the steps' wall times (Snakemake benchmarks; {cfg.get('threads_per_run', 2)} thread(s) "
      f"per step, steps side by side on the machine's cores): {seconds / 60:.1f} min.\n")
    p("## Against the paper\n")
    p("| paper quantity | this campaign | band | verdict |\n|---|---|---|---|")
    n_spots = len(depths)
    med = spread(depths)[2]
    p(f"| Fig. 1b: maximum depth at {load:g} nN (paper {paper['depth_at_800nN_nm']} nm at 800 nN, 0.1 m/s) | "
      f"over the {n_spots} Fig. 2a spots {spread_text(depths, 'nm')}; the Fig. 1b spot (particle "
      f"{fig1b_spot['particle']}) {fig1b_spot['max_depth'][0]:.2f} nm at {cfg['indent']['velocity_m_per_s']:g} m/s"
      + "".join(f", {d:.2f} nm at {v:g} m/s" for v, d in vel if v != cfg['indent']['velocity_m_per_s'])
      + f" | median in {band[0]:g}–{band[1]:g} nm | "
      f"{verdict(band[0] <= med <= band[1])} |")
    lo, hi = paper["location_depths_nm"]
    p(f"| Fig. 2a: depth range over spots (paper {lo}–{hi} nm; experiment {paper['experiment_depths_nm'][0]}–"
      f"{paper['experiment_depths_nm'][1]} nm) | {min(depths):.2f}–{max(depths):.2f} nm over {n_spots} spots | "
      f"overlaps {lo}–{hi} nm | {verdict(min(depths) <= hi and max(depths) >= lo)} |")
    res = list(rep["residual_depth"])
    inc = [b - a for a, b in zip(res, res[1:])]
    ratio = paper.get("repeat_ratio", 3.0)
    ok2b = len(inc) > 0 and all(res[0] >= ratio * abs(d) for d in inc)
    p(f"| Fig. 2b: repeated indents at the Fig. 1b spot, plastic first then nearly elastic | residual depths "
      + ", ".join(f"{x:.2f}" for x in res) + " nm; increments " + ", ".join(f"{d:+.2f}" for d in inc)
      + f" nm | first residual ≥ {ratio:g} × each later increment | {verdict(ok2b)} |")
    kin = paper.get("kinetic_fraction_max", 0.05)
    ok3 = dominant == "sliding_dissipated" and kinetic_max < kin * work
    p(f"| Fig. 3: sliding friction dissipates most; kinetic energy small | {dominant.replace('_dissipated', '')} "
      f"{100 * diss[dominant] / max(total, 1e-30):.0f} % of {total * TO_KEV:.2f} keV dissipated; kinetic at most "
      f"{100 * kinetic_max / max(work, 1e-30):.2f} % of the work | sliding largest, kinetic < {100 * kin:g} % | "
      f"{verdict(ok3)} |")
    for w, rows in mu_rows:
        p(f"| Fig. 5a: load at the Fig. 1b depth rises with μs (w = {w:g} w0) | {ordering(rows)} | rising | "
          f"{verdict(rising(rows))} |")
    for mu, rows in w_rows:
        required = abs(mu - r["mu"]) < 1e-12
        p(f"| Fig. 5c: load at the Fig. 1b depth vs w/w0 (μs = {mu:g}) | {ordering(rows)} | "
          + ("rising" if required else "(paper: rises with w with friction; no band at μs = 0)") + " | "
          + (verdict(rising(rows)) if required else ("rising" if rising(rows) else "not monotone")) + " |")
    rcp = paper["random_close_packing"]
    okphi = all(x >= rcp for _, x, _ in phi) and rising([(w, x) for w, x, _ in phi])
    p("| packing fraction vs w/w0 | " + ", ".join(f"{w:g}: {x:.3f}" for w, x, _ in phi)
      + f" | ≥ {rcp} and rising with w | {verdict(okphi)} |")
    p(f"| energy budget over the repeated indents | imbalance {imbalance:.3g} aJ of {work:.4g} aJ input "
      f"({100 * abs(imbalance) / max(work, 1e-30):.3f} %) | ≤ 0.05 % | {verdict(abs(imbalance) <= 5e-4 * work)} |")
    p("")
    p(f"## Spread over the Fig. 2a spots (cycle 1, {n_spots} spots)\n")
    p("| measure | spread |\n|---|---|")
    p(f"| maximum depth | {spread_text(depths, 'nm')} |")
    p(f"| residual depth | {spread_text([s['residual'][0] for s in spots], 'nm')} |")
    for d in (spots[0]["loads"] if spots else {}):
        p(f"| load at {d:g} nm | {spread_text([s['loads'][d][0] for s in spots], 'nN', 0)} |")
    if spots and spots[0]["dissipated"] is not None:
        p(f"| dissipated energy | {spread_text([s['dissipated'][0] for s in spots], 'aJ', 0)} |")
    flagged = [(k + 1, s) for k, s in enumerate(spots) if s["footprint"]]
    p(f"| spots with a second particle in the tip's footprint at the maximum depth | {len(flagged)} of {n_spots}"
      + ("".join(f"; spot {k} (particle {s['particle']}): {' '.join(map(str, s['footprint']))}" for k, s in flagged))
      + " |")
    p("")
    p("## Sensitivity to the contact-law assumptions (same spots)\n")
    p("Rolling (SDS, μr and k_roll = 20 nN/nm, LAMMPS `rolling sds` after Luding 2008) and twisting (Marshall 2009)"
      " are assumptions of this toolchain, not taken from the paper; the variants below change one of them over"
      " the Fig. 2a spots.\n")
    laws = law_sensitivity_data(cfg, out)
    depths_keys = list(spots[0]["loads"]) if spots else []
    p("| variant | change | median max depth (nm) | " + " | ".join(f"mean load at {d:g} nm (nN)" for d in depths_keys)
      + " |\n|---|---|---|" + "---|" * len(depths_keys))
    for name, ss in laws:
        change = json.dumps(cfg["sensitivity"].get("contacts", {}).get(name, {})) if name != "baseline" else "—"
        loads = []
        for d in depths_keys:
            v = [s["loads"][d][0] for s in ss if d in s["loads"]]
            v = [x for x in v if np.isfinite(x)]
            loads.append(f"{np.mean(v):.0f}" if v else "—")
        p(f"| {name} | `{change}` | {spread([s['max_depth'][0] for s in ss])[2]:.2f} | " + " | ".join(loads) + " |")
    p("")
    p("## Indenter radius and velocity (the Fig. 1b spot)\n")
    p("| quantity | this campaign |\n|---|---|")
    p("| depth vs indenter radius | " + ", ".join(f"{x:g} nm: {d:.2f}" for x, d in rad) + " nm |")
    p("| depth vs velocity | " + ", ".join(f"{x:g} m/s: {d:.2f}" for x, d in vel) + " nm |")
    p("")
    for f in ["fig1b", "fig2a", "fig2b", "fig3", "fig4", "fig5", "packing_fraction", "sensitivity"]:
        p(f"![{f}](figures/{f}.png)\n")
    p("Provenance: every packing and `indent.h5` carries the program version, git commit, the resolved "
      "run configuration and the SHA-256 of its table and packing; run files are in `runs/`, logs in `logs/`.\n")
    p("| git commit of madem-dem | outputs | first written (UTC) | last written (UTC) |\n|---|---|---|---|")
    for commit, files in provenance_by_commit(out).items():
        times = sorted(t for _, t in files)
        p(f"| `{commit}` | {len(files)} ({', '.join(sorted({kind for kind, _ in files}))}) | {times[0]} | {times[-1]} |")
    return 0


def provenance_by_commit(out):
    """{git commit: [(kind, created_utc)]} over the campaign's packings and indent results."""
    found = {}
    for kind, pattern in (("packing", "packings/*.h5"), ("indent", "indents/*/indent.h5"),
                          ("indent", "indents/*/location_*/indent.h5")):
        for path in sorted(out.glob(pattern)):
            with h5py.File(path, "r") as f:
                commit, created = (text(f.attrs[k]) for k in ("git_commit", "created_utc"))
            found.setdefault(commit, []).append((kind, created))
    return found


def text(attribute):
    """An HDF5 string attribute as str (h5py gives bytes or str)."""
    return attribute.decode() if isinstance(attribute, bytes) else str(attribute)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what")
    ap.add_argument("table", nargs="?")
    ap.add_argument("--campaign")
    ap.add_argument("--out")
    ap.add_argument("--png")
    a = ap.parse_args()
    if a.what == "validate-table":
        return validate_table(a.table)
    cfg = json.loads(Path(a.campaign).read_text())
    out = Path(a.out)
    if a.what == "report":
        return report(cfg, out)
    figures = {"fig1b": fig1b, "fig2a": fig2a, "fig2b": fig2b, "fig3": fig3, "fig4": fig4, "fig5": fig5,
               "packing_fraction": packing_fraction, "sensitivity": sensitivity}
    Path(a.png).parent.mkdir(parents=True, exist_ok=True)
    figures[a.what](cfg, out, a.png)
    print(f"wrote {a.png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
