#!/usr/bin/python3
"""fe_contact's error estimates (format 1.1, tables/FORMAT.md "Error estimates"), checked from
outside with h5py and numpy on the small fixture table:

- the node check split the interval that failed its tolerance (the midpoint run became a radius)
  and recorded one check per final interval;
- the stored mesh error equals Richardson's |F_h - F_2h| / 3 recomputed here from a separate
  fe_contact run on the coarse mesh (surface cells twice as large) at each radius, to 1e-9 πwR*;
- each stored node check equals a recomputation here: a separate direct run at the interval's
  midpoint against the table interpolated in Python (tests/dem/check_contact_protocol.py:
  Steffen in δ, linear in R*^(1/3) in Maugis' variables), force error to 1e-6, jump points to 1e-9 nm;
- two MPI ranks give the same numbers bit for bit as one.

usage: check_fe_error_estimates.py FE_CONTACT FIXTURE.yaml MPIEXEC WORKDIR
"""
import math
import os
import subprocess
import sys

import h5py
import numpy as np
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "dem"))
from check_contact_protocol import Branch, scales  # noqa: E402

ZONE = 0.01  # nm: the jump zone left out of force errors (error_estimates.hpp)


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        fail(" ".join(cmd) + f" exited {r.returncode}:\n{r.stdout[-3000:]}")


def single_radius_table(fe, base, R, work, name, coarse=False):
    """One fe_contact run at exactly R (the range [R, R(1+1e-6)], its first radius is R)."""
    s = yaml.safe_load(yaml.safe_dump(base))
    s.pop("error_bars", None)
    s.pop("node_check", None)
    s["pairs"][0]["radius_nm"] = {"min": float(R), "max": float(R) * (1 + 1e-6), "count": 2}
    if coarse:
        s.setdefault("mesh", {})["surface_element_over_z0"] = 2 * float(base["mesh"]["surface_element_over_z0"])
    p, out = os.path.join(work, name + ".yaml"), os.path.join(work, name + ".h5")
    yaml.safe_dump(s, open(p, "w"))
    run([fe, "run", p, "-o", out, "-q", "--overwrite"])
    return out


def on_side(x, f, q, before):
    """Linear in the branch piece on one side of its jump; end values beyond, linear past the top."""
    dup = [i for i in range(1, len(x)) if x[i] == x[i - 1]]
    lo, hi = 0, len(x) - 1
    if dup:
        lo, hi = (0, dup[0] - 1) if before else (dup[0], len(x) - 1)
    if q <= x[lo]:
        return f[lo]
    if q >= x[hi]:
        if hi + 1 < len(x) or hi == lo:
            return f[hi]
        return f[hi] + (f[hi] - f[hi - 1]) / (x[hi] - x[hi - 1]) * (q - x[hi])
    return float(np.interp(q, x[lo:hi + 1], f[lo:hi + 1]))


