# Smoke campaign: the paper's graph on a 150-particle packing with short, fast indents, for CI
# (about a minute on 2 cores). Run: snakemake -s pipelines/Snakefile --configfile pipelines/campaigns/smoke.yaml -j 2
name: smoke
out_dir: results/smoke
bin_dir: build
threads_per_run: 1                  # small runs: one thread each, -j N runs N at once
tables: {"1": tables/silica_fe_w1.h5, "7": tables/silica_fe_w7.h5, "11": tables/silica_fe_w11.h5}
table_specs: tables/silica_fe_w{w}.yaml
materials:
  particles: {density_kg_per_m3: 2200, youngs_modulus_GPa: 72.0, poisson_ratio: 0.17}
  substrate: {name: silicon, youngs_modulus_GPa: 130.0, poisson_ratio: 0.28}
  indenter: {name: diamond, youngs_modulus_GPa: 1140.0, poisson_ratio: 0.07}
contacts: {rolling_friction: 0.05}
integration: {time_step_ps: 1.0, skin_nm: 0.5}
packing: {count: 150, box_x_nm: 100, box_y_nm: 100, compaction_time_ns: 15, seed: 1}
indent: {radius_nm: 8.0, velocity_m_per_s: 2.0, start_gap_nm: 0.5, max_load_nN: 150, output_every_steps: 50,
         checkpoint_every_steps: 0, measure_depths_nm: [0.5, 1.0]}
reference: {w: 7, mu: 0.3}
fig1b: {snapshot_loads_nN: [30, 90]}
fig2a: {random: 3, seed: 1, min_distance_nm: 20}   # first-touch spots drawn uniformly over the surface
fig2b: {cycles: 3}
fig5:
  load_ceiling_nN: 2000
  mu_scan: {values: [0, 0.3], w: [7]}
  w_scan: {values: [1, 7, 11], mu: [0.3]}
packing_fraction_scan: {w: [1, 7, 11]}
sensitivity:
  radius_nm: [6, 8]
  velocity_m_per_s: [2.0, 4.0]
  contacts: {rolling_none: {rolling: none}}   # contact-law variants over the Fig. 2a spots
paper:
  depth_at_800nN_nm: 9.27
  location_depths_nm: [6.0, 13.6]
  experiment_depths_nm: [3.4, 12.5]
  random_close_packing: 0.64
  depth_band_nm: [6, 14]      # report bands (the smoke campaign's 150 nN indents of 150 particles do not meet them)
  repeat_ratio: 3
  kinetic_fraction_max: 0.05
