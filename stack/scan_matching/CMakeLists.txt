# Scan matching: point-to-line ICP (Censi 2008) for incremental motion.
add_library(aimbot_stack_scan_matching
  src/scan_matcher.cpp
  src/scan_points.cpp
)
target_include_directories(aimbot_stack_scan_matching PUBLIC include)
target_link_libraries(aimbot_stack_scan_matching PUBLIC aimbot_hal Eigen3::Eigen)
aimbot_warnings(aimbot_stack_scan_matching)
