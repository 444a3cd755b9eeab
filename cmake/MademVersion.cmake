# Provenance: version and git commit baked into every program and every file it writes.
find_package(Git QUIET)
set(MADEM_GIT_COMMIT "unknown")
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --abbrev=40
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  OUTPUT_VARIABLE MADEM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(NOT MADEM_GIT_COMMIT)
    set(MADEM_GIT_COMMIT "unknown")
  endif()
endif()
