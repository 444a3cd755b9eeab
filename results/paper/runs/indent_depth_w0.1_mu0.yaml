# campaign paper: indentation run depth_w0.1_mu0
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
    sliding_friction: 0
    rolling: sds
    rolling_friction: 0.05
    twisting: marshall
  particle_substrate:
    normal: tabulated
    sliding_friction: 0
    rolling: sds
    rolling_friction: 0.05
    twisting: marshall
  particle_indenter:
    normal: tabulated
    sliding_friction: 0
    rolling: sds
    rolling_friction: 0.05
    twisting: marshall
integration:
  time_step_ps: 1.0
  skin_nm: 0.5
indent:
  radius_nm: 8.0
  velocity_m_per_s: 1.0
  start_gap_nm: 0.5
  max_load_nN: 5000
  output_every_steps: 200
  checkpoint_every_steps: 20000
  measure_depths_nm:
  - 2
  - 5
  - 9.27
  targeting: first_touch
  particle_id: 618
  max_depth_nm: 6.82
  packing: /work/wt-paper/results/paper/packings/w0.1.h5
  output_dir: /work/wt-paper/results/paper/indents/depth_w0.1_mu0
