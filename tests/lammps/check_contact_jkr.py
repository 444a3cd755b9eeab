#!/usr/bin/env python3
"""Two silica spheres in JKR through `madem-dem contact` and through LAMMPS `pair granular`
(Debian's lammps, GRANULAR) on the same drive: sphere 1 held, sphere 2 moved along the line of
centres at 1 m/s from a 0.5 nm gap to δ = 1 nm and back to a 1 nm gap (LAMMPS: fix move linear,
units nano, whose numbers are ours — madem/units.hpp).

Asserted: the normal force at equal δ on approach and on retraction within 1e-6 of the peak
force (the same closed form, JKR with LAMMPS's pull-off rule, evaluated by two codes); contact
formed and broken at the same step of the drive; the most tensile force −1.5πwR* within 1e-3.

  check_contact_jkr.py MADEM_DEM WORKDIR
"""
import csv
import math
import os
import subprocess
import sys

R, E, NU, W = 10.0, 72.0, 0.17, 7 * 0.10962  # nm, GPa, -, J/m² (w = 7 w0)
V, DT_PS, GAP0, DMAX, GAP_END = 1.0, 1.0, 0.5, 1.0, 1.0
STEP = V * DT_PS * 1e-3  # nm per step


def ours(dem, work):
    out = os.path.join(work, "madem")
    cfg = os.path.join(work, "contact.yaml")
    with open(cfg, "w") as f:
        f.write(f"""version: 1
particles: {{density_kg_per_m3: 2200, youngs_modulus_GPa: {E}, poisson_ratio: {NU}}}
substrate: {{name: silicon, youngs_modulus_GPa: 130.0, poisson_ratio: 0.28}}
indenter: {{name: diamond, youngs_modulus_GPa: 1140.0, poisson_ratio: 0.07}}
contacts:
  particle_particle: {{normal: jkr, work_of_adhesion_mJ_per_m2: {W * 1e3}, sliding_friction: 0.3}}
  particle_substrate: {{normal: jkr, work_of_adhesion_mJ_per_m2: {W * 1e3}}}
  particle_indenter: {{normal: jkr, work_of_adhesion_mJ_per_m2: {W * 1e3}}}
integration: {{time_step_ps: {DT_PS}}}
contact:
  pair: particle_particle
  radius_nm: {R}
  velocity_m_per_s: {V}
  start_gap_nm: {GAP0}
  max_approach_nm: {DMAX}
  end_gap_nm: {GAP_END}
  output_every_steps: 1
  output_dir: {out}
""")
    subprocess.run([dem, "contact", cfg, "--overwrite", "--quiet"], check=True)
    with open(os.path.join(out, "curve.csv")) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    return [(r["phase"], float(r["approach_nm"]), float(r["normal_force_nN"])) for r in rows]


def lammps(work):
    d = os.path.join(work, "lammps")
    os.makedirs(d, exist_ok=True)
    n_in = round((GAP0 + DMAX) / STEP)
    n_out = round((DMAX + GAP_END) / STEP)
    with open(os.path.join(d, "in.lmp"), "w") as f:
        f.write(f"""units nano
atom_style sphere
atom_modify map array
boundary f f f
region box block -60 60 -60 60 -60 60
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 0 0 {2 * R + GAP0:.17g}
set atom * diameter {2 * R}
set atom * density 2.2e-6
comm_modify vel yes
pair_style granular
pair_coeff * * jkr {E} 0.0 {NU} {0.5 * W:.17g} damping viscoelastic tangential mindlin/force NULL 0.0 0.3 rolling sds 20 0.0 0.05 twisting marshall
neighbor 2.0 bin
timestep {DT_PS * 1e-3}
group one id 1
group two id 2
fix hold one move linear 0 0 0
variable d equal {2 * R}-(z[2]-z[1])
variable f equal fz[2]
fix out all print 1 "${{d}} ${{f}}" file curve.txt screen no
fix in two move linear 0 0 {-V}
run {n_in}
unfix in
fix back two move linear 0 0 {V}
run {n_out}
""")
    lmp = os.environ.get("LMP", "lmp")
    subprocess.run(f"cd '{d}' && {lmp} -in in.lmp -log log.lammps -screen none", shell=True, check=True)
    pts = []
    with open(os.path.join(d, "curve.txt")) as f:
        for line in f:
            if line.startswith("#"):
                continue
            a, b = line.split()
            pts.append((float(a), float(b)))
    # phases: approach up to the largest δ, then retraction
    k = max(range(len(pts)), key=lambda i: pts[i][0])
    return [("approach" if i <= k else "retract", x, y) for i, (x, y) in enumerate(pts)]


def by_delta(curve, phase):
    """{round(δ / step): F} of one phase (both drives sample the same grid of δ)."""
    return {round(x / STEP): y for p, x, y in curve if p == phase}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    dem, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    a, b = ours(dem, work), lammps(work)
    Rs = R / 2
    F_scale = math.pi * W * Rs
    fails = []
    peak = max(abs(y) for _, _, y in b)
    for phase in ("approach", "retract"):
        A, B = by_delta(a, phase), by_delta(b, phase)
        common = sorted(set(A) & set(B))
        worst = max(abs(A[k] - B[k]) for k in common) / peak
        # contact: the first / last δ of the phase with a non-zero force
        on_a = [k for k in common if A[k] != 0.0]
        on_b = [k for k in common if B[k] != 0.0]
        print(f"{phase}: {len(common)} common steps, max |F_madem - F_lammps| = {worst:.2e} of the peak {peak:.4g} nN; "
              f"smallest δ with a force {min(on_a) * STEP:.4f} (madem) / {min(on_b) * STEP:.4f} (LAMMPS) nm")
        if len(common) < 1000:
            fails.append(f"{phase}: only {len(common)} common samples")
        if worst > 1e-6:
            fails.append(f"{phase}: forces differ by {worst:.2e} of the peak")
        if min(on_a) != min(on_b):
            fails.append(f"{phase}: contact at delta {min(on_a) * STEP} (madem) vs {min(on_b) * STEP} (LAMMPS)")
    fmin_a = min(y for p, _, y in a if p == "retract") / F_scale
    fmin_b = min(y for p, _, y in b if p == "retract") / F_scale
    print(f"most tensile force: madem {fmin_a:.5f}, LAMMPS {fmin_b:.5f} pi w R* (JKR -1.5)")
    for who, f in (("madem", fmin_a), ("LAMMPS", fmin_b)):
        if abs(f + 1.5) > 1e-3:
            fails.append(f"{who}: pull-off force {f:.5f} pi w R*, JKR -1.5")
    for f in fails:
        print("FAIL: " + f)
    if fails:
        sys.exit(1)
    print("contact protocol agrees with LAMMPS pair granular (jkr)")


if __name__ == "__main__":
    main()
