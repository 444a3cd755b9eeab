# The paper's seed study: 4000 silica particles (diameter uniform in 20.0 ± 4.8 nm) in a periodic
# 370 × 370 nm box on silicon, diamond indenter R = 8 nm to 800 nN, μs = 0.3 and w = 7 w0 as the
# reference. Run: snakemake -s pipelines/Snakefile --configfile pipelines/campaigns/paper.yaml -j 2
# Speed: the paper indents at 0.1 m/s (one 800 nN indent ≈ 40 min on 2 cores); `indent.velocity_m_per_s`
# sets the campaign's speed (1 m/s here, ≈ 4 min per indent).
name: paper
out_dir: results/paper              # relative to the repository
bin_dir: build                      # madem-dem and fe_contact are looked up in <bin_dir>/dem, <bin_dir>/fe_contact
threads_per_run: 2                  # OpenMP threads per DEM run (Snakemake runs cores / threads of them at once)
tables:                             # work of adhesion in units of w0 = 109.62 mJ/m² -> FE table
  "0.1": tables/silica_fe_w0.1.h5
  "1": tables/silica_fe_w1.h5
  "3": tables/silica_fe_w3.h5
  "7": tables/silica_fe_w7.h5
  "11": tables/silica_fe_w11.h5
table_specs: tables/silica_fe_w{w}.yaml   # how a missing table is made (rule fe_table)
materials:
  particles: {density_kg_per_m3: 2200, youngs_modulus_GPa: 72.0, poisson_ratio: 0.17}
  substrate: {name: silicon, youngs_modulus_GPa: 130.0, poisson_ratio: 0.28}
  indenter: {name: diamond, youngs_modulus_GPa: 1140.0, poisson_ratio: 0.07}
contacts: {rolling_friction: 0.05}
integration: {time_step_ps: 1.0, skin_nm: 0.5}
packing: {count: 4000, diameter_mean_nm: 20.0, diameter_half_width_nm: 4.8, seed: 1, box_x_nm: 370, box_y_nm: 370,
          compaction_time_ns: 20}
indent: {radius_nm: 8.0, velocity_m_per_s: 1.0, start_gap_nm: 0.5, max_load_nN: 800, output_every_steps: 200,
         checkpoint_every_steps: 20000,   # ≈ every 1.5 min of compute: an interrupted campaign resumes
         measure_depths_nm: [2, 5, 9.27]} # load at fixed depths (9.27 nm: the paper's Fig. 1b depth)
reference: {w: 7, mu: 0.3}
fig1b: {snapshot_loads_nN: [150, 450]}       # before yield, at the inflection (then maximum, after withdrawal)
fig2a: {random: 8, seed: 1, min_distance_nm: 40}   # first-touch spots drawn uniformly over the surface
fig2b: {cycles: 5}
fig5:
  load_ceiling_nN: 5000                      # depth-controlled: stop at the Fig. 1b depth
  mu_scan: {values: [0, 0.1, 0.3, 0.6], w: [7, 0.1]}
  w_scan: {values: [0.1, 1, 3, 7, 11], mu: [0.3, 0]}
packing_fraction_scan: {w: [0.1, 1, 3, 7, 11]}
# velocity: the paper's range is 0.01–1 m/s; 0.01 m/s is left out here (≈ 10 h for one indent on one core,
# 10 × the 0.1 m/s run); add it to the list to run it
sensitivity:
  radius_nm: [6, 8, 12, 16.7]
  velocity_m_per_s: [0.1, 0.3, 1.0]
  contacts:                                  # contact-law variants over the Fig. 2a spots
    rolling_none: {rolling: none}
    rolling_mu0.2: {rolling_friction: 0.2}
    rolling_marshall: {rolling: marshall}
    twisting_none: {twisting: none}
    normal_damping: {normal_damping_per_ns_nm: 20}   # ≈ 0.1 of critical for a 20 nm pair (k ≈ 500 nN/nm)
paper:                                       # values the report sets beside ours
  depth_at_800nN_nm: 9.27
  location_depths_nm: [6.0, 13.6]
  experiment_depths_nm: [3.4, 12.5]
  random_close_packing: 0.64
  depth_band_nm: [6, 14]      # report band of the median maximum depth over the Fig. 2a spots
  repeat_ratio: 3             # Fig. 2b: first residual depth ≥ 3 × each later increment
  kinetic_fraction_max: 0.05  # Fig. 3: kinetic energy below 5 % of the indenter work
