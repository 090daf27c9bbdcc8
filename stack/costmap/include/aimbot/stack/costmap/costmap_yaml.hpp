// CostmapOptions from YAML (a scenario's or mission's `stack.costmap:`
// block), every key checked; errors name the file and key.
#pragma once

#include "aimbot/io/checked_yaml.hpp"
#include "aimbot/stack/costmap/layered_costmap.hpp"

namespace aimbot::stack::costmap {

// Keys: resolution_m, local_size_m, use_lidar, use_depth, global_margin_m,
// lidar: {mark_max_range_m, clear_max_range_m},
// depth: {min_height_m, max_height_m, max_range_m, stride_px, decay_s},
// inflation: {inscribed_radius_m, inflation_radius_m, cost_scaling_factor}.
void read_costmap_options(const io::CheckedYaml& y, CostmapOptions& o);

}  // namespace aimbot::stack::costmap
