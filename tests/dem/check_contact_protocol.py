#!/usr/bin/env python3
"""The DEM's view of a contact law, through the engine (`madem-dem contact`), against
independent references.

  check_contact_protocol.py tables MADEM_DEM TABLE.h5... WORKDIR
      every pair of every table, at three tabulated radii and one radius between two: the force
      and stored energy the engine applies along approach and retraction against the table
      itself (read here with h5py; monotone cubic Hermite, Steffen 1990, as tables/FORMAT.md
      specifies, written again here); bond formation and breaking at the table's jump points
      (within one step of the drive); the load-controlled pull-off force against the table's
      most tensile retraction force and, for FE tables, between the DMT (−2πwR*) and JKR
      (−1.5πwR*) limits; the energy budget closed.
  check_contact_protocol.py analytic MADEM_DEM WORKDIR
      the analytic `jkr` and `dmt` laws against their closed forms (Johnson eq. 5.3 and DMT), and
      a tangential slide at the turning point against the adhesive Coulomb limit μs|F_n + 2F_po|.

Tolerances are stated where they are asserted. Exit 1 with every failure listed.
"""
import csv
import math
import os
import re
import subprocess
import sys

import h5py
import numpy as np

FAILURES = []


def fail(msg):
    FAILURES.append(msg)
    print("FAIL: " + msg)


# ------------------------------------------------------------------ Steffen interpolation
def steffen_slopes(x, y):
    n = len(x)
    h = np.diff(x)
    s = np.diff(y) / h
    d = np.zeros(n)
    if n == 2:
        d[:] = s[0]
        return d
    for i in range(1, n - 1):
        p = (s[i - 1] * h[i] + s[i] * h[i - 1]) / (h[i - 1] + h[i])
        d[i] = (np.sign(s[i - 1]) + np.sign(s[i])) * min(abs(s[i - 1]), abs(s[i]), 0.5 * abs(p))

    def end(s0, s1, h0, h1):
        p = s0 * (1 + h0 / (h0 + h1)) - s1 * h0 / (h0 + h1)
        if p * s0 <= 0:
            return 0.0
        return 2 * s0 if abs(p) > 2 * abs(s0) else p

    d[0] = end(s[0], s[1], h[0], h[1])
    d[-1] = end(s[-1], s[-2], h[-1], h[-2])
    return d


class Piece:
    """One smooth piece of a branch: force by Steffen's cubic, energy by the cubic Hermite whose
    slope is the force (FORMAT.md, Interpolation)."""

    def __init__(self, x, f, e):
        self.x, self.f, self.e = np.asarray(x), np.asarray(f), np.asarray(e)
        self.d = steffen_slopes(self.x, self.f)

    def __call__(self, q):
        i = int(np.clip(np.searchsorted(self.x, q, side="right") - 1, 0, len(self.x) - 2))
        h = self.x[i + 1] - self.x[i]
        t = (q - self.x[i]) / h
        h00, h10, h01, h11 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2, t**3 - t**2
        f = h00 * self.f[i] + h10 * h * self.d[i] + h01 * self.f[i + 1] + h11 * h * self.d[i + 1]
        e = h00 * self.e[i] + h10 * h * self.f[i] + h01 * self.e[i + 1] + h11 * h * self.f[i + 1]
        return f, e


class Branch:
    def __init__(self, g):
        x, f, e = g["approach"][()], g["force"][()], g["energy"][()]
        dup = [i for i in range(1, len(x)) if x[i] == x[i - 1]]
        self.jump = x[dup[0]] if dup else None
        self.lo = x[0]
        self.hi = x[-1]
        self.pieces = [Piece(x[: dup[0]], f[: dup[0]], e[: dup[0]]), Piece(x[dup[0]:], f[dup[0]:], e[dup[0]:])] if dup \
            else [Piece(x, f, e)]
        self.min_force = float(np.min(f))

    def __call__(self, q, high_side):
        """The piece on the high-δ side of the jump (in contact) or the low-δ side (separated)."""
        if q < self.lo:
            return 0.0, 0.0
        return (self.pieces[-1] if high_side else self.pieces[0])(q)


