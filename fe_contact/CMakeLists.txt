# fe_contact/: stage 1, the deal.II finite-element contact calibrator.
#
# A separately configured project: deal.II 9.4's old-style macros set the compiler and build
# type for everything in the project that calls them, so they are confined here. The
# top-level build runs this as an ExternalProject (fe_contact/cmake_bridge) and includes its
# tests in the top-level CTest run; it can also be configured on its own:
#   cmake -S fe_contact -B build-fe -DMADEM_SOURCE_DIR=$PWD && cmake --build build-fe
#
# HDF5: deal.II links Debian's MPI HDF5 (libhdf5-openmpi). Linking the serial HDF5 as well
# would give two copies of every H5* symbol, so the shared/ sources are compiled once more
# here against deal.II's HDF5. The file format is the same; the test table_exchange checks a
# table written by each side is read by the other.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT DEAL_II_WITH_PETSC OR NOT DEAL_II_WITH_HDF5)
  message(FATAL_ERROR "fe_contact needs deal.II with PETSc and HDF5 (Debian libdeal.ii-dev has both)")
endif()
deal_ii_initialize_cached_variables()
project(madem_fe_contact CXX)

get_filename_component(_default_src "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
set(MADEM_SOURCE_DIR "${_default_src}" CACHE PATH "MADEM source tree")
set(MADEM_GIT_COMMIT "unknown" CACHE STRING "git commit for provenance")
set(MADEM_VERSION "0.1.0" CACHE STRING "MADEM version")

find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
enable_testing()

# shared/ compiled against deal.II's (MPI) HDF5
include(${MADEM_SOURCE_DIR}/shared/sources.cmake)
add_library(madem_shared_fe STATIC ${MADEM_SHARED_SOURCES})
target_include_directories(madem_shared_fe PUBLIC ${MADEM_SOURCE_DIR}/shared/include)
target_link_libraries(madem_shared_fe yaml-cpp)  # plain signature: deal_ii_setup_target uses it
target_compile_definitions(madem_shared_fe PRIVATE MADEM_VERSION_STRING="${MADEM_VERSION}")
include(${MADEM_SOURCE_DIR}/cmake/MademGitCommitTarget.cmake)  # the commit of each build
madem_add_git_commit_header(madem_shared_fe ${MADEM_SOURCE_DIR} "${MADEM_GIT_COMMIT}")
deal_ii_setup_target(madem_shared_fe)

# The FE calibrator: mesh, axisymmetric Neo-Hookean + Sauer–Li problem, path following, tables.
add_library(madem_fe STATIC src/sphere_mesh.cc src/elastic_law.cc src/sphere_plane_contact.cc src/path_following.cc src/calibration.cc
            src/parallel_radii.cc src/linear_solver.cc)
target_include_directories(madem_fe PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(madem_fe madem_shared_fe)
target_compile_options(madem_fe PRIVATE -Wall -Wextra)
deal_ii_setup_target(madem_fe)

add_executable(fe_contact apps/fe_contact.cc)
target_link_libraries(fe_contact madem_fe madem_shared_fe)
target_compile_options(fe_contact PRIVATE -Wall -Wextra)
deal_ii_setup_target(fe_contact)

# Tests (GoogleTest), labelled like the top-level ones.
function(fe_test name)
  add_executable(${name} tests/${name}.cc tests/mpi_gtest_main.cc)
  target_link_libraries(${name} madem_fe madem_shared_fe GTest::gtest)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE MADEM_SOURCE_DIR="${MADEM_SOURCE_DIR}")
  deal_ii_setup_target(${name})
  add_test(NAME fe.${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fe.${name} PROPERTIES LABELS "${ARGN}" TIMEOUT 600)
endfunction()
fe_test(test_lj_half_space unit fe physics)
fe_test(test_neo_hookean unit fe physics)
fe_test(test_elastic_laws unit fe physics)
fe_test(test_table_exchange unit fe io)
fe_test(test_sphere_plane fe physics)
fe_test(test_linear_solvers unit fe)
set_tests_properties(fe.test_linear_solvers PROPERTIES ENVIRONMENT "GTEST_FILTER=-*OnTwoRanks*")
set_tests_properties(fe.test_table_exchange PROPERTIES FIXTURES_SETUP fe_written_table)

# Command line: a small table end to end (read back by madem's reader), bad input → message
# naming file:line:column, exit 1, no output file.
set(fe_fixtures ${MADEM_SOURCE_DIR}/tests/fixtures/fe)
add_test(NAME fe.cli.small_table
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:fe_contact>
                 -DARGS=run^${fe_fixtures}/small.yaml^-o^${CMAKE_CURRENT_BINARY_DIR}/cli_small.h5^--quiet^--overwrite
                 -DEXPECT_RC=0 "-DEXPECT_REGEX=^$"
                 -P ${MADEM_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(fe.cli.small_table PROPERTIES LABELS "fe;cli" TIMEOUT 600 FIXTURES_SETUP fe_cli_table)
# The same table with every freed heap block overwritten (glibc MALLOC_PERTURB_): a read of freed
# memory then changes the result (test_fe_table_exchange compares the bits with cli_small.h5).
# A dangling reference into the path's states did that: 14 % on a jump-in approach of this case.
add_test(NAME fe.cli.small_table_freed_memory_overwritten
         COMMAND ${CMAKE_COMMAND} -E env MALLOC_PERTURB_=165 $<TARGET_FILE:fe_contact>
                 run ${fe_fixtures}/small.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/cli_small_perturbed.h5 --quiet --overwrite)
set_tests_properties(fe.cli.small_table_freed_memory_overwritten PROPERTIES LABELS "fe;cli;reliability" TIMEOUT 600
                     FIXTURES_SETUP fe_cli_table)
# ... and under valgrind memcheck: no invalid read or write, no use of an uninitialised value (slow)
find_program(MADEM_VALGRIND valgrind)
if(MADEM_VALGRIND)
  add_test(NAME fe.cli.small_table_memcheck
           COMMAND ${MADEM_VALGRIND} --tool=memcheck --error-exitcode=1 --errors-for-leak-kinds=none
                   $<TARGET_FILE:fe_contact> run ${fe_fixtures}/small.yaml
                   -o ${CMAKE_CURRENT_BINARY_DIR}/cli_small_memcheck.h5 --quiet --overwrite)
  set_tests_properties(fe.cli.small_table_memcheck PROPERTIES LABELS "fe;cli;reliability;slow" TIMEOUT 1800)
endif()
foreach(kind unknown_key out_of_range invalid_reference missing_key invalid_choice)
  add_test(NAME fe.cli.rejects_${kind}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:fe_contact>
                   -DARGS=run^${fe_fixtures}/bad_${kind}.yaml^-o^${CMAKE_CURRENT_BINARY_DIR}/bad_${kind}.h5
                   -DEXPECT_RC=1 "-DEXPECT_REGEX=bad_${kind}.yaml:[0-9]+:[0-9]+: error: .*\\[${kind}\\]"
                   -DEXPECT_ABSENT=${CMAKE_CURRENT_BINARY_DIR}/bad_${kind}.h5
                   -P ${MADEM_SOURCE_DIR}/tests/run_expect.cmake)
  set_tests_properties(fe.cli.rejects_${kind} PROPERTIES LABELS "unit;fe;cli")
endforeach()
# `fe_contact run --help` lists every specification key (the README points users there).
add_test(NAME fe.cli.run_help_lists_keys
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:fe_contact> -DARGS=run^--help -DEXPECT_RC=0
                 "-DEXPECT_REGEX=Specification keys:.*fe_material: one of neo_hookean linear_elastic.*surface_element_over_z0"
                 -P ${MADEM_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(fe.cli.run_help_lists_keys PROPERTIES LABELS "unit;fe;cli")
add_test(NAME fe.cli.unwritable_output
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:fe_contact>
                 -DARGS=run^${fe_fixtures}/small.yaml^-o^${CMAKE_CURRENT_BINARY_DIR}/no_such_dir/out.h5
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=out.h5: output directory .*no_such_dir. does not exist"
                 -DEXPECT_ABSENT=${CMAKE_CURRENT_BINARY_DIR}/no_such_dir/out.h5
                 -P ${MADEM_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(fe.cli.unwritable_output PROPERTIES LABELS "unit;fe;cli")
# Validation before any radius: duplicate pair names, an FE ν taken from an incompressible
# material (reported at that material), ν at its documented bound 0.499 accepted
foreach(case "bad_duplicate_pair:1:bad_duplicate_pair.yaml:12:11: error: pair name 'particle-substrate' is used twice .first at line 8."
             "bad_material_poisson:1:bad_material_poisson.yaml:6:[0-9]+: error: FE Poisson ratio .taken from material 'rubber'"
             "good_poisson_bound:0:good_poisson_bound.yaml: valid")
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 rc)
  list(SUBLIST parts 2 -1 msg)
  string(REPLACE ";" ":" msg "${msg}")
  add_test(NAME fe.cli.check_${name}
           COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:fe_contact>
                   -DARGS=check^${fe_fixtures}/${name}.yaml^-o^${CMAKE_CURRENT_BINARY_DIR}/check_${name}.h5
                   -DEXPECT_RC=${rc} "-DEXPECT_REGEX=${msg}" -P ${MADEM_SOURCE_DIR}/tests/run_expect.cmake)
  set_tests_properties(fe.cli.check_${name} PROPERTIES LABELS "unit;fe;cli;reliability")
endforeach()
add_test(NAME fe.cli.all_at_once
         COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:fe_contact>
                 -DARGS=run^${fe_fixtures}/bad_unknown_key.yaml^-o^${fe_fixtures}/small.yaml^--paths^${fe_fixtures}/small.yaml
                 -DEXPECT_RC=1 "-DEXPECT_REGEX=bad_unknown_key.yaml:[0-9]+:[0-9]+: error: [^\n]*unknown_key[^\n]*\n.*small.yaml: exists .an earlier run's result.[^\n]*\n--paths .*small.yaml: output directory exists and is not a directory"
                 -P ${MADEM_SOURCE_DIR}/tests/run_expect.cmake)
set_tests_properties(fe.cli.all_at_once PROPERTIES LABELS "unit;fe;cli;reliability")
add_test(NAME fe.cli.write_faults
         COMMAND ${MADEM_SOURCE_DIR}/tests/reliability/check_fe_faults.sh $<TARGET_FILE:fe_contact> ${fe_fixtures}/small.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/write_faults)
set_tests_properties(fe.cli.write_faults PROPERTIES LABELS "fe;cli;reliability" TIMEOUT 900
                     PASS_REGULAR_EXPRESSION "fe_contact: failed writes are clean errors")

# Full-resolution physics checks (ctest -L slow; not in CI)
fe_test(test_fe_vs_lj_oracle slow fe physics)
set_tests_properties(fe.test_fe_vs_lj_oracle PROPERTIES TIMEOUT 7200)
# Analytic limits: the DMT side is small enough for CI, Hertz (R/z0 = 3000) and JKR (λ ≈ 5) are
# not (separate entries, so that `ctest -L slow -j2` runs them side by side).
fe_test(test_fe_analytic_limits fe physics)
set_tests_properties(fe.test_fe_analytic_limits PROPERTIES ENVIRONMENT "GTEST_FILTER=*DmtSide*")
foreach(part hertz:*Hertz* jkr_side:*JkrSide* jkr_limit:*JkrLimit*)
  string(REPLACE ":" ";" part "${part}")
  list(GET part 0 name)
  list(GET part 1 filter)
  add_test(NAME fe.test_fe_analytic_limits.${name} COMMAND test_fe_analytic_limits --gtest_filter=${filter}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fe.test_fe_analytic_limits.${name} PROPERTIES LABELS "slow;fe;physics" TIMEOUT 7200)
endforeach()

# Radii distributed over two MPI ranks give the same table as the serial run (compared by the
# top-level test test_fe_table_exchange). Open MPI refuses root without these variables.
find_program(MADEM_MPIEXEC NAMES mpirun mpiexec)
if(MADEM_MPIEXEC)
  add_test(NAME fe.cli.two_ranks
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                   ${MADEM_MPIEXEC} -np 2 --oversubscribe $<TARGET_FILE:fe_contact>
                   run ${fe_fixtures}/small.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/cli_small_np2.h5 --quiet --overwrite)
  set_tests_properties(fe.cli.two_ranks PROPERTIES LABELS "fe;cli" TIMEOUT 600 PROCESSORS 2 FIXTURES_SETUP fe_cli_table)
  # Each radius with its cells split over both ranks: the serial table to round-off (compared by
  # test_fe_table_exchange too).
  add_test(NAME fe.cli.two_ranks_per_radius
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                   ${MADEM_MPIEXEC} -np 2 --oversubscribe $<TARGET_FILE:fe_contact>
                   run ${fe_fixtures}/small.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/cli_small_np2_split.h5
                   --processes-per-radius 2 --quiet --overwrite)
  set_tests_properties(fe.cli.two_ranks_per_radius PROPERTIES LABELS "fe;cli" TIMEOUT 600 PROCESSORS 2 FIXTURES_SETUP fe_cli_table)
  # ... and run again, the same bits (test_fe_table_exchange compares the two)
  add_test(NAME fe.cli.two_ranks_per_radius_again
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                   ${MADEM_MPIEXEC} -np 2 --oversubscribe $<TARGET_FILE:fe_contact>
                   run ${fe_fixtures}/small.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/cli_small_np2_split_again.h5
                   --processes-per-radius 2 --quiet --overwrite)
  set_tests_properties(fe.cli.two_ranks_per_radius_again PROPERTIES LABELS "fe;cli" TIMEOUT 600 PROCESSORS 2
                       FIXTURES_SETUP fe_cli_table DEPENDS fe.cli.two_ranks_per_radius)
  # Bad input under mpirun: the message once (every rank finds it; the first reports it), exit 1,
  # no output file.
  add_test(NAME fe.cli.two_ranks_rejects_unknown_key
           COMMAND ${CMAKE_COMMAND} -DCMD=${MADEM_MPIEXEC}
                   -DARGS=-np^2^--oversubscribe^$<TARGET_FILE:fe_contact>^run^${fe_fixtures}/bad_unknown_key.yaml^-o^${CMAKE_CURRENT_BINARY_DIR}/bad_np2.h5
                   -DEXPECT_RC=1 "-DEXPECT_REGEX=bad_unknown_key.yaml:[0-9]+:[0-9]+: error: [^\n]*\\[unknown_key\\]" -DEXPECT_COUNT=1
                   -DEXPECT_ABSENT=${CMAKE_CURRENT_BINARY_DIR}/bad_np2.h5
                   -P ${MADEM_SOURCE_DIR}/tests/run_expect.cmake)
  set_tests_properties(fe.cli.two_ranks_rejects_unknown_key PROPERTIES LABELS "unit;fe;cli" PROCESSORS 2
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # Error bars and node checks (format 1.1) recomputed from outside with separate coarse and
  # midpoint runs (h5py, numpy, the Python interpolant of check_contact_protocol.py); the
  # failing interval split once; one rank = two ranks bit for bit.
  add_test(NAME fe.cli.error_estimates
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                   /usr/bin/python3 ${MADEM_SOURCE_DIR}/tests/io/check_fe_error_estimates.py $<TARGET_FILE:fe_contact>
                   ${fe_fixtures}/small.yaml ${MADEM_MPIEXEC} ${CMAKE_CURRENT_BINARY_DIR}/error_estimates)
  set_tests_properties(fe.cli.error_estimates PROPERTIES LABELS "fe;cli;physics" TIMEOUT 900 PROCESSORS 2)
  # One radius with its cells split over two ranks gives the serial path (test_linear_solvers).
  add_test(NAME fe.test_linear_solvers.two_ranks
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                   ${MADEM_MPIEXEC} -np 2 --oversubscribe $<TARGET_FILE:test_linear_solvers> --gtest_filter=*OnTwoRanks*
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(fe.test_linear_solvers.two_ranks PROPERTIES LABELS "unit;fe" TIMEOUT 600 PROCESSORS 2)
endif()
