# Reconstruction: per-scan filters (PCL, in cloud_filters_pcl.cpp only),
# sequential registration, multi-view pose-graph refinement, colour gains,
# voxel merge.
aimbot_pcl_libraries(AIMBOT_RECON_PCL_LIBRARIES pcl_surface pcl_segmentation pcl_search pcl_kdtree pcl_common)
add_library(aimbot_stack_reconstruction
  src/rgbd_cloud.cpp
  src/pose_graph3d.cpp
  src/colour_correction.cpp
  src/cloud_filters_pcl.cpp
  src/registration_information.cpp
  src/multiview.cpp
  src/reconstruction.cpp
  src/reconstruction_yaml.cpp
)
target_include_directories(aimbot_stack_reconstruction PUBLIC include)
target_include_directories(aimbot_stack_reconstruction SYSTEM PRIVATE ${AIMBOT_PCL_INCLUDE_DIR})
target_link_libraries(aimbot_stack_reconstruction
  PUBLIC aimbot_hal aimbot_io aimbot_stack_registration Eigen3::Eigen
  PRIVATE ${AIMBOT_RECON_PCL_LIBRARIES})
aimbot_warnings(aimbot_stack_reconstruction)
