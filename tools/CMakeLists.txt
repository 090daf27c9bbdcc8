# The `aimbot` command. Its pieces are a library so tests can drive them.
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
  src/plan_command.cpp
  src/plan_scenario.cpp
  src/register_command.cpp
  src/ros2_link.cpp
)
target_include_directories(aimbot_tools PUBLIC src)
target_compile_definitions(aimbot_tools PRIVATE AIMBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(aimbot_tools
  PUBLIC aimbot_sim aimbot_sim_devices aimbot_hal_real aimbot_eval aimbot_io aimbot_stack_odometry aimbot_stack_pipeline aimbot_stack_localization aimbot_stack_reconstruction aimbot_hal_replay aimbot_stack_planning aimbot_stack_registration aimbot_stack_robot aimbot_hal_dds
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
aimbot_warnings(aimbot_tools)

add_executable(aimbot src/main.cpp)
target_compile_definitions(aimbot PRIVATE AIMBOT_VERSION="${PROJECT_VERSION}")
target_link_libraries(aimbot PRIVATE aimbot_tools)
aimbot_warnings(aimbot)
