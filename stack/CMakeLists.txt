# stack: SLAM, localization, navigation, coverage, reconstruction. Speaks HAL
# types only; must never include sim/ or link aimbot_sim (checked by the
# test `layering.stack_does_not_use_sim`).
# PCL is found directly, not through PCLConfig.cmake: Debian's PCLConfig
# always loads VTK, whose config fails without MPI (VTK::mpi -> MPI::MPI_C)
# and would drag dozens of VTK libraries into the link.
# aimbot_pcl_libraries(OUT lib...) sets OUT to those libraries; the headers
# are in AIMBOT_PCL_INCLUDE_DIR (use as SYSTEM, PRIVATE).
find_path(AIMBOT_PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13)
function(aimbot_pcl_libraries out)
  set(libs)
  foreach(lib ${ARGN})
    find_library(AIMBOT_${lib}_LIBRARY ${lib})
    if(NOT AIMBOT_${lib}_LIBRARY OR NOT AIMBOT_PCL_INCLUDE_DIR)
      message(FATAL_ERROR "PCL 1.13 (${lib}) not found. Install libpcl-dev (tools/setup.sh does).")
    endif()
    list(APPEND libs ${AIMBOT_${lib}_LIBRARY})
  endforeach()
  set(${out} ${libs} PARENT_SCOPE)
endfunction()

add_subdirectory(odometry)
add_subdirectory(scan_matching)
add_subdirectory(slam)
add_subdirectory(estimation)
add_subdirectory(localization)
add_subdirectory(pipeline)
add_subdirectory(registration)
add_subdirectory(reconstruction)
add_subdirectory(planning)
add_subdirectory(costmap)
add_subdirectory(global_planner)
add_subdirectory(navigation)
add_subdirectory(exploration)
add_subdirectory(robot)
