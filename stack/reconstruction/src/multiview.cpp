#include "multiview.hpp"

#include <algorithm>
#include <cmath>

#include "aimbot/stack/cloud_ops.hpp"
#include "aimbot/stack/kdtree.hpp"

namespace aimbot::stack::detail {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Edge weights. A verified ICP pair constrains translation to a few mm and
// rotation to a tenth of a degree on room-scale RGB-D overlaps (the depth
// noise averaged over 10^3-10^4 pairs); scaled by the inlier share so a thin
// overlap counts less. A chained seed without registration (a fallback) is
// only the pose estimate's increment: centimetres and degrees.
Mat6 information(double sigma_t_m, double sigma_r_rad, double scale) {
  Mat6 info = Mat6::Zero();
  info.diagonal().head<3>().setConstant(scale / (sigma_t_m * sigma_t_m));
  info.diagonal().tail<3>().setConstant(scale / (sigma_r_rad * sigma_r_rad));
  return info;
}

double overlap_share(const std::vector<Eigen::Vector3f>& points_world, const KdTree& other, double radius_m) {
  if (points_world.empty()) return 0.0;
  std::size_t near = 0;
  for (const auto& p : points_world) near += other.nearest(p, static_cast<float>(radius_m)) >= 0;
  return static_cast<double>(near) / static_cast<double>(points_world.size());
}

// Odometry edges between consecutive scans with pose estimates. How much to
// trust them is measured, not assumed: the median disagreement between the
// estimate's increments and the verified registrations of the same pairs
// (registration noise and odometry noise both count in it, so odometry is
// never trusted more than the data supports). Without verified pairs:
// wheel odometry's typical 1 mm + 2 % of the step and 0.1 deg + 1 deg/m.
void add_odometry_edges(const std::vector<std::optional<Eigen::Isometry3d>>& estimates,
                        const std::vector<std::optional<Eigen::Isometry3d>>& registered, PoseGraph3d& graph) {
  const std::size_t n = estimates.size();
  std::vector<double> dt, dr;
  for (std::size_t j = 1; j < n; ++j) {
    if (!estimates[j - 1] || !estimates[j] || !registered[j]) continue;
    const Eigen::Isometry3d d = registered[j]->inverse() * (estimates[j - 1]->inverse() * *estimates[j]);
    dt.push_back(d.translation().norm());
    dr.push_back(Eigen::AngleAxisd(d.linear()).angle());
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const bool measured = dt.size() >= 5;
  const double sigma_t = measured ? std::max(0.001, median(dt)) : 0.0, sigma_r = measured ? std::max(0.05 * M_PI / 180.0, median(dr)) : 0.0;
  for (std::size_t j = 1; j < n; ++j) {
    if (!estimates[j - 1] || !estimates[j]) continue;
    const Eigen::Isometry3d z = estimates[j - 1]->inverse() * *estimates[j];
    const double step_m = z.translation().norm();
    const Mat6 info = measured ? information(sigma_t, sigma_r, 1.0)
                               : information(0.001 + 0.02 * step_m, (0.1 + 1.0 * step_m) * M_PI / 180.0, 1.0);
    graph.add_edge({static_cast<int>(j) - 1, static_cast<int>(j), z, info, false});
  }
}

}  // namespace

bool correction_within(const Eigen::Isometry3d& seed, const Eigen::Isometry3d& result, double max_m, double max_deg) {
  const Eigen::Isometry3d d = seed.inverse() * result;
  return d.translation().norm() <= max_m && Eigen::AngleAxisd(d.linear()).angle() <= max_deg * M_PI / 180.0;
}

RefinementOutput refine_poses(const std::vector<hal::PointCloud>& clouds, const std::vector<PreparedTarget>& targets,
                              const std::vector<TargetWithNormals>& normals, const std::vector<Eigen::Isometry3d>& T_world_camera, const std::vector<bool>& sequential_ok,
                              const std::vector<std::optional<Eigen::Isometry3d>>& estimates, bool consecutive_verified,
                              const ReconstructionOptions& o) {
  const int n = static_cast<int>(clouds.size());
  RefinementOutput out;
  out.T_world_camera = T_world_camera;
  if (n < 2) return out;
  // Coarse world-frame copies for the overlap test.
  std::vector<std::vector<Eigen::Vector3f>> coarse(static_cast<std::size_t>(n));
  std::vector<KdTree> index;
  index.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    coarse[static_cast<std::size_t>(i)] =
        transformed(voxel_downsample(clouds[static_cast<std::size_t>(i)], o.overlap_voxel_m), T_world_camera[static_cast<std::size_t>(i)]).points;
    index.emplace_back(coarse[static_cast<std::size_t>(i)]);
  }
  PoseGraph3d graph;
  for (int i = 0; i < n; ++i) graph.add_node(T_world_camera[static_cast<std::size_t>(i)]);
  RegistrationOptions reg = o.registration;
  // Pairs to register: every near pair in sequence (gap <= kLocalWindow) and,
  // per scan, the kLoopPartners non-local scans it overlaps most (loop
  // closures). Registering every overlapping pair would be quadratic on long
  // drives for little gain: a few strong loop edges fix the drift.
  constexpr int kLocalWindow = 2, kLoopPartners = 2;
  std::vector<std::optional<Eigen::Isometry3d>> consecutive_registration(static_cast<std::size_t>(n));
  for (int j = 1; j < n; ++j) {
    std::vector<std::pair<double, int>> local, loops;
    for (int i = 0; i < j; ++i) {
      if (o.max_pair_gap > 0 && j - i > o.max_pair_gap) continue;
      const double share = std::min(overlap_share(coarse[static_cast<std::size_t>(j)], index[static_cast<std::size_t>(i)], o.overlap_voxel_m),
                                    overlap_share(coarse[static_cast<std::size_t>(i)], index[static_cast<std::size_t>(j)], o.overlap_voxel_m));
      if (j - i == 1 || (share >= o.min_overlap && j - i <= kLocalWindow)) local.emplace_back(share, i);
      else if (share >= o.min_overlap) loops.emplace_back(share, i);
    }
    // The loop partners farthest back in the sequence: they bound the drift
    // accumulated in between (the nearest ones add little to the local edges).
    std::sort(loops.begin(), loops.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    if (loops.size() > kLoopPartners) loops.resize(kLoopPartners);
    local.insert(local.end(), loops.begin(), loops.end());
    for (const auto& [share, i] : local) {
      const bool consecutive = j == i + 1;
      const Eigen::Isometry3d seed = T_world_camera[static_cast<std::size_t>(i)].inverse() * T_world_camera[static_cast<std::size_t>(j)];
      const bool seq_ok = sequential_ok[static_cast<std::size_t>(j)];
      // A consecutive pair that does not verify keeps the chain connected
      // through its seed increment (the sequential result or the estimate).
      const PoseGraph3dEdge chain{i, j, seed, information(seq_ok ? 0.01 : 0.05, (seq_ok ? 0.5 : 2.0) * M_PI / 180.0, 1.0), false};
      if (share < o.min_overlap) {
        if (consecutive) graph.add_edge(chain);
        continue;
      }
      ++out.candidates;
      const double inlier_m = 2.0 * o.registration.voxel_m;
      auto measured_information = [&](const Eigen::Isometry3d& Z) {
        return edge_information(registration_information(clouds[static_cast<std::size_t>(j)], normals[static_cast<std::size_t>(i)], Z, inlier_m,
                                                         o.registration.colour_gradient_floor)
                                    .total(),
                                Z);
      };
      if (consecutive && consecutive_verified && seq_ok) {
        graph.add_edge({i, j, seed, measured_information(seed), false});
        consecutive_registration[static_cast<std::size_t>(j)] = seed;
        out.registered_pairs.emplace_back(i, j);
        ++out.edges;
        continue;
      }
      const RegistrationResult r = register_clouds(clouds[static_cast<std::size_t>(j)], targets[static_cast<std::size_t>(i)], seed, reg);
      const bool ok = r.converged && correction_within(seed, r.T_target_source, o.max_correction_m, o.max_correction_deg);
      if (!ok) {
        if (consecutive) graph.add_edge(chain);
        continue;
      }
      graph.add_edge({i, j, r.T_target_source, measured_information(r.T_target_source), !consecutive});
      if (consecutive) consecutive_registration[static_cast<std::size_t>(j)] = r.T_target_source;
      out.registered_pairs.emplace_back(i, j);
      ++out.edges;
      out.loop_edges += !consecutive;
    }
  }
  if (o.pose_prior == PosePrior::kAbsolute) {
    const int anchor = graph.add_node(Eigen::Isometry3d::Identity(), true);  // the map frame
    for (int i = 0; i < n; ++i)
      if (const auto& e = estimates[static_cast<std::size_t>(i)])
        graph.add_edge({anchor, i, *e, information(o.prior_sigma_m, o.prior_sigma_deg * M_PI / 180.0, 1.0), false});
  } else {
    add_odometry_edges(estimates, consecutive_registration, graph);
  }
  out.graph = graph.optimize();
  out.T_world_camera.assign(graph.poses().begin(), graph.poses().begin() + n);
  return out;
}

}  // namespace aimbot::stack::detail
