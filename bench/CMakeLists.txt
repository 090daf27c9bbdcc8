# Benchmarks (Google Benchmark). Registered with CTest under the label
# `benchmark`, which tools/test.sh excludes; run them with
# `ctest -L benchmark` or the binaries directly.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE aimbot_tools benchmark::benchmark)
target_compile_definitions(bench_sim PRIVATE AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
aimbot_warnings(bench_sim)
add_test(NAME benchmark.sim COMMAND bench_sim)
set_tests_properties(benchmark.sim PROPERTIES LABELS benchmark)

add_executable(bench_scan_matcher bench_scan_matcher.cpp)
target_link_libraries(bench_scan_matcher PRIVATE aimbot_stack_scan_matching aimbot_sim benchmark::benchmark)
target_compile_definitions(bench_scan_matcher PRIVATE AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
aimbot_warnings(bench_scan_matcher)
add_test(NAME benchmark.scan_matcher COMMAND bench_scan_matcher)
set_tests_properties(benchmark.scan_matcher PROPERTIES LABELS benchmark)

# Graph SLAM on the real benchmark logs (minutes; prints the Kümmerle metric).
add_test(NAME benchmark.slam2d COMMAND ${CMAKE_SOURCE_DIR}/tools/bench_slam.sh ${CMAKE_BINARY_DIR}/bench_slam_runs)
set_tests_properties(benchmark.slam2d PROPERTIES LABELS benchmark ENVIRONMENT "AIMBOT_EXE=$<TARGET_FILE:aimbot>;AIMBOT_DATA_DIR=${AIMBOT_DATA_DIR}")

# Pairwise registration: fast vs colour ICP vs PCL GICP, bunny + simulated RGB-D pair.
add_executable(bench_registration bench_registration.cpp icl_nuim_pairs.cpp)
target_link_libraries(bench_registration PRIVATE aimbot_stack_registration aimbot_stack_reconstruction aimbot_io aimbot_sim)
target_compile_definitions(bench_registration PRIVATE AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AIMBOT_DATA_DIR_DEFAULT="${AIMBOT_DATA_DIR}")
aimbot_warnings(bench_registration)
add_test(NAME benchmark.registration COMMAND bench_registration)
set_tests_properties(benchmark.registration PROPERTIES LABELS benchmark ENVIRONMENT "OMP_NUM_THREADS=1")

# Start-up (issue 15): `aimbot --version` and a whole `aimbot register` on the
# bunny against the same command in-process; linked like `aimbot` itself.
add_executable(bench_startup bench_startup.cpp)
target_link_libraries(bench_startup PRIVATE aimbot_cli aimbot_stack_registration_without_pcl)
target_compile_definitions(bench_startup PRIVATE AIMBOT_DATA_DIR_DEFAULT="${AIMBOT_DATA_DIR}")
aimbot_warnings(bench_startup)
add_dependencies(bench_startup aimbot)
add_test(NAME benchmark.startup COMMAND bench_startup $<TARGET_FILE:aimbot>)
set_tests_properties(benchmark.startup PROPERTIES LABELS benchmark)

# Scan planning (issue 4): the original robot's goal-generation timings, tour
# lengths of every ordering, ours vs the exact optimum, the Willow Garage map.
add_executable(bench_planning bench_planning.cpp)
target_link_libraries(bench_planning PRIVATE aimbot_tools aimbot_stack_planning)
target_compile_definitions(bench_planning PRIVATE AIMBOT_DATA_DIR_DEFAULT="${AIMBOT_DATA_DIR}")
aimbot_warnings(bench_planning)
add_test(NAME benchmark.planning COMMAND bench_planning --out ${CMAKE_BINARY_DIR}/bench_planning_out)
set_tests_properties(benchmark.planning PROPERTIES LABELS benchmark)

# Pairwise scan-matcher accuracy against the real logs' reference relations
# (issue 3): what the local matcher reaches before any SLAM.
add_executable(bench_scan_relations bench_scan_relations.cpp)
target_link_libraries(bench_scan_relations PRIVATE aimbot_stack_slam aimbot_io aimbot_eval)
aimbot_warnings(bench_scan_relations)

# Costmaps and global planning (issue 11).
include(${CMAKE_CURRENT_SOURCE_DIR}/costmap_bench.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/global_planner_bench.cmake)
