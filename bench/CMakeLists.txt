# bench/: on-demand throughput measurements (bench/run.sh); not part of the test suite.
add_executable(madem-bench madem_bench.cpp)
target_link_libraries(madem-bench PRIVATE madem_dem CLI11::CLI11)
madem_warnings(madem-bench)
