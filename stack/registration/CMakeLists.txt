# Pairwise registration of coloured point clouds (issue 5): our multi-scale
# GICP (default), the colour-ICP paper's method and PCL's GICP as the
# reconstruction robot used it. PCL stays in src/pcl_gicp.cpp (PRIVATE, SYSTEM).

aimbot_pcl_libraries(AIMBOT_PCL_LIBRARIES pcl_registration pcl_filters pcl_search pcl_kdtree pcl_common)
add_library(aimbot_stack_registration
  src/registration.cpp
  src/kdtree.cpp
  src/cloud_ops.cpp
  src/colour_gradient.cpp
  src/gicp.cpp
  src/fast.cpp
  src/color_gate.cpp
  src/rigid_fit.cpp
  src/color_icp.cpp
  src/pcl_gicp.cpp
  src/judge.cpp
  src/judge_cloud.cpp
  src/scales.cpp
)
target_include_directories(aimbot_stack_registration PUBLIC include)
target_include_directories(aimbot_stack_registration SYSTEM PRIVATE ${AIMBOT_PCL_INCLUDE_DIR})
target_link_libraries(aimbot_stack_registration PUBLIC aimbot_hal Eigen3::Eigen PRIVATE ${AIMBOT_PCL_LIBRARIES})
aimbot_warnings(aimbot_stack_registration)
# GCC 12 reports a false -Warray-bounds inside Eigen's SSE loads instantiated
# by PCL's SVD estimator (the Eigen/GCC false-positive family noted in the top
# CMakeLists); it stays a warning for this one PCL file.
set_source_files_properties(src/pcl_gicp.cpp PROPERTIES COMPILE_OPTIONS "-Wno-error=array-bounds")
