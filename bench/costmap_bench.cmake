# Costmaps (issue 11): inflation of a 2000 x 2000 grid against Nav2's figure,
# and on the Willow Garage map, the depth layer per Xtion frame, the LiDAR
# layer per scan, a local update.
add_executable(bench_costmap bench_costmap.cpp)
target_link_libraries(bench_costmap PRIVATE aimbot_stack_costmap aimbot_sim aimbot_io benchmark::benchmark)
target_compile_definitions(bench_costmap PRIVATE AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AIMBOT_DATA_DIR_DEFAULT="${AIMBOT_DATA_DIR}")
aimbot_warnings(bench_costmap)
add_test(NAME benchmark.costmap COMMAND bench_costmap)
set_tests_properties(benchmark.costmap PROPERTIES LABELS benchmark)
