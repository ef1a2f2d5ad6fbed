find_package(benchmark REQUIRED)
add_executable(ropewrap-bench bench_main.cpp ik_bench.cpp motion_bench.cpp perception_bench.cpp sim_bench.cpp)
target_link_libraries(ropewrap-bench PRIVATE ropewrap::perception ropewrap::planning ropewrap::sim benchmark::benchmark ropewrap_warnings)

find_package(orocos_kdl REQUIRED)
target_include_directories(ropewrap-bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ropewrap-bench PRIVATE ${orocos_kdl_LIBRARIES})
