# ROS 2 interop over DDS (issue 13): the robot's topics as rmw_cyclonedds_cpp
# publishes them, through Cyclone DDS's C API (Debian's cyclonedds-dev;
# idlc from cyclonedds-tools generates the message types at build time).
# Cyclone and the generated C types stay inside src/.
enable_language(C)
find_program(AIMBOT_IDLC idlc REQUIRED)

set(AIMBOT_ROS2_IDL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/idl CACHE INTERNAL "ROS 2 message IDL")
set(AIMBOT_ROS2_IDL_FILES builtin_interfaces std_msgs geometry_msgs sensor_msgs nav_msgs tf2_msgs CACHE INTERNAL "")

# aimbot_ros2_idl(TARGET [TYPE_INFO]): a static C library of the ROS 2 message
# types generated from idl/ (final extensibility, XCDR1-capable). Without
# TYPE_INFO the types carry no XTypes type information, as ROS 2 Humble's
# rmw_cyclonedds does not: endpoints then match by type name.
function(aimbot_ros2_idl target)
  cmake_parse_arguments(ARG "TYPE_INFO" "" "" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${target})
  set(flags -x final)
  if(NOT ARG_TYPE_INFO)
    list(APPEND flags -t)
  endif()
  set(sources "")
  set(idl_paths "")
  foreach(name ${AIMBOT_ROS2_IDL_FILES})
    list(APPEND idl_paths ${AIMBOT_ROS2_IDL_DIR}/${name}.idl)
  endforeach()
  foreach(name ${AIMBOT_ROS2_IDL_FILES})
    add_custom_command(
      OUTPUT ${out}/${name}.c ${out}/${name}.h
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
      COMMAND ${AIMBOT_IDLC} ${flags} -I ${AIMBOT_ROS2_IDL_DIR} -o ${out} ${AIMBOT_ROS2_IDL_DIR}/${name}.idl
      DEPENDS ${idl_paths}
      COMMENT "idlc ${name}.idl (${target})"
      VERBATIM)
    list(APPEND sources ${out}/${name}.c)
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} SYSTEM PUBLIC ${out})
  target_link_libraries(${target} PUBLIC CycloneDDS::ddsc)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

aimbot_ros2_idl(aimbot_ros2_msgs)

add_library(aimbot_hal_dds
  src/ros2_bridge.cpp
  src/ros2_publish.cpp
  src/ros2_convert.cpp
  src/ros2_bridge_yaml.cpp)
target_include_directories(aimbot_hal_dds PUBLIC include)
target_link_libraries(aimbot_hal_dds PUBLIC aimbot_hal aimbot_io PRIVATE aimbot_ros2_msgs CycloneDDS::ddsc)
aimbot_warnings(aimbot_hal_dds)
