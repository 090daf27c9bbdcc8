# io: file formats at the edge (ROS map_server maps, TUM trajectories).
add_library(aimbot_io
  src/atomic_file.cpp
  src/checked_yaml.cpp
  src/map_io.cpp
  src/tum.cpp
  src/carmen_log.cpp
  src/rosbag_log.cpp
  src/rosbag_framing.cpp
  src/rosbag_writer.cpp
  src/robot_bag.cpp
  src/robot_bag_decode.cpp
  src/cloud_io.cpp
  src/cloud_io_pcd.cpp
  src/cloud_io_ply.cpp
  src/scan_folder.cpp
  src/png.cpp
)
target_include_directories(aimbot_io PUBLIC include)
# libpng (Debian: libpng-dev) only in src/png.cpp; imgcodecs is not used (png.hpp says why).
find_package(PNG REQUIRED)
target_link_libraries(aimbot_io PUBLIC aimbot_hal PRIVATE yaml-cpp PNG::PNG)
aimbot_warnings(aimbot_io)

# gzip'ed CARMEN logs when zlib is there (Debian: zlib1g-dev); without it
# read_carmen_log refuses .gz files with a clear message.
find_package(ZLIB)
if(ZLIB_FOUND)
  target_compile_definitions(aimbot_io PRIVATE AIMBOT_HAVE_ZLIB)
  target_link_libraries(aimbot_io PRIVATE ZLIB::ZLIB)
endif()

# ROS 1 bags (rosbag_log.cpp, robot_bag*.cpp, rosbag_writer.cpp) through
# Debian's rosbag_storage and the generated message headers: packages
# librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
# libstd-msgs-dev libtf2-msgs-dev. They compile as C++20 through
# src/ros1_messages.hpp (RebindAllocator), so no file needs -std=c++17. Their CMake packages (catkin/ament) run Python ament
# modules at configure time and fail outside a ROS workspace, so headers and
# libraries are found directly. rosbag/bag.h includes <pluginlib/...>, which
# pulls in class_loader, rcpputils, rcutils and ament_index_cpp; Debian puts
# each one folder deeper (/usr/include/pluginlib/pluginlib/...).
find_path(AIMBOT_ROSBAG_INCLUDE_DIR rosbag/bag.h)
find_path(AIMBOT_SENSOR_MSGS_INCLUDE_DIR sensor_msgs/LaserScan.h)
find_path(AIMBOT_NAV_MSGS_INCLUDE_DIR nav_msgs/Odometry.h)
find_path(AIMBOT_GEOMETRY_MSGS_INCLUDE_DIR geometry_msgs/Twist.h)
find_path(AIMBOT_STD_MSGS_INCLUDE_DIR std_msgs/Float64.h)
find_path(AIMBOT_TF2_MSGS_INCLUDE_DIR tf2_msgs/TFMessage.h)
find_path(AIMBOT_PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
find_path(AIMBOT_CLASS_LOADER_INCLUDE_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
find_path(AIMBOT_RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
find_path(AIMBOT_RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils)
find_path(AIMBOT_AMENT_INDEX_CPP_INCLUDE_DIR ament_index_cpp/get_resource.hpp PATH_SUFFIXES ament_index_cpp)
find_library(AIMBOT_ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_library(AIMBOT_ROSCPP_SERIALIZATION_LIBRARY roscpp_serialization)
find_library(AIMBOT_ROSTIME_LIBRARY rostime)
find_library(AIMBOT_CPP_COMMON_LIBRARY cpp_common)
set(AIMBOT_ROS1_INCLUDE_DIRS
  ${AIMBOT_ROSBAG_INCLUDE_DIR} ${AIMBOT_SENSOR_MSGS_INCLUDE_DIR} ${AIMBOT_NAV_MSGS_INCLUDE_DIR}
  ${AIMBOT_GEOMETRY_MSGS_INCLUDE_DIR} ${AIMBOT_STD_MSGS_INCLUDE_DIR} ${AIMBOT_TF2_MSGS_INCLUDE_DIR}
  ${AIMBOT_PLUGINLIB_INCLUDE_DIR} ${AIMBOT_CLASS_LOADER_INCLUDE_DIR} ${AIMBOT_RCPPUTILS_INCLUDE_DIR}
  ${AIMBOT_RCUTILS_INCLUDE_DIR} ${AIMBOT_AMENT_INDEX_CPP_INCLUDE_DIR})
set(AIMBOT_ROS1_LIBRARIES
  ${AIMBOT_ROSBAG_STORAGE_LIBRARY} ${AIMBOT_ROSCPP_SERIALIZATION_LIBRARY} ${AIMBOT_ROSTIME_LIBRARY}
  ${AIMBOT_CPP_COMMON_LIBRARY})
foreach(var AIMBOT_ROSBAG_INCLUDE_DIR AIMBOT_SENSOR_MSGS_INCLUDE_DIR AIMBOT_NAV_MSGS_INCLUDE_DIR
            AIMBOT_GEOMETRY_MSGS_INCLUDE_DIR AIMBOT_STD_MSGS_INCLUDE_DIR AIMBOT_TF2_MSGS_INCLUDE_DIR
            AIMBOT_PLUGINLIB_INCLUDE_DIR AIMBOT_CLASS_LOADER_INCLUDE_DIR AIMBOT_RCPPUTILS_INCLUDE_DIR
            AIMBOT_RCUTILS_INCLUDE_DIR AIMBOT_AMENT_INDEX_CPP_INCLUDE_DIR AIMBOT_ROSBAG_STORAGE_LIBRARY
            AIMBOT_ROSCPP_SERIALIZATION_LIBRARY AIMBOT_ROSTIME_LIBRARY AIMBOT_CPP_COMMON_LIBRARY)
  if(NOT ${var})
    message(FATAL_ERROR "aimbot_io: ${var} not found. Install the Debian packages "
                        "librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev "
                        "libstd-msgs-dev libtf2-msgs-dev (tools/setup.sh does).")
  endif()
endforeach()
# SYSTEM: their headers' warnings are not ours (-Werror).
target_include_directories(aimbot_io SYSTEM PRIVATE ${AIMBOT_ROS1_INCLUDE_DIRS})
target_link_libraries(aimbot_io PRIVATE ${AIMBOT_ROS1_LIBRARIES})
