# The shared/ library sources, listed once for the top-level build and the fe_contact sub-build.
set(MADEM_SHARED_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/src/contact_theory/jkr.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/contact_theory/maugis_dugdale.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/contact_theory/lj_elastic_sphere.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/hdf5/h5.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/io/atomic_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/io/output_claim.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/table/contact_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/table/error_estimates.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/table/branch_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/table/table_io.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/table/interpolator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/table/pair_spec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/table/analytic_table.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/config/schema.cpp)
