# Costmaps (issue 11): the static, LiDAR and depth-camera layers, their
# combination and Nav2-style inflation for the global and local costmaps.
add_library(aimbot_stack_costmap
  src/costmap.cpp
  src/inflation.cpp
  src/obstacle_layer.cpp
  src/depth_layer.cpp
  src/layered_costmap.cpp
  src/costmap_yaml.cpp
)
target_include_directories(aimbot_stack_costmap PUBLIC include)
target_link_libraries(aimbot_stack_costmap PUBLIC aimbot_hal aimbot_io Eigen3::Eigen)
aimbot_warnings(aimbot_stack_costmap)
