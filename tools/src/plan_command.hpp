// `aimbot plan MAP.yaml --out DIR [--config PLAN.yaml] [--start X Y]`: scan
// planning on a map_server map. Writes DIR/plan.json and DIR/plan.png
// (atomically). Exit 0 when a plan was made (warnings such as unreachable
// islands are in plan.json and on stdout); a map the planner cannot use
// (empty, no free cell, no reachable goal) is bad input: plan.json records
// the failure and the command throws InputError "MAP: planning: what".
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "aimbot/hal/types.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"

namespace aimbot::tools {

// plan.json text: status, message, goals (x_m, y_m, base_yaw_deg, shots with
// base_yaw_deg, pan_deg, tilt_deg, heading_deg, knw), tour length, every
// ordering's length, the exact optimum (or null), coverage counts, timings.
std::string plan_json(const stack::planning::ScanPlan& plan, const std::string& map_path);

// The map with tour paths (blue), goals (red, numbered in tour order) and
// shot headings (green: K-nearest walls, yellow: complementary), the wall
// cells the shots will miss (orange: left uncovered, magenta: seen from no
// place the robot can stand), cropped to the known map, as PNG bytes.
std::string render_plan_png(const hal::OccupancyGrid& grid, const stack::planning::ScanPlan& plan,
                            const std::optional<Eigen::Vector2d>& start_m);

struct PlanCommandOptions {
  std::string map_path;
  std::string out_dir;
  std::string config_path;  // empty: defaults
  std::optional<Eigen::Vector2d> start_m;
};

int plan_command(const PlanCommandOptions& options);

}  // namespace aimbot::tools
