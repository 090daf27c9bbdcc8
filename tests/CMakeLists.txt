# Unit and integration tests (GoogleTest), scenario tests and layering checks.
include(GoogleTest)

# Every test's TIMEOUT (600 s unless its PROPERTIES say) times this factor:
# instrumented builds (tools/test_sanitizers.sh) run several times slower.
set(AIMBOT_TEST_TIMEOUT_FACTOR 1 CACHE STRING "Multiplies every unit test's timeout")

# aimbot_test(NAME SOURCE... [PROPERTIES KEY VALUE...]): PROPERTIES are added
# to (and override) the defaults of every test case, e.g. LABELS or TIMEOUT.
function(aimbot_test name)
  cmake_parse_arguments(ARG "" "" "PROPERTIES" ${ARGN})
  set(timeout 600)
  list(FIND ARG_PROPERTIES TIMEOUT at)
  if(at GREATER -1)
    math(EXPR value_at "${at} + 1")
    list(GET ARG_PROPERTIES ${value_at} timeout)
    list(REMOVE_AT ARG_PROPERTIES ${at} ${value_at})
  endif()
  math(EXPR timeout "${timeout} * ${AIMBOT_TEST_TIMEOUT_FACTOR}")
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    AIMBOT_DATA_DIR_DEFAULT="${AIMBOT_DATA_DIR}")
  aimbot_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout} ${ARG_PROPERTIES})
  set_property(GLOBAL APPEND PROPERTY AIMBOT_UNIT_TESTS ${name})
endfunction()

aimbot_test(test_io test_map_io.cpp test_tum.cpp)
target_link_libraries(test_io PRIVATE aimbot_io)

aimbot_test(test_eval test_trajectory_metrics.cpp test_metrics_report.cpp test_map_metrics.cpp)
target_link_libraries(test_eval PRIVATE aimbot_eval nlohmann_json::nlohmann_json)

aimbot_test(test_render test_render.cpp)
target_link_libraries(test_render PRIVATE aimbot_eval opencv_core opencv_imgcodecs)

# PNG line plots and bar charts for the report.
aimbot_test(test_plot test_plot.cpp)
target_link_libraries(test_plot PRIVATE aimbot_eval opencv_core opencv_imgcodecs)

# The report page in headless Chromium, and the error heat map (issue 12).
aimbot_test(test_report_browser test_report_browser.cpp)
target_link_libraries(test_report_browser PRIVATE aimbot_eval opencv_core opencv_imgcodecs)

aimbot_test(test_sim
  test_raycast.cpp
  test_sensors.cpp
  test_physics.cpp
  test_world_loading.cpp
  test_world_generator.cpp
  test_faults.cpp
)
target_link_libraries(test_sim PRIVATE aimbot_sim aimbot_io aimbot_stack_odometry)

aimbot_test(test_tools test_scenarios.cpp test_cli.cpp test_fuzz_regressions.cpp test_progress.cpp test_sweep.cpp test_yardstick.cpp test_resume.cpp)
target_link_libraries(test_tools PRIVATE aimbot_tools nlohmann_json::nlohmann_json)
target_compile_definitions(test_tools PRIVATE AIMBOT_EXE="$<TARGET_FILE:aimbot>")
add_dependencies(test_tools aimbot)

# Layering (check_layering.cmake): stack never uses sim or eval, the HAL core
# never io, eval never the stack.
add_test(NAME layering.rules_hold
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/tests/check_layering.cmake)

