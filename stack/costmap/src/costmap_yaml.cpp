#include "aimbot/stack/costmap/costmap_yaml.hpp"

#include "aimbot/hal/error.hpp"

namespace aimbot::stack::costmap {

void read_costmap_options(const io::CheckedYaml& y, CostmapOptions& o) {
  o.resolution_m = y.number("resolution_m", o.resolution_m, 0.01, 0.5);
  o.local_size_m = y.number("local_size_m", o.local_size_m, 1.0, 50.0);
  o.use_lidar = y.boolean("use_lidar", o.use_lidar);
  o.use_depth = y.boolean("use_depth", o.use_depth);
  o.global_margin_m = y.number("global_margin_m", o.global_margin_m, 0.0, 1.0);
  const io::CheckedYaml l = y.child("lidar");
  o.lidar.mark_max_range_m = l.number("mark_max_range_m", o.lidar.mark_max_range_m, 0.1, 100.0);
  o.lidar.clear_max_range_m = l.number("clear_max_range_m", o.lidar.clear_max_range_m, 0.1, 100.0);
  const io::CheckedYaml d = y.child("depth");
  o.depth.min_height_m = d.number("min_height_m", o.depth.min_height_m, 0.0, 5.0);
  o.depth.max_height_m = d.number("max_height_m", o.depth.max_height_m, 0.0, 5.0);
  if (o.depth.min_height_m >= o.depth.max_height_m) throw input_error(y.file(), d.where("min_height_m"), "must be below max_height_m");
  o.depth.max_range_m = d.number("max_range_m", o.depth.max_range_m, 0.1, 20.0);
  o.depth.stride_px = d.integer("stride_px", o.depth.stride_px, 1, 16);
  o.depth.decay_s = d.number("decay_s", o.depth.decay_s, 0.0, 1e6);
  const io::CheckedYaml i = y.child("inflation");
  o.inflation.inscribed_radius_m = i.number("inscribed_radius_m", o.inflation.inscribed_radius_m, 0.0, 5.0);
  o.inflation.inflation_radius_m = i.number("inflation_radius_m", o.inflation.inflation_radius_m, 0.0, 10.0);
  if (o.inflation.inscribed_radius_m > o.inflation.inflation_radius_m)
    throw input_error(y.file(), i.where("inscribed_radius_m"), "must not exceed inflation_radius_m");
  o.inflation.cost_scaling_factor = i.number("cost_scaling_factor", o.inflation.cost_scaling_factor, 0.01, 100.0);
}

}  // namespace aimbot::stack::costmap
