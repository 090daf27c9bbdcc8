# hal: message types and role interfaces (Eigen only) plus the robot
# description read from URDF.
add_library(aimbot_hal
  src/robot_description.cpp
)
target_include_directories(aimbot_hal PUBLIC include)
target_link_libraries(aimbot_hal PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
aimbot_warnings(aimbot_hal)