# Every shipped scenario is a test: `aimbot run` must exit 0.
file(GLOB AIMBOT_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/*.yaml)
foreach(scenario ${AIMBOT_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  if(name MATCHES "^real_emulated_")
    # The real backend on emulated devices runs in real time: alone, so that
    # no other test takes the cores its robot program and world share.
    add_test(NAME scenario.${name}
      COMMAND aimbot emulate ${scenario} --out ${CMAKE_BINARY_DIR}/scenario_runs/${name} --quiet)
    set_tests_properties(scenario.${name} PROPERTIES RUN_SERIAL TRUE)
  else()
    add_test(NAME scenario.${name}
      COMMAND aimbot run ${scenario} --out ${CMAKE_BINARY_DIR}/scenario_runs/${name})
  endif()
  # The timeout guards against a hang, not speed: a loaded 2-core machine
  # has taken 900 s for the apartment mission.
  set_tests_properties(scenario.${name} PROPERTIES TIMEOUT 1800 LABELS scenario)
endforeach()

# The check itself must fail on each rule's fixture (one violation each),
# for that rule's reason.
set(rule_stack "stack never uses sim or eval")
set(rule_hal "hal core depends on nothing of ours")
set(rule_eval "eval never uses stack")
foreach(case "stack_sim|${rule_stack}" "stack_eval|${rule_stack}" "stack_links_sim|${rule_stack}" "hal_io|${rule_hal}" "eval_stack|${rule_eval}")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 fixture)
  list(GET parts 1 rule)
  add_test(NAME layering.catches_${fixture}
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/tests/fixtures/layering_${fixture}
            -P ${CMAKE_SOURCE_DIR}/tests/check_layering.cmake)
  set_tests_properties(layering.catches_${fixture} PROPERTIES PASS_REGULAR_EXPRESSION "layering violated:.*${rule}")
endforeach()

aimbot_test(test_scan_matcher test_scan_matcher.cpp)
target_link_libraries(test_scan_matcher PRIVATE aimbot_stack_scan_matching aimbot_sim)

aimbot_test(test_pose_graph test_pose_graph.cpp)
target_link_libraries(test_pose_graph PRIVATE aimbot_stack_slam)

aimbot_test(test_laser_log test_laser_log.cpp test_rosbag_log.cpp)
target_link_libraries(test_laser_log PRIVATE aimbot_io)
find_package(ZLIB)
if(ZLIB_FOUND)
  target_compile_definitions(test_laser_log PRIVATE AIMBOT_TEST_HAVE_ZLIB)
  target_link_libraries(test_laser_log PRIVATE ZLIB::ZLIB)
endif()

aimbot_test(test_slam_benchmark test_slam_benchmark.cpp)
target_link_libraries(test_slam_benchmark PRIVATE aimbot_eval aimbot_io aimbot_tools)

aimbot_test(test_pose_ekf test_pose_ekf.cpp)
target_link_libraries(test_pose_ekf PRIVATE aimbot_stack_estimation aimbot_stack_odometry aimbot_stack_scan_matching aimbot_sim aimbot_tools)

aimbot_test(test_amcl test_amcl.cpp)
target_link_libraries(test_amcl PRIVATE aimbot_stack_localization aimbot_stack_odometry aimbot_sim aimbot_tools)

aimbot_test(test_replay_backend test_replay_backend.cpp)
target_link_libraries(test_replay_backend PRIVATE aimbot_hal_replay)

aimbot_test(test_correlative_matcher test_correlative_matcher.cpp)
target_link_libraries(test_correlative_matcher PRIVATE aimbot_stack_slam)
aimbot_test(test_branch_and_bound test_branch_and_bound.cpp)
target_link_libraries(test_branch_and_bound PRIVATE aimbot_stack_slam)
aimbot_test(test_graph_slam_lost test_graph_slam_lost.cpp)
target_link_libraries(test_graph_slam_lost PRIVATE aimbot_stack_slam)
aimbot_test(test_graph_slam_global test_graph_slam_global.cpp)
target_link_libraries(test_graph_slam_global PRIVATE aimbot_stack_slam)

aimbot_test(test_reconstruction test_reconstruction.cpp test_colour_reconstruction.cpp test_rgbd_cloud.cpp)
target_link_libraries(test_reconstruction PRIVATE aimbot_stack_reconstruction aimbot_eval aimbot_io)

aimbot_test(test_registration test_registration.cpp test_cloud_io.cpp test_colour_registration.cpp test_icl_registration.cpp
            ${CMAKE_SOURCE_DIR}/bench/icl_nuim_pairs.cpp)
target_link_libraries(test_registration PRIVATE aimbot_stack_registration aimbot_io aimbot_sim)

aimbot_test(test_register_cli test_register_cli.cpp)
target_link_libraries(test_register_cli PRIVATE aimbot_io)
target_compile_definitions(test_register_cli PRIVATE AIMBOT_EXE="$<TARGET_FILE:aimbot>")
add_dependencies(test_register_cli aimbot)

# Scan planning (issue 4): goals, tours, scan angles, failures, the plan command.
aimbot_test(test_planning test_planning.cpp test_plan_cli.cpp)
target_link_libraries(test_planning PRIVATE aimbot_stack_planning aimbot_io opencv_core opencv_imgproc)
target_compile_definitions(test_planning PRIVATE AIMBOT_EXE="$<TARGET_FILE:aimbot>")
add_dependencies(test_planning aimbot)

aimbot_test(test_scan_graph test_scan_graph.cpp)
target_link_libraries(test_scan_graph PRIVATE aimbot_stack_slam aimbot_sim)

# Costmaps (issue 11): layers, inflation, the depth-camera layer.
include(${CMAKE_CURRENT_SOURCE_DIR}/costmap_tests.cmake)
# Global planning (issue 11): OMPL and the grid A* baseline.
include(${CMAKE_CURRENT_SOURCE_DIR}/global_planner_tests.cmake)

# Navigation (issue 11): controller, recoveries and navigator on drawn costmaps.
aimbot_test(test_navigation test_navigation.cpp test_teleop.cpp)
target_link_libraries(test_navigation PRIVATE aimbot_stack_navigation)

# The real robot's drivers without hardware (issue 13).
aimbot_test(test_drivers test_cola_a.cpp test_sick_lms1xx.cpp test_microstrain_gx1.cpp test_smartmotor_drive.cpp test_pwm_pan_tilt.cpp test_openni2_camera.cpp)
target_link_libraries(test_drivers PRIVATE aimbot_hal_real)
# ROS 2 interop over DDS (issue 13).
include(${CMAKE_CURRENT_SOURCE_DIR}/dds_tests.cmake)

# The real backend on the simulated robot's emulated devices (issue 13).
aimbot_test(test_emulated_devices test_emulated_devices.cpp)
target_link_libraries(test_emulated_devices PRIVATE aimbot_hal_real aimbot_sim_devices aimbot_io)

aimbot_test(test_exploration test_exploration.cpp)
target_link_libraries(test_exploration PRIVATE aimbot_stack_exploration)

# The robot program (issue 11) on the sim backend and on the replay backend.
aimbot_test(test_robot_program test_robot_program.cpp test_checkpoint.cpp)
target_link_libraries(test_robot_program PRIVATE aimbot_stack_robot aimbot_hal_replay aimbot_sim aimbot_eval aimbot_tools)
add_subdirectory(fuzz)  # fuzz targets for every parser, test_fuzz, libFuzzer (issue 14 part 4)

# Robot bags and the recorder (issue 13): round trips, bad bags, failed
# writes, and a simulated run recorded then replayed into the same program.
aimbot_test(test_record_replay test_robot_bag.cpp test_record_replay.cpp)
target_link_libraries(test_record_replay PRIVATE aimbot_hal_replay aimbot_sim aimbot_stack_robot)

# `unit_tests`: every test executable and what its tests run (aimbot,
# dds_peer), not the benchmarks: what tools/test_sanitizers.sh builds.
get_property(aimbot_unit_tests GLOBAL PROPERTY AIMBOT_UNIT_TESTS)
add_custom_target(unit_tests)
add_dependencies(unit_tests ${aimbot_unit_tests} test_fuzz)
