# The replay backend: recorded logs through the HAL; the recorder that
# writes robot bags (io/robot_bag.hpp) from the HAL seam.
add_library(aimbot_hal_replay src/replay_backend.cpp src/recorder.cpp src/robot_log_player.cpp)
target_include_directories(aimbot_hal_replay PUBLIC include)
target_link_libraries(aimbot_hal_replay PUBLIC aimbot_hal aimbot_io)
aimbot_warnings(aimbot_hal_replay)
