# Analytic Maugis–Dugdale contact table for the paper's silica system at w = 7 w0.
# ANALYTIC STAND-IN: until the FE calibrator (fe_contact) ships Sauer–Li tables, the DEM
# runs on this table. Dugdale stress σ0 = peak stress of the LJ 9-3 law at z0 (λ = 1.157 μ).
version: 1
law: maugis_dugdale
description: "ANALYTIC Maugis-Dugdale stand-in (not FE): silica system, w = 7 w0, z0 = 0.165 nm"
adhesion:
  work_of_adhesion_mJ_per_m2: 109.62   # w0 (Hamaker A = 1.5e-19 J, z0 = 0.165 nm)
  work_of_adhesion_scale: 7
  equilibrium_gap_nm: 0.165
materials:
  silica:  {youngs_modulus_GPa: 72.0,   poisson_ratio: 0.17}
  silicon: {youngs_modulus_GPa: 130.0,  poisson_ratio: 0.28}
  diamond: {youngs_modulus_GPa: 1140.0, poisson_ratio: 0.07}
pairs:
  # particle radii 7.6–12.4 nm (diameter 20.0 ± 4.8 nm)
  - name: particle-particle      # R* = R1R2/(R1+R2): 3.8–6.2 nm
    body1: silica
    body2: silica
    radius_nm: {min: 3.0, max: 7.0, count: 9}
    max_force_nN: 2000
  - name: particle-substrate     # flat silicon: R* = R
    body1: silica
    body2: silicon
    radius_nm: {min: 7.0, max: 13.0, count: 7}
    max_force_nN: 2000
  - name: particle-indenter      # diamond tip R = 6–16.7 nm: R* = 3.4–7.7 nm
    body1: silica
    body2: diamond
    radius_nm: {min: 3.0, max: 8.5, count: 9}
    max_force_nN: 2000
sampling:
  samples_per_branch: 400
  path_points: 6000
output: tables/silica_md_w7.h5
