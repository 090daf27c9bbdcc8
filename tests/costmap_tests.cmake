# Costmaps (issue 11): inflation against a brute-force reference, the LiDAR
# layer and rolling window, the layered costmaps, and the depth-camera layer on
# frames rendered by the simulator (hence aimbot_sim; the module itself never
# links it).
aimbot_test(test_costmap test_costmap.cpp test_costmap_layers.cpp test_depth_layer.cpp)
target_link_libraries(test_costmap PRIVATE aimbot_stack_costmap aimbot_sim)
