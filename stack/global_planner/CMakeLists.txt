# Global planning (issue 11): OMPL (sampling-based, any-angle) and a grid A*
# baseline over an inflated costmap. OMPL stays inside src/ (SYSTEM, PRIVATE);
# only the costmap's header is needed, not its library.
find_package(ompl REQUIRED)
add_library(aimbot_stack_global_planner
  src/global_planner.cpp
  src/grid_model.cpp
  src/map_prep.cpp
  src/planner_common.cpp
  src/grid_astar.cpp
  src/path_refine.cpp
  src/ompl_space.cpp
  src/ompl_algorithms.cpp
  src/ompl_roadmap.cpp
  src/ompl_planner.cpp
  src/global_planner_yaml.cpp
)
target_include_directories(aimbot_stack_global_planner PUBLIC include ${CMAKE_SOURCE_DIR}/stack/costmap/include)
target_include_directories(aimbot_stack_global_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(aimbot_stack_global_planner PUBLIC aimbot_hal aimbot_io Eigen3::Eigen PRIVATE ${OMPL_LIBRARIES})
aimbot_warnings(aimbot_stack_global_planner)
