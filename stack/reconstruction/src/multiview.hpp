// Internal: step 3 of reconstruct(), multi-view refinement over every
// overlapping scan pair.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "aimbot/stack/reconstruction.hpp"
#include "registration_information.hpp"

namespace aimbot::stack::detail {

struct RefinementOutput {
  std::vector<Eigen::Isometry3d> T_world_camera;
  std::vector<std::pair<int, int>> registered_pairs;  // (i, j) with a verified registration
  int candidates = 0, edges = 0, loop_edges = 0;
  PoseGraph3dResult graph;
};

// clouds: per scan, in its camera frame, at registration resolution.
// sequential_ok[i]: scan i's sequential registration (against i-1 or the
// model) was accepted. consecutive_verified: step 2 registered scan i
// against scan i-1 itself (target "previous"), so that pair is not
// registered again.
// targets[i]: clouds[i] prepared as a registration target (shared with step 2);
// normals[i]: the same with normals, for the edges' information.
// estimates[i]: the robot's pose estimate of scan i, or nullopt: consecutive
// estimates add odometry edges, so the graph weighs registration against the
// robot's own motion estimate instead of trusting either alone.
RefinementOutput refine_poses(const std::vector<hal::PointCloud>& clouds, const std::vector<PreparedTarget>& targets,
                              const std::vector<TargetWithNormals>& normals, const std::vector<Eigen::Isometry3d>& T_world_camera, const std::vector<bool>& sequential_ok,
                              const std::vector<std::optional<Eigen::Isometry3d>>& estimates, bool consecutive_verified,
                              const ReconstructionOptions& options);

// Rigid correction between a seed and a result within the limits.
bool correction_within(const Eigen::Isometry3d& seed, const Eigen::Isometry3d& result, double max_m, double max_deg);

}  // namespace aimbot::stack::detail
