# hal: message types and role interfaces (Eigen only) plus the robot
# description read from URDF.
add_library(aimbot_hal
  src/robot_description.cpp
)
target_include_directories(aimbot_hal PUBLIC include)
find_library(AIMBOT_TINYXML2_LIBRARY tinyxml2 REQUIRED)
find_library(AIMBOT_CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
target_link_libraries(aimbot_hal PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model ${AIMBOT_TINYXML2_LIBRARY} ${AIMBOT_CONSOLE_BRIDGE_LIBRARY})
aimbot_warnings(aimbot_hal)
