// Scan planning inside a scenario run (the `plan:` block): plan on the run's
// SLAM map (when the robot ran SLAM) or on the world's ground-truth grid,
// then score the plan against the world's true surfaces (eval/plan_coverage.hpp
// with the true world's rays). Evaluation code: it uses ground truth, so it
// lives here, never in stack/.
//
// What is counted: see eval/plan_coverage.hpp.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/raycaster.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"
#include "aimbot/io/checked_yaml.hpp"

namespace aimbot::tools {

// Batched occlusion test in the true world: is the surface point p visible
// from at least one origin? A hit no nearer than p (minus 4 mm) counts. The
// caller puts p just off its surface (5 mm along the normal), so the surface
// itself is never nearer; a poster 1.5 cm proud of a wall hides the wall.
inline constexpr float kOcclusionTolerance_m = 0.004f;
bool any_visible(const sim::Raycaster& rc, const Eigen::Vector3f& p, const std::vector<Eigen::Vector3f>& origins);

struct PlanScenarioSpec {
  bool enabled = false;
  double surface_spacing_m = 0.05;
  stack::planning::ScanPlanConfig config;
};

// Reads the `plan:` block (keys: enabled, surface_spacing_m, config: the
// planner keys of `aimbot plan --config`). Throws InputError.
void read_plan_spec(const io::CheckedYaml& y, const hal::RobotDescription& robot, PlanScenarioSpec& spec);

// Plans on `map` (map frame; T_world_map puts it in the world), writes
// plan.json + plan.png into out_dir and sets metrics plan_status (0 ok),
// plan_map_from_slam (1 SLAM map, 0 ground-truth grid), plan_goals,
// plan_tour_m, plan_coverage_2d, plan_coverage, plan_coverage_all,
// plan_wall_points, plan_scannable_points, plan_goals_blocked (goals where the
// robot's body cylinder would intersect the world, e.g. under a table the
// LiDAR cannot see).
void run_plan_in_scenario(const PlanScenarioSpec& spec, const hal::OccupancyGrid& map, const Eigen::Isometry3d& T_world_map,
                          bool map_from_slam, const hal::Pose2& start_world, const hal::OccupancyGrid& truth_grid,
                          const sim::Scene& scene, const sim::CameraConfig& camera, const hal::RobotDescription& robot,
                          const std::string& out_dir, eval::MetricsReport& report);

}  // namespace aimbot::tools
