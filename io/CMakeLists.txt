# io: file formats at the edge (ROS map_server maps, TUM trajectories).
add_library(aimbot_io
  src/map_io.cpp
  src/tum.cpp
)
target_include_directories(aimbot_io PUBLIC include)
target_link_libraries(aimbot_io PUBLIC aimbot_hal PRIVATE yaml-cpp)
aimbot_warnings(aimbot_io)
