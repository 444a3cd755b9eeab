# JKR contact table of the LAMMPS comparison (bench/run.sh dem): the physics of LAMMPS's
# `pair granular jkr` (silica particles, a silica substrate as fix wall/gran assumes, w = 7 w0)
# through our tabulated law, so that both codes evaluate the same pairs. Built by run.sh with
# madem-table into bench_work/ (not shipped). Like every table (tables/FORMAT.md) its branches
# are displacement-controlled: the most tensile force is the load-controlled pull-off
# F = −1.5 π w R*, but a bond breaks at the displacement-controlled point δ_c (−0.207 nm for
# R* = 5 nm), where LAMMPS's `jkr` breaks at δ = −0.100 nm (its load-controlled point). Chosen
# deliberately: one break rule for analytic and FE tables; the pairs that differ are those
# bonded between the two approaches, few in a packing at rest.
version: 1
law: jkr
description: "JKR table of the LAMMPS benchmark setup (silica particles and substrate, w = 7 w0)"
adhesion:
  work_of_adhesion_mJ_per_m2: 109.62
  work_of_adhesion_scale: 7
materials:
  silica:  {youngs_modulus_GPa: 72.0,   poisson_ratio: 0.17}
  diamond: {youngs_modulus_GPa: 1140.0, poisson_ratio: 0.07}
pairs:
  - {name: particle-particle, body1: silica, body2: silica, radius_nm: {min: 3.0, max: 7.0, count: 9}, max_force_nN: 2000}
  - {name: particle-substrate, body1: silica, body2: silica, radius_nm: {min: 7.0, max: 13.0, count: 7}, max_force_nN: 2000}
  - {name: particle-indenter, body1: silica, body2: diamond, radius_nm: {min: 3.0, max: 8.5, count: 9}, max_force_nN: 2000}
