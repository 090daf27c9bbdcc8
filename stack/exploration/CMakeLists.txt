# Frontier exploration (issue 12): frontiers on the robot's own map, their
# path costs on its costmap, and the explorer that picks, blacklists and
# says why it stopped.
add_library(aimbot_stack_exploration
  src/frontiers.cpp
  src/explorer.cpp
  src/exploration_yaml.cpp
)
target_include_directories(aimbot_stack_exploration PUBLIC include)
target_link_libraries(aimbot_stack_exploration PUBLIC aimbot_hal aimbot_io aimbot_stack_costmap Eigen3::Eigen)
aimbot_warnings(aimbot_stack_exploration)
