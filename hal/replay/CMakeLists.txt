# The replay backend: recorded logs through the HAL.
add_library(aimbot_hal_replay src/replay_backend.cpp)
target_include_directories(aimbot_hal_replay PUBLIC include)
target_link_libraries(aimbot_hal_replay PUBLIC aimbot_hal aimbot_io)
aimbot_warnings(aimbot_hal_replay)
