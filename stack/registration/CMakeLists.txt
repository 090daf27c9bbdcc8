# Pairwise registration of coloured point clouds (issue 5): our multi-scale
# GICP (default), the colour-ICP paper's method and PCL's GICP as the
# reconstruction robot used it. PCL stays in src/pcl_gicp.cpp (PRIVATE, SYSTEM).
#
# PCL is found directly, not through PCLConfig.cmake: Debian's PCLConfig
# always loads VTK, whose config fails without MPI (VTK::mpi -> MPI::MPI_C)
# and would drag dozens of VTK libraries into the link. GICP needs only these.
find_path(AIMBOT_PCL_INCLUDE_DIR pcl/registration/gicp.h PATH_SUFFIXES pcl-1.13)
set(AIMBOT_PCL_LIBRARIES)
foreach(lib pcl_registration pcl_filters pcl_search pcl_kdtree pcl_common)
  find_library(AIMBOT_${lib}_LIBRARY ${lib})
  if(NOT AIMBOT_${lib}_LIBRARY OR NOT AIMBOT_PCL_INCLUDE_DIR)
    message(FATAL_ERROR "aimbot_stack_registration: PCL 1.13 (${lib}) not found. Install libpcl-dev (tools/setup.sh does).")
  endif()
  list(APPEND AIMBOT_PCL_LIBRARIES ${AIMBOT_${lib}_LIBRARY})
endforeach()
add_library(aimbot_stack_registration
  src/registration.cpp
  src/kdtree.cpp
  src/cloud_ops.cpp
  src/gicp.cpp
  src/fast.cpp
  src/color_gate.cpp
  src/rigid_fit.cpp
  src/color_icp.cpp
  src/pcl_gicp.cpp
)
target_include_directories(aimbot_stack_registration PUBLIC include)
target_include_directories(aimbot_stack_registration SYSTEM PRIVATE ${AIMBOT_PCL_INCLUDE_DIR})
target_link_libraries(aimbot_stack_registration PUBLIC aimbot_hal Eigen3::Eigen PRIVATE ${AIMBOT_PCL_LIBRARIES})
aimbot_warnings(aimbot_stack_registration)
# GCC 12 reports a false -Warray-bounds inside Eigen's SSE loads instantiated
# by PCL's SVD estimator (the Eigen/GCC false-positive family noted in the top
# CMakeLists); it stays a warning for this one PCL file.
set_source_files_properties(src/pcl_gicp.cpp PROPERTIES COMPILE_OPTIONS "-Wno-error=array-bounds")