def branch_of(load, retr):
    """What the engine applies (tables/FORMAT.md, dem/src/contact/normal_law.cpp): a bonded
    contact follows the retraction branch (its contact piece), an unbonded pair the loading
    branch (its separated piece)."""
    return lambda q, bonded: retr(q, True) if bonded else load(q, False)


# ------------------------------------------------------------------ running the engine
CONFIG = """version: 1
{table}
particles: {{density_kg_per_m3: 2200, youngs_modulus_GPa: {E1}, poisson_ratio: {nu1}}}
substrate: {{name: substrate, youngs_modulus_GPa: {Es}, poisson_ratio: {nus}}}
indenter: {{name: indenter, youngs_modulus_GPa: {Ei}, poisson_ratio: {nui}}}
contacts:
  particle_particle: {{normal: {law}, {extra}table_pair: "{pp}", sliding_friction: 0.3}}
  particle_substrate: {{normal: {law}, {extra}table_pair: "{ps}", sliding_friction: 0.3}}
  particle_indenter: {{normal: {law}, {extra}table_pair: "{pi}", sliding_friction: 0.3}}
integration: {{time_step_ps: {dt_ps}}}
contact:
  pair: {pair}
  radius_nm: {R}
  partner_radius_nm: {R2}
  velocity_m_per_s: {v}
  max_approach_nm: {dmax}
  output_every_steps: 1
  output_dir: {out}
"""


