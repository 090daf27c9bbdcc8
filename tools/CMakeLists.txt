# The `aimbot` command: two programs (issue 15, start-up; src/cli.hpp).
#  - aimbot_cli: what the small process needs (the parser, the usage text,
#    `register`). It uses registration's headers only: the program that
#    links it chooses the library, with PCL's GICP or without.
#  - aimbot_tools: every other command's pieces, a library so tests can
#    drive them.
#  - `aimbot` (src/main.cpp): what users run; linked with --as-needed (Debian's
#    GCC passes it by default; explicit because this program's start-up
#    depends on it) so the loader maps only the shared libraries its code calls.
#  - `aimbot-full` (src/full_main.cpp): every command; `aimbot` execs it.
add_library(aimbot_cli
  src/cli.cpp
  src/register_command.cpp
)
target_include_directories(aimbot_cli PUBLIC src)
target_link_libraries(aimbot_cli PUBLIC aimbot_io aimbot_stack_registration_headers)
aimbot_warnings(aimbot_cli)

add_library(aimbot_tools
  src/scenario.cpp
  src/run_scenario.cpp
  src/run_real.cpp
  src/emulate_command.cpp
  src/child_process.cpp
  src/backend_factory.cpp
  src/frame_io.cpp
  src/commands.cpp
  src/slam_eval_command.cpp
  src/slam_command.cpp
  src/compare_pose_command.cpp
  src/reconstruct_command.cpp
  src/scan_session.cpp
  src/scripted_harness.cpp
  src/observer.cpp
  src/goal_harness.cpp
  src/progress.cpp
  src/sweep_command.cpp
  src/sweep_summary.cpp
  src/run_outputs.cpp
  src/mission_outputs.cpp
  src/mission_timeline.cpp
  src/run_checkpoint.cpp
  src/mission_resume.cpp
  src/exploration_yardstick.cpp
  src/model_views.cpp
  src/wall_coverage_map.cpp
  src/plan_command.cpp
  src/plan_scenario.cpp
  src/ros2_link.cpp
)
target_include_directories(aimbot_tools PUBLIC src)
target_compile_definitions(aimbot_tools PRIVATE AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(aimbot_tools
  PUBLIC aimbot_sim aimbot_sim_devices aimbot_hal_real aimbot_eval aimbot_io aimbot_stack_odometry aimbot_stack_pipeline aimbot_stack_localization aimbot_stack_reconstruction aimbot_hal_replay aimbot_stack_planning aimbot_stack_registration aimbot_stack_robot aimbot_hal_dds
  PRIVATE opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
aimbot_warnings(aimbot_tools)

add_executable(aimbot_full src/full_main.cpp)
set_target_properties(aimbot_full PROPERTIES OUTPUT_NAME aimbot-full)
target_compile_definitions(aimbot_full PRIVATE AIMBOT_VERSION="${PROJECT_VERSION}")
# aimbot_cli first: the registration library it calls comes after it, with
# aimbot_tools' dependencies.
target_link_libraries(aimbot_full PRIVATE aimbot_cli aimbot_tools aimbot_stack_registration)
aimbot_warnings(aimbot_full)

add_executable(aimbot src/main.cpp)
target_compile_definitions(aimbot PRIVATE AIMBOT_VERSION="${PROJECT_VERSION}")
target_link_libraries(aimbot PRIVATE aimbot_cli aimbot_stack_registration_without_pcl)
target_link_options(aimbot PRIVATE -Wl,--as-needed)
aimbot_warnings(aimbot)
# Whatever runs `aimbot` (tests, scenarios) runs the full program behind it.
add_dependencies(aimbot aimbot_full)
