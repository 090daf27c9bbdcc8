# Estimation: pose EKF fusing wheel odometry, gyro, magnetometer and scan matches.
add_library(aimbot_stack_estimation src/pose_ekf.cpp)
target_include_directories(aimbot_stack_estimation PUBLIC include)
target_link_libraries(aimbot_stack_estimation PUBLIC aimbot_hal Eigen3::Eigen)
aimbot_warnings(aimbot_stack_estimation)
