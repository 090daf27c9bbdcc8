# Localization in a saved map: likelihood-field sensor model and adaptive
# Monte Carlo localization (KLD-sampling, augmented MCL recovery).
add_library(aimbot_stack_localization
  src/likelihood_field.cpp
  src/amcl.cpp
  src/particle_sampling.cpp
)
target_include_directories(aimbot_stack_localization PUBLIC include)
target_link_libraries(aimbot_stack_localization PUBLIC aimbot_hal Eigen3::Eigen)
aimbot_warnings(aimbot_stack_localization)
