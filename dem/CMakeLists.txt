# dem/: the OpenMP DEM engine and runner. OpenMP::OpenMP_CXX is linked on DEM targets only.
add_library(madem_dem STATIC
  src/particles.cpp
  src/neighbor/neighbor_list.cpp
  src/neighbor/spatial_order.cpp
  src/contact/normal_law.cpp
  src/contact/friction_laws.cpp
  src/contact/contact_model.cpp
  src/contact/pair_lanes.cpp
  src/engine.cpp
  src/config/run_config.cpp
  src/config/protocol_settings.cpp
  src/io/packing_io.cpp
  src/io/sha256.cpp
  src/io/sealed_file.cpp
  src/io/array_io.cpp
  src/io/checkpoint_io.cpp
  src/io/snapshot_io.cpp
  src/protocols/protocol_schemas.cpp
  src/protocols/prepare.cpp
  src/protocols/indent.cpp
  src/protocols/indent_spot.cpp
  src/protocols/targeting.cpp
  src/protocols/export.cpp
  src/protocols/contact.cpp
  src/protocols/run_checks.cpp
  src/analysis/atomic_strain.cpp)
add_library(madem::dem ALIAS madem_dem)
target_include_directories(madem_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(madem_dem PUBLIC madem_shared Eigen3::Eigen OpenMP::OpenMP_CXX)
madem_warnings(madem_dem)
# No fused multiply-adds anywhere in the engine: the lane kernel's AVX-512 / AVX2 clones have
# them, and the per-contact path would have them under MADEM_NATIVE; both must give the bits of
# the x86-64 baseline, which has none. The lane kernel also needs vectorised square roots (no
# errno) and selects (no traps). Never through link-time optimisation: in a build with
# CMAKE_INTERPROCEDURAL_OPTIMIZATION this file's kernels made the FE benchmark 2.4× slower, the
# same build with this file alone outside LTO ran at its usual speed (bench/RESULTS.md 2026-12-24).
target_compile_options(madem_dem PRIVATE -ffp-contract=off)
set_source_files_properties(src/contact/pair_lanes.cpp PROPERTIES
  COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-fno-trapping-math;-fno-lto")

add_executable(madem-dem apps/madem_dem.cpp)
target_link_libraries(madem-dem PRIVATE madem_dem CLI11::CLI11)
madem_warnings(madem-dem)
