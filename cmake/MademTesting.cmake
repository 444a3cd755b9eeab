# madem_add_gtest(NAME name SOURCES ... LIBS ... LABELS ... [THREADS 1 2] [WRAPPER script])
# Registers one CTest test per thread count (OMP_NUM_THREADS), prefixed by the
# label set so that `ctest -L unit` selects the fast subset.
function(madem_add_gtest)
  cmake_parse_arguments(T "" "NAME;TIMEOUT;WRAPPER" "SOURCES;LIBS;LABELS;THREADS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  madem_warnings(${T_NAME})
  target_compile_definitions(${T_NAME} PRIVATE
    MADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MADEM_TEST_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(NOT T_THREADS)
    set(T_THREADS 1)
  endif()
  # A test that runs n threads claims n of ctest's -j slots (PROCESSORS), so two OpenMP tests
  # never share the cores: oversubscribed spinning barriers made a 0.5 s test take minutes.
  # Every variant claims the largest count because the tests themselves may switch threads.
  # Passive waiting: a test machine's cores may be shared; idle threads sleep instead of spin.
  list(SORT T_THREADS COMPARE NATURAL ORDER DESCENDING)
  list(GET T_THREADS 0 max_threads)
  list(SORT T_THREADS COMPARE NATURAL)
  foreach(n ${T_THREADS})
    set(test_name ${T_NAME})
    list(LENGTH T_THREADS n_thread_variants)
    if(n_thread_variants GREATER 1)
      set(test_name ${T_NAME}.omp${n})
    endif()
    add_test(NAME ${test_name} COMMAND ${T_WRAPPER} $<TARGET_FILE:${T_NAME}>)
    set_tests_properties(${test_name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
      ENVIRONMENT "OMP_NUM_THREADS=${n};OMP_WAIT_POLICY=PASSIVE" WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
      PROCESSORS ${max_threads})
  endforeach()
endfunction()
