# The simulated robot behind its real devices' wire protocols (issue 13), for
# `aimbot emulate`: the real drivers (hal/real) drive the simulator unchanged.
add_library(aimbot_sim_devices src/wire_encoding.cpp src/lms_server.cpp src/emulated_devices.cpp)
target_include_directories(aimbot_sim_devices PUBLIC include)
target_link_libraries(aimbot_sim_devices PUBLIC aimbot_hal PRIVATE aimbot_hal_real aimbot_io Threads::Threads)
aimbot_warnings(aimbot_sim_devices)
