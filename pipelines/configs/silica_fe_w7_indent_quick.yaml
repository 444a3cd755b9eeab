# Quick indentation of the default packing with the FE (Sauer-Li, fe_contact) contact table at
# w = 7 w0: 1 m/s to the paper's 800 nN, then withdrawn. The packing was prepared with the same
# table (pipelines/configs/silica_fe_w7_prepare.yaml).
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
indent:
  packing: ../../tables/default_packing_silica_w7_mu0.3.h5
  radius_nm: 8.0
  velocity_m_per_s: 1.0
  start_gap_nm: 0.5
  max_load_nN: 800
  cycles: 1
  output_every_steps: 100
  output_dir: ../../out/indent_fe_quick
