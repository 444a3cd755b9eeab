# Runs fe_contact/ as a separately configured sub-build when deal.II 9.4 is available and
# includes its tests in this project's CTest tree (labels unit/fe/...).
if(MADEM_BUILD_FE_CONTACT STREQUAL "OFF")
  message(STATUS "fe_contact: disabled (MADEM_BUILD_FE_CONTACT=OFF)")
  return()
endif()
find_package(deal.II 9.4 QUIET HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT deal.II_FOUND)
  if(MADEM_BUILD_FE_CONTACT STREQUAL "ON")
    message(FATAL_ERROR "fe_contact: deal.II 9.4 not found (apt-get install libdeal.ii-dev)")
  endif()
  message(STATUS "fe_contact: deal.II not found, FE stage skipped (shared/ and dem/ still build)")
  return()
endif()
message(STATUS "fe_contact: deal.II ${DEAL_II_PACKAGE_VERSION} found, building it as a sub-build")

include(ExternalProject)
set(fe_binary_dir ${CMAKE_BINARY_DIR}/fe_contact)
ExternalProject_Add(fe_contact
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/fe_contact
  BINARY_DIR ${fe_binary_dir}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DMADEM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
             -DMADEM_GIT_COMMIT=${MADEM_GIT_COMMIT} -DMADEM_VERSION=${PROJECT_VERSION}
             -Ddeal.II_DIR=${deal.II_DIR}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  TEST_COMMAND "")
set(MADEM_FE_BINARY_DIR ${fe_binary_dir} PARENT_SCOPE)
set(MADEM_HAVE_FE_CONTACT ON PARENT_SCOPE)

# Include the sub-build's tests (they exist once it has been built).
file(WRITE ${CMAKE_BINARY_DIR}/fe_contact_tests.cmake
     "if(EXISTS \"${fe_binary_dir}/CTestTestfile.cmake\")\n  subdirs(\"${fe_binary_dir}\")\nendif()\n")
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_BINARY_DIR}/fe_contact_tests.cmake)
