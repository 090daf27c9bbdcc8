# The mapping pipeline: scan matcher + EKF + graph SLAM.
add_library(aimbot_stack_pipeline src/mapping_pipeline.cpp)
target_include_directories(aimbot_stack_pipeline PUBLIC include)
target_link_libraries(aimbot_stack_pipeline PUBLIC aimbot_stack_estimation aimbot_stack_scan_matching aimbot_stack_slam)
aimbot_warnings(aimbot_stack_pipeline)
