# MADEM — multiscale adhesive DEM toolchain.
#
# Top-level build: shared/ (common library: units, contact theory, HDF5 contact
# tables, validated YAML) and dem/ build with the system compiler and serial
# HDF5, no deal.II needed. fe_contact/ needs deal.II 9.4, whose old-style CMake
# macros (deal_ii_initialize_cached_variables) would impose deal.II's compiler
# and build type on the whole project, so it is configured as a separate
# sub-build (ExternalProject) in ${CMAKE_BINARY_DIR}/fe_contact and its tests
# are included into this project's CTest tree. See ARCHITECTURE.md.
cmake_minimum_required(VERSION 3.25)
project(madem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

set(MADEM_BUILD_FE_CONTACT AUTO CACHE STRING "Build the deal.II FE calibrator sub-build: AUTO (if deal.II 9.4 is found), ON, OFF")
option(MADEM_NATIVE "Compile with -march=native (not for binaries shared between machines)" OFF)
option(MADEM_WERROR "Treat warnings in project code as errors" OFF)
option(MADEM_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; compile the rest with -fsanitize=fuzzer-no-link)" OFF)

include(cmake/MademWarnings.cmake)
include(cmake/MademVersion.cmake)

# --- dependencies (Debian 12 packages; see scripts/install-deps.sh) ----------
# Serial HDF5 for shared/ and dem/. fe_contact/ compiles the same table sources
# against deal.II's MPI HDF5 (libhdf5-openmpi); the file format is identical.
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "MADEM: found a parallel HDF5 (${HDF5_C_LIBRARIES}) for shared/dem; "
                      "install libhdf5-dev (serial) or pass -DHDF5_C_COMPILER_EXECUTABLE=/usr/bin/h5cc")
endif()
find_package(yaml-cpp REQUIRED)   # 0.7 exports target `yaml-cpp`
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)

enable_testing()
include(cmake/MademTesting.cmake)
find_package(GTest REQUIRED)

add_subdirectory(shared)
add_subdirectory(dem)
add_subdirectory(bench)
add_subdirectory(fe_contact/cmake_bridge)
add_subdirectory(tests)
if(MADEM_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
