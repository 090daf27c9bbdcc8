# sim: the simulator implementing the HAL. The only module that includes
# Embree, Bullet or libsdformat (each inside one adapter .cpp).
add_library(aimbot_sim
  src/world_sdf.cpp
  src/mesh.cpp
  src/scene.cpp
  src/raycaster.cpp
  src/rng.cpp
  src/lidar.cpp
  src/rgbd.cpp
  src/imu.cpp
  src/physics.cpp
  src/simulator.cpp
  src/faults.cpp
  src/groundtruth.cpp
  src/world_generator.cpp
  src/sim_config_yaml.cpp
)
target_include_directories(aimbot_sim PUBLIC include)
target_include_directories(aimbot_sim SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_link_libraries(aimbot_sim
  PUBLIC aimbot_hal aimbot_io Eigen3::Eigen
  PRIVATE embree sdformat12::sdformat12 ${AIMBOT_CONSOLE_BRIDGE_LIBRARY} tinyobjloader::tinyobjloader ${BULLET_LIBRARIES})
aimbot_warnings(aimbot_sim)
# Lets sqrt inline (no errno branch); results are unchanged, unlike -ffast-math.
target_compile_options(aimbot_sim PRIVATE -fno-math-errno)
