# ROS 2 over DDS (issue 13, hal/dds): Ros2Bridge against dds_peer, a separate
# process with its own generated message types (these carry XTypes type
# information; the bridge's do not, as ROS 2 Humble's rmw_cyclonedds).
enable_language(C)
aimbot_ros2_idl(dds_peer_msgs TYPE_INFO)
add_executable(dds_peer dds_peer.cpp dds_peer_checks.cpp)
target_link_libraries(dds_peer PRIVATE dds_peer_msgs aimbot_hal CycloneDDS::ddsc)
aimbot_warnings(dds_peer)

aimbot_test(test_dds test_dds.cpp test_ros2_convert.cpp PROPERTIES LABELS dds TIMEOUT 120)
target_link_libraries(test_dds PRIVATE aimbot_hal_dds)
target_compile_definitions(test_dds PRIVATE DDS_PEER_EXE="$<TARGET_FILE:dds_peer>")
add_dependencies(test_dds dds_peer)
# DdsRun: `aimbot run --ros2-domain` against the peer.
target_compile_definitions(test_dds PRIVATE AIMBOT_EXE="$<TARGET_FILE:aimbot>")
add_dependencies(test_dds aimbot)
