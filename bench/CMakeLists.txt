# bench/: on-demand throughput measurements (bench/run.sh); not part of the test suite.
add_executable(madem-bench madem_bench.cpp)
target_link_libraries(madem-bench PRIVATE madem_dem CLI11::CLI11)
madem_warnings(madem-bench)
# The cost of one contact's step as a lane loop over structure-of-arrays contacts, per
# instruction set (issue 22): no FMA contraction, so every variant must give the scalar bits.
add_executable(madem-lane-ceiling lane_ceiling.cpp)
target_link_libraries(madem-lane-ceiling PRIVATE madem_dem)  # (for the laws' cores)
target_compile_options(madem-lane-ceiling PRIVATE -fopenmp-simd -fno-math-errno -fno-trapping-math -ffp-contract=off)
madem_warnings(madem-lane-ceiling)

# what sharing between the two cores costs in this period (bench/run.sh prints it with its tables)
add_executable(madem-core-latency core_latency.cpp)
find_package(Threads REQUIRED)
target_link_libraries(madem-core-latency PRIVATE OpenMP::OpenMP_CXX Threads::Threads)
madem_warnings(madem-core-latency)

# how fast one thread reads per-pair columns in the pair loop's block layout against others
# (bench/run.sh layout)
add_executable(madem-layout-probe layout_probe.cpp)
madem_warnings(madem-layout-probe)
