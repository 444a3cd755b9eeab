# shared/: the project's common library (no deal.II, no OpenMP).
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)

add_library(madem_shared STATIC ${MADEM_SHARED_SOURCES})
add_library(madem::shared ALIAS madem_shared)
target_include_directories(madem_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(madem_shared SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(madem_shared PUBLIC ${HDF5_C_LIBRARIES} yaml-cpp)
target_compile_definitions(madem_shared PRIVATE MADEM_VERSION_STRING="${PROJECT_VERSION}")
include(${PROJECT_SOURCE_DIR}/cmake/MademGitCommitTarget.cmake)
madem_add_git_commit_header(madem_shared ${PROJECT_SOURCE_DIR} "${MADEM_GIT_COMMIT}")
madem_warnings(madem_shared)

add_executable(madem-table apps/madem_table.cpp)
target_link_libraries(madem-table PRIVATE madem_shared CLI11::CLI11)
madem_warnings(madem-table)
