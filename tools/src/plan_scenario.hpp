// Scan planning inside a scenario run (the `plan:` block): plan on the run's
// SLAM map (when slam.enabled) or on the world's ground-truth grid, then
// score the plan against the world's true surfaces. Evaluation code: it uses
// ground truth, so it lives here, never in stack/.
//
// What is counted (plan_coverage):
//  - wall surface: points of sim::sample_surface (one per spacing_m^2) whose
//    normal is vertical-ish (|n.z| < 0.3) and whose height is in
//    [0, camera.wall_height_m] and that face the building's inside (0.1 m
//    along the normal the ground-truth grid is not unknown: the outer faces
//    of the outer walls are excluded); furniture sides count as well (they
//    are vertical surfaces too);
//  - scannable: of those, the points some viewpoint could see: a camera at
//    the planner's camera height over a reachable cell (0.5 m lattice of the
//    ground-truth grid inflated by the robot radius), aimed at the point at
//    one of the sweep's tilts, with the point inside the vertical field of
//    view, depth (along the axis) in the valid range, and an unoccluded ray
//    (Embree);
//  - covered: scannable points inside at least one planned shot's frustum
//    (the sim camera's fields of view and valid depth range, the URDF chain
//    base_footprint -> camera_optical_frame at the shot's pan and tilt) with
//    an unoccluded ray. plan_coverage = covered / scannable;
//    plan_coverage_all = covered / all wall points.
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "aimbot/eval/metrics_report.hpp"
#include "aimbot/hal/robot_description.hpp"
#include "aimbot/hal/types.hpp"
#include "aimbot/sim/scene.hpp"
#include "aimbot/sim/sensors.hpp"
#include "aimbot/stack/planning/scan_plan.hpp"
#include "scan_stops.hpp"

namespace aimbot::tools {

class CheckedYaml;

struct PlanScenarioSpec {
  bool enabled = false;
  double surface_spacing_m = 0.05;
  stack::planning::ScanPlanConfig config;
};

// Reads the `plan:` block (keys: enabled, surface_spacing_m, config: the
// planner keys of `aimbot plan --config`). Throws InputError.
void read_plan_spec(const CheckedYaml& y, const std::string& robot_path, PlanScenarioSpec& spec);

// The plan as scan stops for the scenario's StopScanner: one stop per shot
// (the base turns to the shot's yaw, the PTU to its pan and tilt), with the
// tour's grid paths between goals as pass-through waypoints every ~0.5 m.
std::vector<ScanStop> stops_from_plan(const stack::planning::ScanPlan& plan, bool from_start);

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
