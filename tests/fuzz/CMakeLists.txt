# libFuzzer targets (README.md, "Fuzzing"): clang only, not part of ctest (a fuzzing run has no
# fixed end); what a run finds becomes a deterministic test (e.g. test_config's stray comma).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MADEM_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
add_executable(fuzz_config fuzz_config.cpp)
target_link_libraries(fuzz_config PRIVATE madem_dem)
target_compile_definitions(fuzz_config PRIVATE MADEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(fuzz_config PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer)
