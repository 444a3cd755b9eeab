# campaign paper: packing at w = 0.1 w0 for every mu_s (relaxed without friction)
# written by pipelines/workflow/campaign.py; inputs: "/work/wt-paper/tables/silica_fe_w0.1.h5"
version: 1
table: /work/wt-paper/tables/silica_fe_w0.1.h5
particles:
  density_kg_per_m3: 2200
  youngs_modulus_GPa: 72.0
  poisson_ratio: 0.17
substrate:
  name: silicon
  youngs_modulus_GPa: 130.0
  poisson_ratio: 0.28
indenter:
  name: diamond
  youngs_modulus_GPa: 1140.0
  poisson_ratio: 0.07
contacts:
  particle_particle:
    normal: tabulated
    sliding_friction: 0.3
    rolling: sds
    rolling_friction: 0.05
    twisting: marshall
  particle_substrate:
    normal: tabulated
    sliding_friction: 0.3
    rolling: sds
    rolling_friction: 0.05
    twisting: marshall
  particle_indenter:
    normal: tabulated
    sliding_friction: 0.3
    rolling: sds
    rolling_friction: 0.05
    twisting: marshall
integration:
  time_step_ps: 1.0
  skin_nm: 0.5
prepare:
  count: 4000
  diameter_mean_nm: 20.0
  diameter_half_width_nm: 4.8
  seed: 1
  box_x_nm: 370
  box_y_nm: 370
  compaction_time_ns: 20
  relaxation:
    friction: none
  output: /work/wt-paper/results/paper/packings/w0.1.h5
