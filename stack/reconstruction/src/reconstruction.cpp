#include "aimbot/stack/reconstruction.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "aimbot/stack/cloud_ops.hpp"
#include "aimbot/stack/kdtree.hpp"
#include "multiview.hpp"
#include "registration_information.hpp"

namespace aimbot::stack {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

hal::PointCloud crop_range(const hal::PointCloud& cloud, double max_range_m) {
  hal::PointCloud out;
  const float max2 = static_cast<float>(max_range_m * max_range_m);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.points[i].squaredNorm() > max2) continue;
    out.points.push_back(cloud.points[i]);
    if (cloud.has_colors()) out.colors.push_back(cloud.colors[i]);
    if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
  }
  return out;
}

void append(hal::PointCloud& to, const hal::PointCloud& from) {
  // A cloud without colours joining a coloured model gets mid grey, so the
  // arrays stay aligned (PointCloud's contract).
  const bool colours = to.empty() ? from.has_colors() : to.has_colors();
  const bool normals = to.empty() ? from.has_normals() : to.has_normals();
  to.points.insert(to.points.end(), from.points.begin(), from.points.end());
  if (colours) {
    if (from.has_colors()) to.colors.insert(to.colors.end(), from.colors.begin(), from.colors.end());
    else to.colors.resize(to.points.size(), hal::Rgb8(128, 128, 128));
  }
  if (normals) {
    if (from.has_normals()) to.normals.insert(to.normals.end(), from.normals.begin(), from.normals.end());
    else to.normals.resize(to.points.size(), Eigen::Vector3f::UnitZ());
  }
}

// The points of `cloud` inside the bounding box of `near`, grown by margin_m.
hal::PointCloud crop_to(const hal::PointCloud& cloud, const hal::PointCloud& near, double margin_m) {
  if (near.empty()) return {};
  Eigen::Vector3f lo = near.points.front(), hi = lo;
  for (const auto& p : near.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3f m = Eigen::Vector3f::Constant(static_cast<float>(margin_m));
  lo -= m;
  hi += m;
  hal::PointCloud out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
    out.points.push_back(p);
    if (cloud.has_colors()) out.colors.push_back(cloud.colors[i]);
    if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
  }
  return out;
}

// Euclidean clusters found on a coarse copy (clustering 10^4 instead of
// 10^5 points; a detached fragment stays detached at that scale). Dropped
// clusters are few and small, so only fine points near a dropped coarse
// point are looked at, and they go when no kept coarse point is nearer.
hal::PointCloud drop_small_clusters(const hal::PointCloud& fine, double coarse_voxel_m, const ClusterFilterOptions& options) {
  const hal::PointCloud coarse = voxel_downsample(fine, coarse_voxel_m);
  const std::vector<std::uint8_t> keep = kept_cluster_mask(coarse, options);
  std::vector<Eigen::Vector3f> dropped, kept;
  for (std::size_t i = 0; i < coarse.size(); ++i) (keep[i] ? kept : dropped).push_back(coarse.points[i]);
  if (dropped.empty()) return fine;
  const KdTree dropped_tree(dropped);
  std::unique_ptr<KdTree> kept_tree;  // built only when some fine point is in doubt
  const float radius = static_cast<float>(coarse_voxel_m * 1.75);  // a voxel's diagonal: member to centroid
  hal::PointCloud out;
  for (std::size_t i = 0; i < fine.size(); ++i) {
    float d_drop = 0;
    if (dropped_tree.nearest(fine.points[i], radius, &d_drop) >= 0) {
      if (!kept_tree) kept_tree = std::make_unique<KdTree>(kept);
      float d_keep = 0;
      if (kept_tree->nearest(fine.points[i], radius, &d_keep) < 0 || d_keep > d_drop) continue;
    }
    out.points.push_back(fine.points[i]);
    if (fine.has_colors()) out.colors.push_back(fine.colors[i]);
    if (fine.has_normals()) out.normals.push_back(fine.normals[i]);
  }
  return out;
}

}  // namespace

