# Global planning (issue 11): OMPL and the grid A* baseline on small drawn
# maps (inflated in the test itself, so the costmap library is not needed).
aimbot_test(test_global_planner test_global_planner.cpp)
target_link_libraries(test_global_planner PRIVATE aimbot_stack_global_planner)
