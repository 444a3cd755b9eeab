madem_add_gtest(NAME test_contact_theory SOURCES unit/test_contact_theory.cpp LIBS madem_shared LABELS "unit;physics")
madem_add_gtest(NAME test_interpolator SOURCES unit/test_interpolator.cpp LIBS madem_shared LABELS "unit;table")
madem_add_gtest(NAME test_lj_elastic_sphere SOURCES unit/test_lj_elastic_sphere.cpp LIBS madem_shared LABELS "unit;physics")
madem_add_gtest(NAME test_branch_builder SOURCES unit/test_branch_builder.cpp LIBS madem_shared LABELS "unit;table;physics")
madem_add_gtest(NAME test_table_io SOURCES io/test_table_io.cpp LIBS madem_shared LABELS "unit;io")
madem_add_gtest(NAME test_error_estimates SOURCES unit/test_error_estimates.cpp LIBS madem_shared LABELS "unit;table;physics")
madem_add_gtest(NAME test_atomic_write SOURCES io/test_atomic_write.cpp LIBS madem_shared LABELS "unit;io;reliability")
madem_add_gtest(NAME test_config SOURCES unit/test_config.cpp LIBS madem_shared LABELS "unit;config")

# Command-line behaviour of madem-table: bad input → clear message and non-zero exit, no output.
set(bad ${PROJECT_SOURCE_DIR}/tests/fixtures/bad_config)
foreach(kind unknown_key missing_key wrong_type out_of_range invalid_choice unsupported_version syntax duplicate_key invalid_reference)
  # the error text must name file:line:column and the code; the exit status must be non-zero
  add_test(NAME cli.madem_table.rejects_${kind}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-table> -DARGS=check^${bad}/${kind}.yaml
                   -DEXPECT_RC=1 "-DEXPECT_REGEX=${kind}.yaml:[0-9]+:[0-9]+: error: .*\\[${kind}\\]"
                   -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
  set_tests_properties(cli.madem_table.rejects_${kind} PROPERTIES LABELS "unit;cli")
endforeach()
add_test(NAME cli.madem_table.no_partial_output
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-table>
                 -DARGS=write^${PROJECT_SOURCE_DIR}/tests/fixtures/good_config/silica_md_w7.yaml^-o^${CMAKE_CURRENT_BINARY_DIR}/no_such_dir/out.h5
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=output directory .*no_such_dir' does not exist"
                 -DEXPECT_ABSENT=${CMAKE_CURRENT_BINARY_DIR}/no_such_dir/out.h5
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
add_test(NAME cli.madem_table.write_and_summary
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-table>
                 -DARGS=write^${PROJECT_SOURCE_DIR}/tests/fixtures/good_config/silica_md_w7.yaml^--overwrite^-o^${CMAKE_CURRENT_BINARY_DIR}/cli_table.h5
                 -DTHEN=summary^${CMAKE_CURRENT_BINARY_DIR}/cli_table.h5
                 -DEXPECT_RC=0 "-DEXPECT_REGEX=pair particle-substrate: silica .* silicon"
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_table.no_partial_output cli.madem_table.write_and_summary PROPERTIES LABELS "unit;cli")
add_test(NAME cli.madem_table.bad_table
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-table> -DARGS=summary^${bad}/syntax.yaml
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=syntax.yaml: not an HDF5 file"
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_table.bad_table PROPERTIES LABELS "unit;cli")
add_test(NAME cli.madem_table.duplicate_pair_name
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-table> -DARGS=check^${bad}/duplicate_pair_name.yaml
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=duplicate_pair_name.yaml:25:11: error: pair name 'particle-particle' is used twice .first at line 15."
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_table.duplicate_pair_name PROPERTIES LABELS "unit;cli;reliability")
# the specification's problems and the output's together (the output here: an existing file)
add_test(NAME cli.madem_table.all_at_once
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-table> -DARGS=write^${bad}/unknown_key.yaml^-o^${bad}/syntax.yaml
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=unknown_key.yaml:[0-9]+:[0-9]+: error: unknown key[^\n]*\n.*syntax.yaml: exists .an earlier run's result.; pass --overwrite"
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_table.all_at_once PROPERTIES LABELS "unit;cli;reliability")
# the shipped tables and packings: clean commit, current against their specs, the format's unit
# string, FE metadata; a packing names the table bytes it was made with
add_test(NAME io.shipped_tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/check_shipped_tables.py ${PROJECT_SOURCE_DIR})
set_tests_properties(io.shipped_tables PROPERTIES LABELS "unit;io;table" PASS_REGULAR_EXPRESSION "shipped tables are clean")
# the shipped campaign results: every run made by a clean commit on the table bytes tables/ ships
add_test(NAME io.shipped_results COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/check_shipped_results.py ${PROJECT_SOURCE_DIR})
set_tests_properties(io.shipped_results PROPERTIES LABELS "unit;io" PASS_REGULAR_EXPRESSION "shipped results are current")
# corrupt tables (NaN, flags, energy vs force, E* vs moduli, absurd extents, jump records off
# their curves, Tabor/Maugis parameters off their definitions) are refused
add_test(NAME io.corrupt_tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/check_corrupt_tables.py
                                        $<TARGET_FILE:madem-table> ${PROJECT_SOURCE_DIR}/tables/silica_md_w7.h5
                                        ${CMAKE_CURRENT_BINARY_DIR}/corrupt_tables ${PROJECT_SOURCE_DIR}/tables/silica_fe_w7.h5)
set_tests_properties(io.corrupt_tables PROPERTIES LABELS "unit;io;table;reliability" PASS_REGULAR_EXPRESSION "15 passed, 0 failed")
# every uncompressed number of the FE table halved or doubled in the file's bytes: refused, except
# the FE's own error estimates (not re-derivable), which are the only ones accepted
add_test(NAME io.table_bit_flips COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/check_table_bit_flips.py
                                         $<TARGET_FILE:madem-table> ${PROJECT_SOURCE_DIR}/tables/silica_fe_w7.h5
                                         ${CMAKE_CURRENT_BINARY_DIR}/table_bit_flips)
set_tests_properties(io.table_bit_flips PROPERTIES LABELS "unit;io;table;reliability" PASS_REGULAR_EXPRESSION "; 0 failed")
# scripts/same_results.py (CI's g++/clang bits check) on constructed folders: provenance aside, any
# difference fails
add_test(NAME io.same_results COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/check_same_results.py
                                      ${PROJECT_SOURCE_DIR}/scripts/same_results.py ${CMAKE_CURRENT_BINARY_DIR}/same_results)
set_tests_properties(io.same_results PROPERTIES LABELS "unit;io" PASS_REGULAR_EXPRESSION "10 passed, 0 failed")

if(MADEM_HAVE_FE_CONTACT)
  madem_add_gtest(NAME test_fe_table_exchange SOURCES io/test_fe_table_exchange.cpp LIBS madem_shared LABELS "unit;io;fe")
  target_compile_definitions(test_fe_table_exchange PRIVATE MADEM_FE_TABLE="${MADEM_FE_BINARY_DIR}/fe_written_table.h5"
                                                            MADEM_FE_CLI_TABLE="${MADEM_FE_BINARY_DIR}/cli_small.h5"
                                                            MADEM_FE_CLI_NP2_TABLE="${MADEM_FE_BINARY_DIR}/cli_small_np2.h5"
                                                            MADEM_FE_CLI_SPLIT_TABLE="${MADEM_FE_BINARY_DIR}/cli_small_np2_split.h5"
                                                            MADEM_FE_CLI_SPLIT_AGAIN_TABLE="${MADEM_FE_BINARY_DIR}/cli_small_np2_split_again.h5"
                                                            MADEM_FE_CLI_PERTURBED_TABLE="${MADEM_FE_BINARY_DIR}/cli_small_perturbed.h5")
  set_tests_properties(test_fe_table_exchange PROPERTIES FIXTURES_REQUIRED "fe_written_table;fe_cli_table")
endif()

# DEM engine
madem_add_gtest(NAME test_neighbor_list SOURCES dem/test_neighbor_list.cpp LIBS madem_dem LABELS "unit;dem" THREADS 1 2)
madem_add_gtest(NAME test_contact_laws SOURCES dem/test_contact_laws.cpp LIBS madem_dem LABELS "unit;dem;physics")
# the laws' cores as lane loops (omp simd; AVX2 where the CPU has it) against the laws, bit for bit
madem_add_gtest(NAME test_pair_lanes SOURCES dem/test_pair_lanes.cpp LIBS madem_dem LABELS "unit;dem;physics")
madem_add_gtest(NAME test_spring_kernels SOURCES dem/test_spring_kernels.cpp LIBS madem_dem LABELS "unit;dem;physics")
target_compile_options(test_spring_kernels PRIVATE -fopenmp-simd -fno-math-errno -fno-trapping-math -ffp-contract=off)
madem_add_gtest(NAME test_targeting SOURCES dem/test_targeting.cpp LIBS madem_dem LABELS "unit;dem;protocol")
madem_add_gtest(NAME test_engine SOURCES dem/test_engine.cpp LIBS madem_dem LABELS "unit;dem;physics" THREADS 1 2)

# Cross-check against Debian's LAMMPS (installed by the wrapper if missing; label `lammps`).
madem_add_gtest(NAME test_lammps_crosscheck SOURCES lammps/test_lammps_crosscheck.cpp LIBS madem_dem
                LABELS "lammps;dem;physics" WRAPPER ${CMAKE_CURRENT_SOURCE_DIR}/lammps/ensure_lammps.sh)
madem_add_gtest(NAME test_protocols SOURCES dem/test_protocols.cpp LIBS madem_dem LABELS "dem;protocol")
madem_add_gtest(NAME test_packing_validation SOURCES io/test_packing_validation.cpp LIBS madem_dem LABELS "unit;io;dem;reliability")

# madem-dem bad input: each fixture gives its message and a non-zero exit
set(dembad ${PROJECT_SOURCE_DIR}/tests/fixtures/dem)
foreach(case "bad_unknown_key:unknown key 'stiffness'" "bad_missing_table:no_such_table.h5: file not found"
              "bad_table_pair:no pair 'particle-glass'" "bad_modulus_mismatch:has E. = 69.6.* GPa but the materials here give"
              "bad_out_of_range:out of range" "bad_invalid_choice:invalid value 'johnson'"
              "bad_missing_section:missing required key 'substrate'")
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  add_test(NAME cli.madem_dem.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem> -DARGS=prepare^${dembad}/${name}.yaml^--check
                   -DEXPECT_RC=1 "-DEXPECT_REGEX=${name}.yaml:[0-9]+:[0-9]+: error: .*${regex}"
                   -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
  set_tests_properties(cli.madem_dem.${name} PROPERTIES LABELS "unit;cli;dem")
endforeach()
add_test(NAME cli.madem_dem.bad_packing
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem> -DARGS=indent^${dembad}/bad_packing.yaml^--check
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=small_prepare.yaml: not an HDF5 file"
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_dem.bad_packing PROPERTIES LABELS "unit;cli;dem")

# bad input of the indent and export protocols (command:fixture:expected message)
foreach(case "indent:bad_indent_particle:bad_indent_particle.yaml:14:16: particle_id 99999 is not in the packing"
              "indent:bad_indent_locations:bad_indent_locations.yaml:14:16: indent.particle_id cannot be combined with indent.locations"
              "indent:bad_indent_snapshot_key:bad_indent_snapshot_key.yaml:14:15: error: unknown key 'at_depth_nm' in section 'indent.snapshots'"
              "indent:bad_indent_random:bad_indent_random.yaml:14:23: error: value 0 for 'indent.locations.random' is out of range.*\n.*bad_indent_random.yaml:14:26: error: unknown key 'sed'.*\n.*bad_indent_random.yaml:15:14: error: invalid value 'first' for 'indent.targeting'"
              "indent:bad_indent_random_crowded:bad_indent_random_crowded.yaml:14:14: indent.locations: only [0-9]+ of 20 random spots could be placed 40.0+ nm apart"
              "export:bad_export_nothing:bad_export_nothing.yaml: export: give lammps_data and/or xyz"
              "contact:bad_marshall_hertz:bad_marshall_hertz.yaml:8:47: error: rolling law 'marshall' scales with the normal law's pull-off force and zero-load contact radius, which normal law 'hertz' does not provide"
              "contact:bad_contact_partner:bad_contact_partner.yaml:13:9: contact.partner_radius_nm .the indenter radius. is required for pair particle_indenter"
              "contact:bad_contact_radius:bad_contact_radius.yaml:14:14: contact.radius_nm: this contact has R. = 100 nm, but table pair 'particle-substrate' covers 7–13 nm\n.*bad_contact_radius.yaml:16:15: contact.output_dir: .*output directory exists and is not a directory"
              "indent:bad_second_document:bad_second_document.yaml:17:1: error: a second YAML document"
              "indent:bad_complex_key:bad_complex_key.yaml:14:5: error: a key in section 'indent' must be a plain name"
              "indent:bad_empty_output_dir:bad_empty_output_dir.yaml:15:15: indent.output_dir must not be empty"
              "indent:bad_spot_outside_box:bad_spot_outside_box.yaml:14:9: .x_nm, y_nm. = .999999, -1. lies outside the packing's box"
              "indent:bad_packing_device:bad_packing_device.yaml:13:12: indent.packing: /dev/zero: not a regular file"
              "prepare:bad_diameter_device:bad_diameter_device.yaml:15:18: prepare.diameter_file: /dev/zero: the diameter file must be a regular file"
              "indent:bad_tiny_time_step:bad_tiny_time_step.yaml:11:29: integration.time_step_ps: indent.max_time_ns .the guard on a cycle. would take .* steps .bound 1e12.")
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 command)
  list(GET parts 1 name)
  list(SUBLIST parts 2 -1 msg)
  string(REPLACE ";" ":" msg "${msg}")
  add_test(NAME cli.madem_dem.${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem> -DARGS=${command}^${dembad}/${name}.yaml^--check
                   -DEXPECT_RC=1 "-DEXPECT_REGEX=${msg}" -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
  set_tests_properties(cli.madem_dem.${name} PROPERTIES LABELS "unit;cli;dem;reliability")
endforeach()
add_test(NAME cli.madem_dem.config_not_a_regular_file
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem> -DARGS=indent^/dev/zero^--check
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=/dev/zero: error: a configuration must be a regular file"
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_dem.config_not_a_regular_file PROPERTIES LABELS "unit;cli;dem;reliability" TIMEOUT 20)
add_test(NAME cli.madem_dem.restart_without_checkpoint
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem>
                 -DARGS=indent^${dembad}/small_indent.yaml^--quiet^--restart^-o^${CMAKE_CURRENT_BINARY_DIR}/no_checkpoint_here
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=no_checkpoint_here/checkpoint.h5: no checkpoint to restart from"
                 -DEXPECT_ABSENT=${CMAKE_CURRENT_BINARY_DIR}/no_checkpoint_here
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_dem.restart_without_checkpoint PROPERTIES LABELS "unit;cli;dem")
add_test(NAME cli.madem_dem.unwritable_output
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem>
                 -DARGS=indent^${dembad}/small_indent.yaml^--quiet^-o^${dembad}/small_packing.h5/out
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=small_indent.yaml:18:15: indent.output_dir: .*small_packing.h5/out: output directory .*small_packing.h5 is not a directory"
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_dem.unwritable_output PROPERTIES LABELS "unit;cli;dem")
# One validation pass: every problem of config, table, packing, radii and output at once, by
# --check and by the run alike (nothing created)
foreach(case "bad_all_at_once:bad_all_at_once.yaml:12:34: error: unknown key 'stiffness'[^\n]*\n[^\n]*bad_all_at_once.yaml:4:8: error: [^\n]*no_such_table.h5: file not found[^\n]*\n[^\n]*bad_all_at_once.yaml:14:12: indent.packing: [^\n]*no_such_packing.h5: file not found[^\n]*\n[^\n]*bad_all_at_once.yaml:15:15: indent.output_dir: [^\n]*small_packing.h5: output directory exists and is not a directory"
             "bad_files_at_once:bad_files_at_once.yaml:4:8: error: [^\n]*no_such_table.h5: file not found[^\n]*\n[^\n]*bad_files_at_once.yaml:15:15: indent.output_dir: [^\n]*output directory exists and is not a directory[^\n]*\n[^\n]*bad_files_at_once.yaml:14:12: indent.packing: [^\n]*no_such_packing.h5: file not found"
             "bad_indenter_radius:bad_indenter_radius.yaml:17:14: contacts.particle_indenter: this run needs effective radii 7.5[0-9]*–12.3[0-9]* nm .particle radii [0-9.]+–[0-9.]+ nm, indenter radius 10000 nm., but table pair 'particle-indenter' covers 3–8.5 nm")
  string(FIND "${case}" ":" colon)
  string(SUBSTRING "${case}" 0 ${colon} name)
  math(EXPR colon "${colon} + 1")
  string(SUBSTRING "${case}" ${colon} -1 msg)
  foreach(mode check run)
    set(extra "^--check")
    if(mode STREQUAL "run")
      set(extra "^--quiet")
    endif()
    add_test(NAME cli.madem_dem.${name}_${mode}
             COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem> -DARGS=indent^${dembad}/${name}.yaml${extra}
                     -DEXPECT_RC=1 "-DEXPECT_REGEX=${msg}" -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
    set_tests_properties(cli.madem_dem.${name}_${mode} PROPERTIES LABELS "unit;cli;dem;reliability")
  endforeach()
endforeach()
foreach(target "dev_null:/dev/null:output directory exists and is not a directory"
               "a_file:${dembad}/small_packing.h5:output directory exists and is not a directory")
  string(REPLACE ":" ";" parts "${target}")
  list(GET parts 0 name)
  list(GET parts 1 path)
  list(GET parts 2 msg)
  add_test(NAME cli.madem_dem.output_dir_${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem> -DARGS=indent^${dembad}/small_indent.yaml^--check^-o^${path}
                   -DEXPECT_RC=1 "-DEXPECT_REGEX=small_indent.yaml:18:15: indent.output_dir: ${path}: ${msg}"
                   -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
  set_tests_properties(cli.madem_dem.output_dir_${name} PROPERTIES LABELS "unit;cli;dem;reliability")
endforeach()
# Output claims (lock with the holder's pid, refusal of a finished run's results, --overwrite
# with the manifest) and failed writes of every program and output kind (fault point, tmpfs)
add_test(NAME reliability.output_claims
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reliability/check_output_claims.sh $<TARGET_FILE:madem-dem>
                 ${dembad}/small_indent.yaml ${dembad}/small_export.yaml ${CMAKE_CURRENT_BINARY_DIR}/output_claims)
set_tests_properties(reliability.output_claims PROPERTIES LABELS "dem;cli;reliability"
                     PASS_REGULAR_EXPRESSION "output claims hold")
add_test(NAME reliability.write_faults
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reliability/check_write_faults.sh $<TARGET_FILE:madem-dem>
                 $<TARGET_FILE:madem-table> ${dembad} ${PROJECT_SOURCE_DIR}/tests/fixtures/good_config/silica_md_w7.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/write_faults)
set_tests_properties(reliability.write_faults PROPERTIES LABELS "dem;cli;io;reliability"
                     PASS_REGULAR_EXPRESSION "failed writes are clean errors .17 cases.")

# End to end on the shipped small packing: madem-dem indent, then the plotting script.
add_test(NAME cli.madem_dem.indent_small
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:madem-dem>
                 -DARGS=indent^${dembad}/small_indent.yaml^--quiet^--overwrite^-o^${CMAKE_CURRENT_BINARY_DIR}/small_indent_out
                 -DEXPECT_RC=0 "-DEXPECT_REGEX=indent: 2 cycle\\(s\\); cycle 1 max depth [0-9.]+ nm at 15[0-9.]+ nN"
                 -P ${PROJECT_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(cli.madem_dem.indent_small PROPERTIES LABELS "dem;cli;protocol" FIXTURES_SETUP small_indent)
# The run states what its table says about its own errors over the radii it meets (a table
# without estimates: "not stated"; with them: tests/dem/check_contact_protocol.py).
add_test(NAME cli.madem_dem.indent_small_uncertainty COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/small_indent_out/summary.txt)
set_tests_properties(cli.madem_dem.indent_small_uncertainty PROPERTIES LABELS "dem;cli;protocol" FIXTURES_REQUIRED small_indent
                     PASS_REGULAR_EXPRESSION "table uncertainty, contacts.particle_indenter \\(pair 'particle-indenter', R\\* 3.898-4.862 nm\\): not stated")
add_test(NAME plot.indent_small COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/pipelines/scripts/plot_indent.py
                                        ${CMAKE_CURRENT_BINARY_DIR}/small_indent_out)
set_tests_properties(plot.indent_small PROPERTIES LABELS "plot;protocol" FIXTURES_REQUIRED small_indent
                     PASS_REGULAR_EXPRESSION "wrote .*load_curve.png and .*energy.png")
# Snapshots: read by VTK's own reader (python3-vtk9) and matched against their LAMMPS dumps;
# the dumps read back by LAMMPS read_dump.
add_test(NAME io.snapshots_vtk
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/ensure_package.sh python3-vtk9 /usr/bin/python3
                 ${CMAKE_CURRENT_SOURCE_DIR}/io/check_snapshots.py ${CMAKE_CURRENT_BINARY_DIR}/small_indent_out)
set_tests_properties(io.snapshots_vtk PROPERTIES LABELS "io;dem;protocol" FIXTURES_REQUIRED small_indent
                     PASS_REGULAR_EXPRESSION "snapshots agree")
add_test(NAME lammps.read_dump_snapshot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/ensure_lammps.sh ${CMAKE_CURRENT_SOURCE_DIR}/lammps/check_read_dump.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/small_indent_out/snapshots/snapshot_0001.dump ${CMAKE_CURRENT_BINARY_DIR}/lammps_dump)
set_tests_properties(lammps.read_dump_snapshot PROPERTIES LABELS "lammps;dem;io" FIXTURES_REQUIRED small_indent
                     PASS_REGULAR_EXPRESSION "read_dump agrees")
# Checkpoint/restart: SIGKILL after a checkpoint, --restart, outputs identical to an uninterrupted run.
add_test(NAME cli.madem_dem.restart_after_sigkill
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dem/check_restart.sh $<TARGET_FILE:madem-dem>
                 ${dembad}/small_indent_restart.yaml ${CMAKE_CURRENT_BINARY_DIR}/restart_test)
set_tests_properties(cli.madem_dem.restart_after_sigkill PROPERTIES LABELS "dem;cli;protocol;restart"
                     PASS_REGULAR_EXPRESSION "restart reproduces the uninterrupted run")
add_test(NAME cli.madem_dem.corrupt_checkpoint
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dem/check_corrupt_checkpoint.sh $<TARGET_FILE:madem-dem>
                 ${dembad}/small_indent_restart.yaml ${CMAKE_CURRENT_BINARY_DIR}/corrupt_checkpoint)
set_tests_properties(cli.madem_dem.corrupt_checkpoint PROPERTIES LABELS "dem;cli;restart;reliability"
                     PASS_REGULAR_EXPRESSION "corrupt checkpoints are refused with the field named, changed bytes by the seal")
# the fixture compacts for 15000 steps and checkpoints every 250: stopped 600 steps into a stage,
# the last checkpoint is 100 steps back in that stage
foreach(stage_stop "0:600" "1:15600")
  string(REPLACE ":" ";" parts "${stage_stop}")
  list(GET parts 0 stage)
  list(GET parts 1 stop)
  add_test(NAME cli.madem_dem.prepare_restart_stage${stage}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dem/check_prepare_restart.sh $<TARGET_FILE:madem-dem>
                   ${dembad}/small_prepare_restart.yaml ${CMAKE_CURRENT_BINARY_DIR}/prepare_restart_${stage} ${stage} ${stop})
  set_tests_properties(cli.madem_dem.prepare_restart_stage${stage} PROPERTIES LABELS "dem;cli;protocol;restart"
                       PASS_REGULAR_EXPRESSION "restart reproduces the uninterrupted preparation")
endforeach()
madem_add_gtest(NAME test_atomic_strain SOURCES dem/test_atomic_strain.cpp LIBS madem_dem LABELS "unit;dem;physics")
# The `contact` protocol: every shipped table as the engine applies it (against the table read
# independently with h5py), and the analytic JKR/DMT laws against their closed forms.
file(GLOB madem_shipped_tables ${PROJECT_SOURCE_DIR}/tables/silica_*.h5)
add_test(NAME dem.contact_tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dem/check_contact_protocol.py tables
                                         $<TARGET_FILE:madem-dem> ${madem_shipped_tables} ${CMAKE_CURRENT_BINARY_DIR}/contact_tables)
set_tests_properties(dem.contact_tables PROPERTIES LABELS "dem;physics;protocol;table" PASS_REGULAR_EXPRESSION "all checks passed")
add_test(NAME dem.contact_analytic COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dem/check_contact_protocol.py analytic
                                           $<TARGET_FILE:madem-dem> ${CMAKE_CURRENT_BINARY_DIR}/contact_analytic)
set_tests_properties(dem.contact_analytic PROPERTIES LABELS "dem;physics;protocol" PASS_REGULAR_EXPRESSION "all checks passed")
add_test(NAME lammps.contact_jkr
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/ensure_lammps.sh /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lammps/check_contact_jkr.py
                 $<TARGET_FILE:madem-dem> ${CMAKE_CURRENT_BINARY_DIR}/lammps_contact_jkr)
set_tests_properties(lammps.contact_jkr PROPERTIES LABELS "lammps;dem;physics;protocol"
                     PASS_REGULAR_EXPRESSION "contact protocol agrees with LAMMPS pair granular")
add_test(NAME lammps.read_data_export
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lammps/ensure_lammps.sh ${CMAKE_CURRENT_SOURCE_DIR}/lammps/check_read_data.sh
                 $<TARGET_FILE:madem-dem> ${dembad}/small_export.yaml ${CMAKE_CURRENT_BINARY_DIR}/lammps_export)
set_tests_properties(lammps.read_data_export PROPERTIES LABELS "lammps;dem;io" PASS_REGULAR_EXPRESSION "read_data agrees")

# Campaigns (Snakemake): the smoke campaign end to end, and the paper campaign's graph under the
# Slurm profile (dry run: no cluster needed).
add_test(NAME pipeline.smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/run_smoke.sh ${CMAKE_BINARY_DIR}
                                     ${CMAKE_CURRENT_BINARY_DIR}/smoke_campaign)
set_tests_properties(pipeline.smoke PROPERTIES LABELS "pipeline;protocol" PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "smoke campaign: report and 8 figures")
add_test(NAME pipeline.hostile_campaign COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/check_hostile_campaign.sh ${CMAKE_BINARY_DIR}
                                                ${CMAKE_CURRENT_BINARY_DIR}/hostile_campaign)
set_tests_properties(pipeline.hostile_campaign PROPERTIES LABELS "pipeline;reliability"
                     PASS_REGULAR_EXPRESSION "hostile campaign values are data")
# The smoke campaign through the Slurm profile on a one-node Slurm cluster started by the test
# (installs slurm-wlm and munge where missing): jobs, resources, bits against the local run, a
# failed job named, the rerun doing only what is missing.
add_test(NAME pipeline.slurm_campaign
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/support/ensure_package.sh munge
                 ${CMAKE_CURRENT_SOURCE_DIR}/support/ensure_package.sh slurm-wlm
                 ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/check_slurm_campaign.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_campaign)
set_tests_properties(pipeline.slurm_campaign PROPERTIES LABELS "pipeline;slurm" PROCESSORS 2 TIMEOUT 1500
                     PASS_REGULAR_EXPRESSION "slurm campaign: [0-9]+ jobs through Slurm")
add_test(NAME pipeline.slurm_dry_run
         COMMAND snakemake -s ${PROJECT_SOURCE_DIR}/pipelines/Snakefile
                 --configfile ${PROJECT_SOURCE_DIR}/pipelines/campaigns/paper.yaml
                 --config out_dir=${CMAKE_CURRENT_BINARY_DIR}/paper_dry_run bin_dir=${CMAKE_BINARY_DIR}
                 --profile ${PROJECT_SOURCE_DIR}/pipelines/profiles/slurm --directory ${CMAKE_CURRENT_BINARY_DIR} -n)
set_tests_properties(pipeline.slurm_dry_run PROPERTIES LABELS "pipeline;unit"
                     PASS_REGULAR_EXPRESSION "report +1 +1 +1")

# Tests that do not choose a thread count run on one thread, so that ctest -j never
# oversubscribes the cores with OpenMP teams (see madem_add_gtest).
get_property(all_tests DIRECTORY PROPERTY TESTS)
foreach(t ${all_tests})
  get_test_property(${t} ENVIRONMENT env)
  if(NOT env)
    set_tests_properties(${t} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  endif()
endforeach()
