# Two 20 nm silica particles (R* = 5 nm) on the FE table at w = 7 w0, driven through approach,
# contact, compression to 100 nN, retraction and pull-off at 1 m/s: the force the DEM applies.
# Run: build/dem/madem-dem contact <this file>   (curve.csv, summary.txt in contact_w7_pp/)
version: 1
table: ../../tables/silica_fe_w7.h5
particles: {density_kg_per_m3: 2200, youngs_modulus_GPa: 72.0, poisson_ratio: 0.17}
substrate: {name: silicon, youngs_modulus_GPa: 130.0, poisson_ratio: 0.28}
indenter: {name: diamond, youngs_modulus_GPa: 1140.0, poisson_ratio: 0.07}
contacts:
  particle_particle:  {normal: tabulated, sliding_friction: 0.3}
  particle_substrate: {normal: tabulated, sliding_friction: 0.3}
  particle_indenter:  {normal: tabulated, sliding_friction: 0.3}
integration: {time_step_ps: 1.0}
contact:
  pair: particle_particle
  radius_nm: 10
  velocity_m_per_s: 1.0
  max_force_nN: 100
  output_dir: ../../out/contact_w7_pp