def run_contact(dem, workdir, name, more="", **kw):
    """One `madem-dem contact` run of CONFIG (plus `more` lines of its contact section):
    (summary as a dict, curve rows), or (None, None) after a recorded failure."""
    out = os.path.join(workdir, name)
    cfg = os.path.join(workdir, name + ".yaml")
    with open(cfg, "w") as f:
        f.write(CONFIG.format(out=out, **kw) + more)
    r = subprocess.run([dem, "contact", cfg, "--overwrite", "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{name}: madem-dem contact exit {r.returncode}: {r.stderr.strip()}")
        return None, None
    summary = {}
    for line in open(os.path.join(out, "summary.txt")):
        if "=" in line and not line.startswith("#"):
            k, v = line.split("=", 1)
            summary[k.strip()] = v.strip()
    with open(os.path.join(out, "curve.csv")) as f:
        lines = [l for l in f if not l.startswith("#")]
    rows = list(csv.DictReader(lines))
    return summary, rows


def attr(g, k):
    v = g.attrs[k]
    return v.decode() if isinstance(v, bytes) else v


def material_of(g, body):
    E = float(attr(g, body + "_youngs_modulus_GPa"))
    return E, float(attr(g, body + "_poisson_ratio"))


# ------------------------------------------------------------------ tables
def scales(E, w, R):
    K = 4.0 * E / 3.0
    return math.pi * w * R, (math.pi**2 * w**2 * R / K**2) ** (1.0 / 3.0)  # force, approach (Maugis)


def check_run(rows, ref, skip, F_scale, E_scale):
    """ref(q, bonded) -> (F, Π) of the reference; samples with δ in a `skip` interval are left
    out (where the branch changes within a step of the drive)."""
    worst_f = worst_e = 0.0
    worst_at = None
    kept = []
    for r in rows:
        d = float(r["approach_nm"])
        bonded = int(r["bonded"]) == 1
        if any(lo <= d <= hi for lo, hi in skip):
            continue
        kept.append((r, ref(d, bonded)))
    # relative to πwR* (force) and πwR*·δ_s (energy), or to the largest reference value on the
    # drive where that is larger (weak adhesion: the elastic force dominates)
    F_scale = max([F_scale] + [abs(x[1][0]) for x in kept])
    E_scale = max([E_scale] + [abs(x[1][1]) for x in kept])
    for r, (f_ref, e_ref) in kept:
        d = float(r["approach_nm"])
        df = abs(float(r["normal_force_nN"]) - f_ref) / F_scale
        de = abs(float(r["normal_stored_aJ"]) - e_ref) / E_scale
        if df > worst_f:
            worst_f, worst_at = df, (r["phase"], d, float(r["normal_force_nN"]), f_ref)
        worst_e = max(worst_e, de)
    return worst_f, worst_e, worst_at


def check_tables(dem, tables, workdir):
    tol_force = 1e-6  # of max(πwR*, |F|): the engine applies the table's own interpolant (round-off only)
    tol_energy = 1e-6  # of max(πwR*·δ_s, |Π|)
    n_runs = 0
    for path in tables:
        with h5py.File(path, "r") as h:
            if h.attrs.get("format", b"") not in (b"madem-contact-table", "madem-contact-table"):
                continue  # (a packing beside the tables)
            fe = attr(h, "source") == "fe"
            pairs = {}
            for name, g in h["pairs"].items():
                pairs[name] = g
            # materials from the pairs: body1 is the particle; body2 of each pair its partner
            pp, ps, pi = "particle-particle", "particle-substrate", "particle-indenter"
            E1, nu1 = material_of(pairs[pp], "body1")
            Es, nus = material_of(pairs[ps], "body2")
            Ei, nui = material_of(pairs[pi], "body2")
            base = dict(table="table: " + os.path.abspath(path), E1=E1, nu1=nu1, Es=Es, nus=nus, Ei=Ei, nui=nui,
                        law="tabulated", extra="", pp=pp, ps=ps, pi=pi)
            for pname, kind in ((pp, "particle_particle"), (ps, "particle_substrate"), (pi, "particle_indenter")):
                g = pairs[pname]
                E = float(attr(g, "effective_modulus_GPa"))
                w = float(attr(g, "work_of_adhesion_J_per_m2"))
                radii = g["radius"][()]
                n = len(radii)
                picks = sorted({0, n // 2, n - 1})
                cases = [(k, None) for k in picks] + [(n // 2 - 1, n // 2)]
                for k0, k1 in cases:
                    if k1 is None:
                        Rs = float(radii[k0])
                        grp = [g[f"radius_{k0:03d}"]]
                    else:
                        Rs = math.sqrt(float(radii[k0]) * float(radii[k1]))
                        grp = [g[f"radius_{k0:03d}"], g[f"radius_{k1:03d}"]]
                    R = Rs if kind == "particle_substrate" else 2.0 * Rs  # equal spheres / tip R_i = R
                    R2 = 0 if kind == "particle_substrate" else R
                    F_scale, a_scale = scales(E, w, Rs)
                    E_scale = F_scale * a_scale
                    bl = [(Branch(x["loading"]), Branch(x["retraction"])) for x in grp]
                    v, dt_ps = 1.0, 1.0
                    step = v * dt_ps * 1e-3  # nm of drive per step
                    margin = 2.5 * step
                    # the bond forms at jump-in (or, without a jump, at the contact onset the record
                    # marks) and breaks at pull-off; between radii both blended in Maugis' Δ̄
                    ks = [k0] if k1 is None else [k0, k1]
                    rec_in = [float(g["jump_in_approach"][k]) for k in ks]
                    rec_off = [float(g["pull_off_approach"][k]) for k in ks]
                    if k1 is None:
                        load, retr = bl[0]
                        dmax = 0.95 * min(load.hi, retr.hi)
                        jin, poff = rec_in[0], rec_off[0]
                        ref = branch_of(load, retr)
                        skip = [(jin - margin, jin + margin), (poff - margin, poff + margin)]
                    else:
                        # between two radii: linear in R*^(1/3) in Maugis' normalised variables
                        t = (Rs ** (1 / 3) - radii[k0] ** (1 / 3)) / (radii[k1] ** (1 / 3) - radii[k0] ** (1 / 3))
                        sc = [scales(E, w, float(radii[k])) for k in ks]
                        refs = [branch_of(*b) for b in bl]

                        def ref(q, bonded, S=sc, B=refs, T=t, A=a_scale, F=F_scale):
                            out_f = out_e = 0.0
                            for wgt, (fs, ds), br in zip((1 - T, T), S, B):
                                fq, eq = br(q / A * ds, bonded)
                                out_f += wgt * fq / fs
                                out_e += wgt * eq / (fs * ds)
                            return out_f * F, out_e * F * A

                        dmax = 0.95 * min(min(b[0].hi, b[1].hi) / s_[1] for b, s_ in zip(bl, sc)) * a_scale
                        blend = lambda vals: sum(wg * x / s_[1] for wg, x, s_ in zip((1 - t, t), vals, sc)) * a_scale
                        jin, poff = blend(rec_in), blend(rec_off)
                        # near the jumps the two radii may sit on different pieces (each its own
                        # jump point, the engine's piece choice by the blended one): left out
                        pts = [x / s_[1] * a_scale for x, s_ in zip(rec_in + rec_off, sc + sc)] + [jin, poff]
                        pts += [b.jump / s_[1] * a_scale for bb, s_ in zip(bl, sc) for b in bb if b.jump is not None]
                        skip = [(min(pts) - margin, max(pts) + margin)]
                    # the cutoff of each radius: the force steps there from 0 to the table's first
                    # value (≤ 5e-4 πwR* by design), so a sample at it is on either side by rounding
                    skip += [(b[0].lo / s_[1] * a_scale - margin, b[0].lo / s_[1] * a_scale + margin)
                             for b, s_ in zip(bl, [scales(E, w, float(radii[k])) for k in ks])]
                    tag = f"{os.path.basename(path)} {pname} R*={Rs:.4g}" + (" (between radii)" if k1 is not None else "")
                    summary, rows = run_contact(dem, workdir, f"c{n_runs:03d}", pair=kind, R=R, R2=R2, v=v,
                                                dt_ps=dt_ps, dmax=dmax, **base)
                    n_runs += 1
                    if summary is None:
                        continue
                    wf, we, at = check_run(rows, ref, skip, F_scale, E_scale)
                    msg = f"{tag}: max |F - F_table| = {wf:.2e}, max |Pi - Pi_table| = {we:.2e} (relative)"
                    print(msg)
                    if wf > tol_force:
                        fail(msg + f" > {tol_force} (worst at {at})")
                    if we > tol_energy:
                        fail(msg + f": energy > {tol_energy}")
                    # jump points: the bond forms at the first step at or past jump-in, breaks at the
                    # first step below pull-off (within one step of the drive, plus 1e-9 nm)
                    d = float(summary["bond_formed_approach_nm"])
                    if not (jin - 1e-9 <= d <= jin + step + 1e-9):
                        fail(f"{tag}: bond formed at delta = {d:.6f} nm, table jump-in at {jin:.6f} nm")
                    d = float(summary["bond_broken_approach_nm"])
                    if not (poff - step - 1e-9 <= d <= poff + 1e-9):
                        fail(f"{tag}: bond broken at delta = {d:.6f} nm, table pull-off at {poff:.6f} nm")
                    if summary["bond_broken"] != "1":
                        fail(f"{tag}: the bond did not break on retraction")
                    # load-controlled pull-off: the most tensile retraction force
                    fmin = float(summary["min_force_retraction_nN"]) / F_scale
                    if k1 is None:
                        tmin = bl[0][1].min_force / F_scale
                        if not (tmin - 1e-6 <= fmin <= tmin + 2e-3):  # sampling at 1e-3 nm (flat minimum)
                            fail(f"{tag}: most tensile retraction force {fmin:.5f} pi w R*, table {tmin:.5f}")
                    if fe and not (-2.0 * 1.01 <= fmin <= -1.5 * 0.99):
                        fail(f"{tag}: pull-off force {fmin:.4f} pi w R* outside the DMT-JKR limits [-2, -1.5]")
                    # the run states the table's own error estimates for its R* (format 1.1), or that
                    # the table has none: the largest mesh error of the bracketing radii
                    said = summary.get("table_uncertainty", "")
                    if "mesh_error_force_relative" in g:
                        want = max(float(g["mesh_error_force_relative"][k]) for k in ks)
                        m = re.search(r"mesh <= ([0-9.eE+-]+) of", said)
                        if not m or abs(float(m.group(1)) - want) > 0.05 * want + 1e-12:
                            fail(f"{tag}: summary states '{said}', the table's mesh error here is {want:.3g}")
                    elif not said.startswith("not stated"):
                        fail(f"{tag}: table without error estimates, summary states '{said}'")
                    # energy budget: driver work = stored + hysteresis (jumps booked from the table)
                    imb = abs(float(summary["energy_imbalance_aJ"])) / E_scale
                    if imb > 2e-3:  # the drive's trapezoid over a force jump: ~ ΔF·step/2
                        fail(f"{tag}: energy budget off by {imb:.2e} pi w R* d_s")
    print(f"{n_runs} contact runs")


# ------------------------------------------------------------------ analytic laws
def jkr_force(E, w, R, d):
    """JKR (Johnson eq. 5.3) on the stable branch: δ = a²/R − √(2πwa/E), F = 4Ea³/(3R) − √(8πwEa³)."""
    a_c = (math.pi * w * R**2 / (8 * E)) ** (1 / 3)  # displacement-controlled fold (dδ/da = 0)
    lo, hi = a_c, max(2 * a_c, 2 * math.sqrt(R * max(d, 1e-9)) + 2 * a_c)
    dd = lambda a: a * a / R - math.sqrt(2 * math.pi * w * a / E)
    while dd(hi) < d:
        hi *= 2
    for _ in range(200):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if dd(m) < d else (lo, m)
    a = 0.5 * (lo + hi)
    return 4 * E * a**3 / (3 * R) - math.sqrt(8 * math.pi * w * E * a**3)


def check_analytic(dem, workdir):
    E1, nu1 = 72.0, 0.17
    E = 1.0 / (2 * (1 - nu1**2) / E1)
    w = 7 * 0.10962
    Rs = 5.0
    base = dict(table="", E1=E1, nu1=nu1, Es=130.0, nus=0.28, Ei=1140.0, nui=0.07, pp="", ps="", pi="",
                extra=f"work_of_adhesion_mJ_per_m2: {w * 1e3}, ")
    F_scale, a_scale = scales(E, w, Rs)
    step = 1e-3
    for law in ("jkr", "dmt"):
        summary, rows = run_contact(dem, workdir, "analytic_" + law, pair="particle_particle", R=2 * Rs, R2=2 * Rs,
                                    v=1.0, dt_ps=1.0, dmax=1.5, law=law, **base)
        if summary is None:
            continue
        worst = 0.0
        for r in rows:
            d, bonded, f = float(r["approach_nm"]), int(r["bonded"]) == 1, float(r["normal_force_nN"])
            if law == "jkr":
                ref = jkr_force(E, w, Rs, d) if bonded else 0.0
            else:
                ref = (4 / 3 * E * math.sqrt(Rs) * d**1.5 - 2 * math.pi * w * Rs) if d > 0 else 0.0
            worst = max(worst, abs(f - ref) / F_scale)
        tol = 1e-7
        print(f"{law}: max |F - F_closed form| = {worst:.2e} pi w R*")
        if worst > tol:
            fail(f"{law}: engine force differs from the closed form by {worst:.2e} pi w R* (> {tol})")
        formed = float(summary["bond_formed_approach_nm"])
        if not (0.0 < formed <= step + 1e-9):
            fail(f"{law}: bond formed at delta = {formed} nm, expected at the first step past delta = 0")
        broken = float(summary["bond_broken_approach_nm"])
        # JKR: LAMMPS's rule, the bond breaks at the load-controlled pull-off point,
        # a³ = 9πwR²/(8E*) (F = −1.5πwR*), δ there from δ(a) above; DMT: at δ = 0
        a_lc = (9 * math.pi * w * Rs**2 / (8 * E)) ** (1 / 3)
        d_po = a_lc**2 / Rs - math.sqrt(2 * math.pi * w * a_lc / E) if law == "jkr" else 0.0
        if not (d_po - step - 1e-9 <= broken <= d_po + 1e-9):
            fail(f"{law}: bond broken at delta = {broken:.6f} nm, expected {d_po:.6f} nm")
        fmin = float(summary["min_force_retraction_nN"]) / F_scale
        expect = -1.5 if law == "jkr" else -2.0
        if abs(fmin - expect) > 1e-3:
            fail(f"{law}: pull-off force {fmin:.5f} pi w R*, closed form {expect}")
        print(f"{law}: bond formed at {formed:.4g} nm, broken at {broken:.5f} nm (closed form {d_po:.5f}), "
              f"pull-off force {fmin:.5f} pi w R*")


def check_slide(dem, workdir):
    """Tangential drive at the turning point, particle on the substrate, JKR with Mindlin
    sliding: once slipping, |F_t| = μs |F_n + 2 F_po| (Thornton 1991: the limit of an adhesive
    contact, F_po = 1.5πwR* for JKR) and the sliding work equals the driver's work along x."""
    E1, nu1, Es, nus = 72.0, 0.17, 130.0, 0.28
    w, Rs, mu = 7 * 0.10962, 10.0, 0.3
    base = dict(table="", E1=E1, nu1=nu1, Es=Es, nus=nus, Ei=1140.0, nui=0.07, pp="", ps="", pi="", law="jkr",
                extra=f"work_of_adhesion_mJ_per_m2: {w * 1e3}, ")
    summary, rows = run_contact(dem, workdir, "slide", "  slide_distance_nm: 1.0\n  slide_velocity_m_per_s: 0.2\n",
                                pair="particle_substrate", R=Rs, R2=0, v=1.0, dt_ps=1.0, dmax=0.5, **base)
    if summary is None:
        return
    slide = [x for x in rows if x["phase"] == "slide"]
    F_po = 1.5 * math.pi * w * Rs
    late = [x for x in slide if float(x["slide_nm"]) > 0.5]
    if not late:
        fail("slide: no samples in the second half of the slide")
        return
    worst = max(abs(abs(float(x["tangential_force_x_nN"])) / (mu * abs(float(x["normal_force_nN"]) + 2 * F_po)) - 1)
                for x in late)
    print(f"slide: {len(slide)} samples; in the second half |F_t| / (mu |F_n + 2 F_po|) - 1 within {worst:.2e}")
    if worst > 1e-9:
        fail(f"slide: sliding force off the adhesive Coulomb limit by {worst:.2e}")
    # work along x by the driver = sliding dissipation + stored sliding energy left (released
    # when the contact breaks): the budget closes
    imb = abs(float(summary["energy_imbalance_aJ"]))
    slid = float(summary["sliding_dissipated_aJ"])
    print(f"slide: sliding dissipation {slid:.4g} aJ, budget imbalance {imb:.2e} aJ")
    expect = mu * (float(late[-1]["normal_force_nN"]) + 2 * F_po) * 1.0  # ~ limit × distance (upper bound)
    if not (0.5 * expect < slid <= 1.0001 * expect):
        fail(f"slide: sliding dissipation {slid:.4g} aJ, expected below and near mu |F_n + 2F_po| x 1 nm = {expect:.4g} aJ")
    if imb > 1e-6 * slid:
        fail(f"slide: energy budget off by {imb:.2e} aJ")


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    mode, dem = sys.argv[1], sys.argv[2]
    workdir = sys.argv[-1]
    os.makedirs(workdir, exist_ok=True)
    if mode == "tables":
        check_tables(dem, sys.argv[3:-1], workdir)
    elif mode == "analytic":
        check_analytic(dem, workdir)
        check_slide(dem, workdir)
    else:
        sys.exit(__doc__)
    if FAILURES:
        print(f"{len(FAILURES)} failure(s)")
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
