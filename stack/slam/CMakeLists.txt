# Graph SLAM: pose graph back end, probability grids, correlative scan
# matching against submaps, loop closure, occupancy map output.
add_library(aimbot_stack_slam
  src/pose_graph.cpp
  src/probability_grid.cpp
  src/submap_field.cpp
  src/correlative_matcher.cpp
  src/branch_and_bound.cpp
  src/graph_slam.cpp
  src/graph_slam_outputs.cpp
  src/graph_slam_relocalize.cpp
  src/graph_slam_global.cpp
  src/scan_graph.cpp
)
target_include_directories(aimbot_stack_slam PUBLIC include)
target_link_libraries(aimbot_stack_slam PUBLIC aimbot_hal aimbot_stack_scan_matching Eigen3::Eigen)
aimbot_warnings(aimbot_stack_slam)
