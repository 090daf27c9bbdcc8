# The real robot's drivers (issue 13), each behind the HAL's role interfaces.
# So far: the SICK LMS1xx LiDAR (TCP, CoLa-A), the 3DM-GX1 IMU and the
# SmartMotor drive base (serial), the pan-tilt servos (PWM sysfs), the Xtion
# (OpenNI2, Debian's libopenni2-dev; its headers only in openni2_camera.cpp).
add_library(aimbot_hal_real src/cola_a.cpp src/sick_lms1xx.cpp src/serial_port.cpp src/microstrain_gx1.cpp src/smartmotor_drive.cpp src/pwm_pan_tilt.cpp src/openni2_camera.cpp
  src/real_devices_yaml.cpp src/real_backend.cpp)
find_package(Threads REQUIRED)
target_include_directories(aimbot_hal_real PUBLIC include)
find_path(AIMBOT_OPENNI2_INCLUDE OpenNI.h PATH_SUFFIXES openni2 REQUIRED)
find_library(AIMBOT_OPENNI2_LIBRARY OpenNI2 REQUIRED)
target_include_directories(aimbot_hal_real SYSTEM PRIVATE ${AIMBOT_OPENNI2_INCLUDE})
target_link_libraries(aimbot_hal_real PUBLIC aimbot_hal Threads::Threads PRIVATE aimbot_io PRIVATE ${AIMBOT_OPENNI2_LIBRARY})
aimbot_warnings(aimbot_hal_real)