def main():
    fe, fixture, mpiexec, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    base = yaml.safe_load(open(fixture))
    # a tolerance between the error of the fixture's one interval (≈ 1.8e-4) and that of its
    # halves (≈ 4.5e-5): one split, then both halves pass
    base["error_bars"] = {"cell_factor": 2, "order": 2}
    base["node_check"] = {"force_tolerance": 1e-4, "jump_tolerance_over_z0": 0.1, "max_refinements": 2}
    spec = os.path.join(work, "checked.yaml")
    yaml.safe_dump(base, open(spec, "w"))
    one, two = os.path.join(work, "checked_np1.h5"), os.path.join(work, "checked_np2.h5")
    run([fe, "run", spec, "-o", one, "-q", "--overwrite"])
    run(mpiexec.split() + ["-np", "2", "--oversubscribe", fe, "run", spec, "-o", two, "-q", "--overwrite"])

    with h5py.File(one, "r") as t, h5py.File(two, "r") as u:
        fv = t.attrs["format_version"]
        if (fv.decode() if isinstance(fv, bytes) else fv) != "1.1":
            fail(f"format_version {t.attrs['format_version']}, expected 1.1")
        differ = []

        def compare(name, obj):
            if isinstance(obj, h5py.Dataset) and not np.array_equal(obj[()], u[name][()]):
                differ.append(name)
        t.visititems(compare)
        if differ:
            fail("one rank and two ranks differ in " + ", ".join(differ[:5]))
        pname = base["pairs"][0]["name"]
        g = t["pairs"][pname]
        radii = g["radius"][()]
        lo0, hi0 = float(base["pairs"][0]["radius_nm"]["min"]), float(base["pairs"][0]["radius_nm"]["max"])
        mid0 = ((lo0 ** (1 / 3) + hi0 ** (1 / 3)) / 2) ** 3
        if len(radii) != 3 or abs(radii[1] - mid0) > 1e-12:
            fail(f"radii {list(radii)}: expected the spec's two and the midpoint {mid0} of the failed interval")
        # The midpoint that became a radius, run again on its own at exactly the stored radius:
        # the same bits (a radius's result depends on its radius's bits alone, not on what its
        # process computed before it nor on its entering as a midpoint; the stored bits, since a
        # radius 1 ulp off moves the curves by ~1e-12 relative)
        with h5py.File(single_radius_table(fe, base, float(radii[1]), work, "midpoint_radius"), "r") as m:
            gm = m["pairs"][pname]
            if float(gm["radius"][0]) != float(radii[1]):
                fail(f"single run at {radii[1]!r} nm tabulated {gm['radius'][0]!r} nm")
            for br in ("loading", "retraction"):
                for d in ("approach", "force", "energy"):
                    a, b = g[f"radius_001/{br}/{d}"][()], gm[f"radius_000/{br}/{d}"][()]
                    if not np.array_equal(a, b):
                        fail(f"radius {radii[1]!r} nm {br}/{d}: the table's and a single run differ "
                             f"(max {float(np.max(np.abs(a - b))) if a.shape == b.shape else 'shapes differ'})")
        print(f"radius {radii[1]!r} nm (a midpoint made a radius) = a single run at it, bit for bit")
        nc = g["node_check"]
        if list(nc["passed"][()]) != [1.0, 1.0]:
            fail(f"node check verdicts {list(nc['passed'][()])}, expected both halves to pass")
        E, w = float(g.attrs["effective_modulus_GPa"]), float(g.attrs["work_of_adhesion_J_per_m2"])
        print(f"radii {', '.join(f'{r:.4f}' for r in radii)} nm; node-check force errors {list(nc['force_error'][()])}")

        # mesh error against a separate coarse run at each radius
        worst = 0.0
        for k, R in enumerate(radii):
            Fs = math.pi * w * R
            with h5py.File(single_radius_table(fe, base, R, work, f"coarse_{k}", coarse=True), "r") as c:
                gc = c["pairs"][pname]
                for br in ("loading", "retraction"):
                    x, F = g[f"radius_{k:03d}/{br}/approach"][()], g[f"radius_{k:03d}/{br}/force"][()]
                    xc, Fc = gc[f"radius_000/{br}/approach"][()], gc[f"radius_000/{br}/force"][()]
                    has_jump = bool(g["jump_in_present" if br == "loading" else "pull_off_present"][k])
                    c_jump = bool(gc["jump_in_present" if br == "loading" else "pull_off_present"][0])
                    seen = False
                    mine = []
                    for i in range(len(x)):
                        if i > 0 and x[i] == x[i - 1]:
                            seen = True
                        before = (not seen) if has_jump else True
                        mine.append(abs(F[i] - on_side(xc, Fc, x[i], before if c_jump else True)) / 3.0)
                    stored = g[f"radius_{k:03d}/{br}/force_error"][()]
                    worst = max(worst, float(np.max(np.abs(np.array(mine) - stored))) / Fs)
                d_off = abs(float(g["pull_off_approach"][k]) - float(gc["pull_off_approach"][0])) / 3.0
                if abs(d_off - float(g["mesh_error_pull_off_approach"][k])) > 1e-12:
                    fail(f"radius {R}: pull-off mesh error {g['mesh_error_pull_off_approach'][k]} != {d_off}")
        if worst > 1e-9:
            fail(f"stored mesh error differs from the recomputed Richardson estimate by {worst:.3e} πwR*")
        print(f"mesh error: stored = recomputed to {worst:.1e} πwR*; largest relative "
              f"{float(np.max(g['mesh_error_force_relative'][()])):.2e}")

        # node checks against separate midpoint runs and the Python interpolant
        for i in range(len(radii) - 1):
            Rm = float(nc["radius_midpoint"][i])
            with h5py.File(single_radius_table(fe, base, Rm, work, f"mid_{i}"), "r") as m:
                gm = m["pairs"][pname]
                F, A = scales(E, w, Rm)
                sc = [scales(E, w, float(radii[k])) for k in (i, i + 1)]
                t_ = (Rm ** (1 / 3) - radii[i] ** (1 / 3)) / (radii[i + 1] ** (1 / 3) - radii[i] ** (1 / 3))
                blend = lambda name: sum(wt * float(g[name][k]) / s[1] for wt, k, s in zip((1 - t_, t_), (i, i + 1), sc)) * A
                jin, poff = blend("jump_in_approach"), blend("pull_off_approach")
                d_in, d_off = float(gm["jump_in_approach"][0]), float(gm["pull_off_approach"][0])
                for got, want, what in ((abs(jin - d_in), nc["jump_in_error"][i], "jump-in"),
                                        (abs(poff - d_off), nc["pull_off_error"][i], "pull-off")):
                    if abs(got - want) > 1e-9:
                        fail(f"interval {i}: {what} error {want} stored, {got} recomputed")
                zone = (min(jin, poff, d_in, d_off) - ZONE, max(jin, poff, d_in, d_off) + ZONE)
                top = min(min(g[f"radius_{k:03d}/{b}/approach"][-1] for b in ("loading", "retraction")) / s[1]
                          for k, s in zip((i, i + 1), sc)) * A
                cut = max([float(gm["radius_000/loading/approach"][0])] +
                          [float(g[f"radius_{k:03d}/loading/approach"][0]) / s[1] * A for k, s in zip((i, i + 1), sc)])
                err = 0.0
                for br, thr in (("loading", jin), ("retraction", poff)):
                    refs = [Branch(g[f"radius_{k:03d}/{br}"]) for k in (i, i + 1)]
                    x, y = gm[f"radius_000/{br}/approach"][()], gm[f"radius_000/{br}/force"][()]
                    for q, fy in zip(x, y):
                        if zone[0] <= q <= zone[1] or q > top or q < cut:
                            continue
                        f = F * sum(wt * b(q / A * s[1], q >= thr)[0] / s[0] for wt, s, b in zip((1 - t_, t_), sc, refs))
                        err = max(err, abs(f - fy) / max(F, abs(fy)))
                stored = float(nc["force_error"][i])
                if abs(err - stored) > 1e-6:
                    fail(f"interval {i}: node-check force error {stored} stored, {err} recomputed")
                print(f"interval {radii[i]:.4f}-{radii[i + 1]:.4f} nm: force error {stored:.3e} (recomputed {err:.3e})")
    print("fe_contact error estimates: stored = recomputed, one rank = two ranks")


if __name__ == "__main__":
    main()
