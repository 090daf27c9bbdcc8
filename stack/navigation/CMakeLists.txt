# Navigation (issue 11): the path-following controller, recoveries and the
# navigator that drives the base to a goal on the robot's own estimates.
add_library(aimbot_stack_navigation
  src/path.cpp
  src/controller.cpp
  src/recovery.cpp
  src/navigator.cpp
  src/navigator_plan.cpp
  src/teleop.cpp
  src/navigation_yaml.cpp
)
target_include_directories(aimbot_stack_navigation PUBLIC include)
target_link_libraries(aimbot_stack_navigation PUBLIC aimbot_hal aimbot_io aimbot_stack_costmap aimbot_stack_global_planner Eigen3::Eigen)
aimbot_warnings(aimbot_stack_navigation)
