# Pairwise registration of coloured point clouds (issue 5): our multi-scale
# GICP (default), the colour-ICP paper's method and PCL's GICP as the
# reconstruction robot used it. PCL stays in src/pcl_gicp.cpp (PRIVATE, SYSTEM).
#
# Two libraries from one set of objects (issue 15, start-up): every program
# links aimbot_stack_registration, which has PCL's GICP; a program that must
# start in milliseconds (the `aimbot` command's own process, tools/) links
# aimbot_stack_registration_without_pcl, whose `gicp` refuses, and so loads
# none of PCL's (and VTK's) shared libraries.

aimbot_pcl_libraries(AIMBOT_PCL_LIBRARIES pcl_registration pcl_filters pcl_search pcl_kdtree pcl_common)
# The headers alone, for code that calls registration and leaves the choice
# of library to the program that links it (tools/ aimbot_cli).
add_library(aimbot_stack_registration_headers INTERFACE)
target_include_directories(aimbot_stack_registration_headers INTERFACE include)
target_link_libraries(aimbot_stack_registration_headers INTERFACE aimbot_hal Eigen3::Eigen)

add_library(aimbot_stack_registration_objects OBJECT
  src/registration.cpp
  src/kdtree.cpp
  src/cloud_ops.cpp
  src/colour_gradient.cpp
  src/gicp.cpp
  src/fast.cpp
  src/color_gate.cpp
  src/rigid_fit.cpp
  src/color_icp.cpp
  src/judge.cpp
  src/judge_cloud.cpp
  src/scales.cpp
)
target_link_libraries(aimbot_stack_registration_objects PUBLIC aimbot_stack_registration_headers)
aimbot_warnings(aimbot_stack_registration_objects)

add_library(aimbot_stack_registration STATIC $<TARGET_OBJECTS:aimbot_stack_registration_objects> src/pcl_gicp.cpp)
target_include_directories(aimbot_stack_registration SYSTEM PRIVATE ${AIMBOT_PCL_INCLUDE_DIR})
target_link_libraries(aimbot_stack_registration PUBLIC aimbot_stack_registration_headers PRIVATE ${AIMBOT_PCL_LIBRARIES})
aimbot_warnings(aimbot_stack_registration)
# GCC 12 reports a false -Warray-bounds inside Eigen's SSE loads instantiated
# by PCL's SVD estimator (the Eigen/GCC false-positive family noted in the top
# CMakeLists); it stays a warning for this one PCL file.
set_source_files_properties(src/pcl_gicp.cpp PROPERTIES COMPILE_OPTIONS "-Wno-error=array-bounds")

add_library(aimbot_stack_registration_without_pcl STATIC $<TARGET_OBJECTS:aimbot_stack_registration_objects> src/pcl_gicp_absent.cpp)
target_link_libraries(aimbot_stack_registration_without_pcl PUBLIC aimbot_stack_registration_headers)
aimbot_warnings(aimbot_stack_registration_without_pcl)
