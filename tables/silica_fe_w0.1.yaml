# Sauer–Li finite-element contact table for the paper's silica system at w = 0.1 w0
# (fe_contact: axisymmetric finite-strain Neo-Hookean sphere, LJ 9-3 body force, both branches).
# Material pairs as in silica_md_w7.yaml; the FE sphere has E/(1−ν²) = E*_pair, ν = 0.17.
version: 1
description: "FE (Sauer-Li, fe_contact): silica system, w = 0.1 w0, z0 = 0.165 nm"
adhesion:
  work_of_adhesion_mJ_per_m2: 109.62   # w0 (Hamaker A = 1.5e-19 J, z0 = 0.165 nm)
  work_of_adhesion_scale: 0.1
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
    radius_nm: {min: 3.5, max: 6.5, count: 6}
    max_approach_over_radius: 0.8      # deep: contacts under the tip exceed 0.5 R* (the DEM refuses to extrapolate)
  - name: particle-substrate     # flat silicon: R* = R
    body1: silica
    body2: silicon
    radius_nm: {min: 7.4, max: 12.8, count: 6}
    max_approach_over_radius: 0.3
  - name: particle-indenter      # diamond tip R = 6–16.7 nm: R* = 3.4–7.7 nm
    body1: silica
    body2: diamond
    radius_nm: {min: 3.3, max: 8.0, count: 7}
    max_approach_over_radius: 0.7
# Error estimates stored in the table (format 1.1, tables/FORMAT.md "Error estimates"): every
# radius again with surface cells twice as large (Richardson, p = 2), and a direct run at the
# midpoint of every radius interval against the interpolated table, the midpoint added as a
# radius where an interval misses 1 % of max(πwR*, |F|) or 0.1 z0 in its jump points.
# Path steps 1.5x the default: at 0.1 w0 the step metric's force scale pi w R* is small, so the
# default 0.04 traced 592-683 points per radius of which the table keeps 400 per branch (chosen
# evenly in the same metric); at 0.06 a path has ~510 points, still denser than the table keeps,
# the stored curves move by <= 3.6e-4 of max(pi w R*, |F|) (R* = 5.0, 5.1 nm against 0.04) and a
# radius costs 19 % less (fe_contact/VALIDATION.md, "Time per table").
solver: {step_arclength: 0.06}
error_bars: {cell_factor: 2, order: 2}
node_check: {force_tolerance: 0.01, jump_tolerance_over_z0: 0.1, max_refinements: 2}
output: tables/silica_fe_w0.1.h5