ReconstructionResult reconstruct(const std::vector<Scan>& scans, const ReconstructionOptions& o) {
  ReconstructionResult result;
  const std::size_t n = scans.size();
  result.scans.resize(n);

  // 1. Per-scan clean-up: the model resolution first (the cluster filter and
  // MLS then run on 10^4 instead of 3*10^5 points), registration copies after.
  auto t0 = Clock::now();
  std::vector<hal::PointCloud> fine(n), coarse(n);
  for (std::size_t i = 0; i < n; ++i) {
    ScanReport& rep = result.scans[i];
    rep.name = scans[i].name;
    rep.raw_points = scans[i].cloud.size();
    hal::PointCloud c = voxel_downsample(crop_range(scans[i].cloud, std::max(o.max_range_m, o.model_max_range_m)), o.model_voxel_m);
    if (o.cluster_filter) c = drop_small_clusters(c, o.registration.voxel_m, o.cluster);
    if (o.mls) c = mls_smooth(c, o.mls_options);
    coarse[i] = voxel_downsample(crop_range(c, o.max_range_m), o.registration.voxel_m);
    fine[i] = crop_range(c, o.model_max_range_m);
    rep.filtered_points = fine[i].size();
  }
  result.seconds_filter = since(t0);

  // 2. Sequential registration, each scan seeded by the previous scan's
  // registered pose times the estimate's increment (the robot's odometry),
  // so registration corrects the increment instead of the whole pose.
  t0 = Clock::now();
  std::vector<Eigen::Isometry3d> T(n, Eigen::Isometry3d::Identity());
  std::vector<bool> accepted(n, false);
  hal::PointCloud model;  // registration resolution, world frame
  // Each scan prepared once as a target in its own frame (kd-trees,
  // covariances), for the previous-scan registration and the pairs of step 3.
  std::vector<PreparedTarget> targets;
  std::vector<detail::TargetWithNormals> normals;
  targets.reserve(n);
  normals.reserve(n);
  if (o.register_scans)
    for (std::size_t i = 0; i < n; ++i) {
      targets.emplace_back(coarse[i], o.registration);
      normals.push_back(detail::prepare_normals(coarse[i], o.registration.colour_weight > 0));
    }
  for (std::size_t i = 0; i < n; ++i) {
    ScanReport& rep = result.scans[i];
    if (i == 0) {
      T[0] = scans[0].has_pose ? scans[0].T_world_camera_estimate : Eigen::Isometry3d::Identity();
      accepted[0] = true;
      if (!scans[0].has_pose) rep.note = "no pose estimate: the model frame is this scan's";
    } else {
      Eigen::Isometry3d seed = T[i - 1];
      if (o.pose_prior == PosePrior::kAbsolute && scans[i].has_pose)
        seed = scans[i].T_world_camera_estimate;
      else if (scans[i].has_pose && scans[i - 1].has_pose)
        seed = T[i - 1] * scans[i - 1].T_world_camera_estimate.inverse() * scans[i].T_world_camera_estimate;
      else
        rep.note = "no pose estimate: seeded by the previous scan's pose";
      T[i] = seed;
      if (!o.register_scans) {
        accepted[i] = true;
      } else if (coarse[i].empty()) {
        rep.fell_back = true;
        rep.note = "empty after filtering: kept the pose estimate";
      } else {
        if (o.target == RegistrationTarget::kPrevious) {
          // In the previous scan's frame, against its prepared target.
          const Eigen::Isometry3d prior = T[i - 1].inverse() * seed;
          rep.registration = register_clouds(coarse[i], targets[i - 1], prior, o.registration);
          if (rep.registration.converged && scans[i].has_pose && scans[i - 1].has_pose) {
            // Where the views cannot tell (a wall slid along), the robot's
            // own increment stands.
            const detail::Mat6 H = detail::registration_information(coarse[i], normals[i - 1], rep.registration.T_target_source,
                                                                    2.0 * o.registration.voxel_m, o.registration.colour_gradient_floor)
                                         .total();
            int degenerate = 0;
            rep.registration.T_target_source = detail::combine_with_prior(rep.registration.T_target_source, H, prior, 0.05, &degenerate);
            if (degenerate) rep.note = std::to_string(degenerate) + " degenerate direction(s) kept from the pose estimate";
          }
          rep.registration.T_target_source = T[i - 1] * rep.registration.T_target_source;
        } else {
          // Only the part of the model the seeded scan can reach: preparing
          // the whole model (kd-trees, covariances) for every scan would make
          // a 60-scan run quadratic.
          rep.registration = register_clouds(coarse[i], crop_to(model, transformed(coarse[i], seed), o.registration.max_correspondence_m + 0.1),
                                             seed, o.registration);
        }
        const bool within = detail::correction_within(seed, rep.registration.T_target_source, o.max_correction_m, o.max_correction_deg);
        if (rep.registration.converged && within) {
          T[i] = rep.registration.T_target_source;
          accepted[i] = true;
        } else {
          rep.fell_back = true;
          rep.note = !rep.registration.converged ? "registration failed (" + rep.registration.failure + "): kept the pose estimate"
                                                 : "registration moved the estimate beyond the limits: kept the pose estimate";
        }
        // The colour-ICP paper's remedy against chained drift: every k-th
        // scan again against the scan k back, seeded by the chained pose.
        const std::size_t k = static_cast<std::size_t>(std::max(0, o.reregister_every));
        if (k > 1 && i % k == 0 && i >= k && !coarse[i - k].empty()) {
          const RegistrationResult r = register_clouds(coarse[i], targets[i - k], T[i - k].inverse() * T[i], o.registration);
          const Eigen::Isometry3d T_back = T[i - k] * r.T_target_source;
          if (r.converged && detail::correction_within(T[i], T_back, o.max_correction_m, o.max_correction_deg)) {
            T[i] = T_back;
            accepted[i] = true;
          }
        }
      }
    }
    result.fallbacks += rep.fell_back;
    if (o.target != RegistrationTarget::kPrevious) {
      append(model, transformed(coarse[i], T[i]));
      model = voxel_downsample(model, o.registration.voxel_m);
    }
  }
  result.T_world_camera_sequential = T;
  result.seconds_register = since(t0);

  // 3. Multi-view refinement over overlapping pairs.
  t0 = Clock::now();
  std::vector<std::pair<int, int>> pairs;
  if (o.refine && o.register_scans && n >= 2) {
    std::vector<std::optional<Eigen::Isometry3d>> estimates(n);
    for (std::size_t i = 0; i < n; ++i)
      if (scans[i].has_pose) estimates[i] = scans[i].T_world_camera_estimate;
    const detail::RefinementOutput r = detail::refine_poses(coarse, targets, normals, T, accepted, estimates, o.target == RegistrationTarget::kPrevious, o);
    T = r.T_world_camera;
    pairs = r.registered_pairs;
    result.pair_candidates = r.candidates;
    result.pair_edges = r.edges;
    result.loop_edges = r.loop_edges;
    result.refinement = r.graph;
  } else {
    for (std::size_t i = 1; i < n; ++i) pairs.emplace_back(static_cast<int>(i - 1), static_cast<int>(i));
  }
  result.T_world_camera = T;
  result.seconds_refine = since(t0);

  // 4. Colour gains from the overlaps, 5. merge.
  t0 = Clock::now();
  std::vector<hal::PointCloud> world(n);
  for (std::size_t i = 0; i < n; ++i) world[i] = transformed(fine[i], T[i]);
  if (o.colour_correction) {
    // Gains from the registration-resolution clouds: voxel means are less
    // noisy colour samples and 10x fewer to match.
    std::vector<hal::PointCloud> coarse_world(n);
    for (std::size_t i = 0; i < n; ++i) coarse_world[i] = transformed(coarse[i], T[i]);
    ColourCorrectionOptions co = o.colour;
    co.match_radius_m = std::max(co.match_radius_m, 0.5 * o.registration.voxel_m);
    result.colour = estimate_colour_gains(coarse_world, pairs, co);
    for (std::size_t i = 0; i < n; ++i) apply_colour_gains(world[i], result.colour.gains[i]);
  }
  for (const auto& w : world) append(result.model, w);
  result.model = voxel_downsample(result.model, o.model_voxel_m);
  if (o.final_mls) result.model = mls_smooth(result.model, o.mls_options, false);
  result.seconds_merge = since(t0);
  return result;
}

}  // namespace aimbot::stack
