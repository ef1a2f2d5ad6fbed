find_package(benchmark REQUIRED)
add_executable(ropewrap-bench bench_main.cpp perception_bench.cpp sim_bench.cpp)
target_link_libraries(ropewrap-bench PRIVATE ropewrap::perception ropewrap::sim benchmark::benchmark ropewrap_warnings)
