# Global planning (issue 11): OMPL vs the grid A* on every world and the
# Willow Garage map; plain tables (no Google Benchmark), one core. The
# private tuning header (src/ompl_planner.hpp) lets it compare algorithms.
add_executable(bench_global_planner bench_global_planner.cpp)
target_link_libraries(bench_global_planner PRIVATE aimbot_stack_global_planner aimbot_sim aimbot_io)
target_include_directories(bench_global_planner PRIVATE ${CMAKE_SOURCE_DIR}/stack/global_planner/src)
target_compile_definitions(bench_global_planner PRIVATE
  AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AIMBOT_DATA_DIR_DEFAULT="${AIMBOT_DATA_DIR}")
aimbot_warnings(bench_global_planner)
add_test(NAME benchmark.global_planner COMMAND bench_global_planner)
set_tests_properties(benchmark.global_planner PROPERTIES LABELS benchmark)
