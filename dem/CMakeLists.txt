# dem/: the OpenMP DEM engine. OpenMP::OpenMP_CXX is linked on DEM targets only.
add_library(madem_dem STATIC
  src/particles.cpp
  src/neighbor/neighbor_list.cpp
  src/contact/normal_law.cpp
  src/contact/friction_laws.cpp
  src/contact/contact_model.cpp
  src/engine.cpp)
add_library(madem::dem ALIAS madem_dem)
target_include_directories(madem_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(madem_dem PUBLIC madem_shared Eigen3::Eigen OpenMP::OpenMP_CXX)
madem_warnings(madem_dem)
