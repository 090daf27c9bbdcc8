# The real robot's drivers (issue 13), each behind the HAL's role interfaces.
# So far: the SICK LMS1xx LiDAR (TCP, CoLa-A), the 3DM-GX1 IMU and the
# SmartMotor drive base (serial), the pan-tilt servos (PWM sysfs).
add_library(aimbot_hal_real src/cola_a.cpp src/sick_lms1xx.cpp src/serial_port.cpp src/microstrain_gx1.cpp src/smartmotor_drive.cpp src/pwm_pan_tilt.cpp)
find_package(Threads REQUIRED)
target_include_directories(aimbot_hal_real PUBLIC include)
target_link_libraries(aimbot_hal_real PUBLIC aimbot_hal Threads::Threads)
aimbot_warnings(aimbot_hal_real)
