# The robot program (issue 11): odometry, localization, costmaps, navigation
# and the scan tour, behind the HAL seam only.
add_library(aimbot_stack_robot
  src/localizer.cpp
  src/scan_tour.cpp
  src/robot_program.cpp
  src/robot_program_resume.cpp
  src/robot_program_shots.cpp
  src/robot_config_yaml.cpp
  src/mission.cpp
  src/checkpoint.cpp
  src/localizer_log.cpp
)
target_include_directories(aimbot_stack_robot PUBLIC include)
target_link_libraries(aimbot_stack_robot
  PUBLIC aimbot_hal aimbot_stack_odometry aimbot_stack_pipeline aimbot_stack_localization aimbot_stack_costmap
         aimbot_stack_navigation aimbot_stack_exploration aimbot_stack_planning aimbot_stack_reconstruction
  PUBLIC aimbot_io)
aimbot_warnings(aimbot_stack_robot)
