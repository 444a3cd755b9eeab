# Default packing of the paper's reference system: 4000 silica particles, diameter uniform in
# 20.0 ± 4.8 nm, periodic 370 × 370 nm box on a silicon substrate, μs = 0.3, w = 7 w0.
# Contact laws: the FE (Sauer–Li, fe_contact) table tables/silica_fe_w7.h5. The relaxation runs
# without friction (relaxation.friction: none, the default): the packing does not depend on μs,
# as the paper's one packing per w for every μs implies, and an indent's friction springs start at
# zero (a packing relaxed with friction keeps a tangential preload: median 0.45 of its limit).
# Run: build/dem/madem-dem prepare <this file>   (writes the shipped default packing)
version: 1
table: ../../tables/silica_fe_w7.h5
particles: {density_kg_per_m3: 2200, youngs_modulus_GPa: 72.0, poisson_ratio: 0.17}
substrate: {name: silicon, youngs_modulus_GPa: 130.0, poisson_ratio: 0.28}
indenter: {name: diamond, youngs_modulus_GPa: 1140.0, poisson_ratio: 0.07}
contacts:
  particle_particle:  {normal: tabulated, sliding_friction: 0.3, rolling: sds, rolling_friction: 0.05, twisting: marshall}
  particle_substrate: {normal: tabulated, sliding_friction: 0.3, rolling: sds, rolling_friction: 0.05, twisting: marshall}
  particle_indenter:  {normal: tabulated, sliding_friction: 0.3, rolling: sds, rolling_friction: 0.05, twisting: marshall}
integration: {time_step_ps: 1.0, skin_nm: 0.5}
prepare:
  count: 4000
  diameter_mean_nm: 20.0
  diameter_half_width_nm: 4.8
  seed: 1
  box_x_nm: 370
  box_y_nm: 370
  compaction_time_ns: 20
  output: ../../tables/default_packing_silica_w7_mu0.3.h5
  relaxation: {friction: none}
