# stack: SLAM, localization, navigation, coverage, reconstruction. Speaks HAL
# types only; must never include sim/ or link aimbot_sim (checked by the
# test `layering.stack_does_not_use_sim`).
add_subdirectory(odometry)
add_subdirectory(scan_matching)
add_subdirectory(slam)
add_subdirectory(estimation)
add_subdirectory(localization)
add_subdirectory(pipeline)
add_subdirectory(registration)
add_subdirectory(reconstruction)
add_subdirectory(planning)
