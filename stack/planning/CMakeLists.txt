# Scan planning (issue 4): goals from a 2D map, the tour through them, and
# the pan/tilt shots toward every wall. OpenCV stays inside the .cpp files.
add_library(aimbot_stack_planning
  src/prepared_map.cpp
  src/goal_generation.cpp
  src/camera_model.cpp
  src/coverage_grid.cpp
  src/coverage_goals.cpp
  src/path_distances.cpp
  src/tour.cpp
  src/tour_local_search.cpp
  src/scan_angles.cpp
  src/scan_plan.cpp
  src/scan_plan_yaml.cpp
)
target_include_directories(aimbot_stack_planning PUBLIC include)
target_link_libraries(aimbot_stack_planning PUBLIC aimbot_hal aimbot_io Eigen3::Eigen PRIVATE opencv_core opencv_imgproc)
aimbot_warnings(aimbot_stack_planning)
