// register_clouds: input validation, method dispatch, timing, and the
// judgement every method's result goes through (judge.cpp; a failing result
// falls back to the initial guess and says why; see registration.hpp).
#include "aimbot/stack/registration.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "aimbot/hal/error.hpp"
#include "registration_internal.hpp"

namespace aimbot::stack {

RegistrationMethod parse_registration_method(const std::string& name, const std::string& where) {
  if (name == "fast") return RegistrationMethod::Fast;
  if (name == "color_icp") return RegistrationMethod::ColorIcp;
  if (name == "gicp") return RegistrationMethod::PclGicp;
  throw input_error(where, "", "unknown registration method '" + name + "' (want fast, color_icp or gicp)");
}

const char* to_string(RegistrationMethod m) {
  switch (m) {
    case RegistrationMethod::Fast: return "fast";
    case RegistrationMethod::ColorIcp: return "color_icp";
    case RegistrationMethod::PclGicp: return "gicp";
  }
  return "?";
}

PreparedTarget::PreparedTarget(const PointCloud& target, const RegistrationOptions& options) {
  auto impl = std::make_shared<Impl>();
  impl->cloud = target;
  impl->options = options;
  // Only Fast uses the pyramid; the other methods start from the raw cloud.
  if (!target.empty() && options.method == RegistrationMethod::Fast) impl->levels = detail::make_pyramid(target, options, /*knn_fine=*/true, /*build_trees=*/true);
  // The judgement's view of the target: Fast's finest level when there is one.
  if (!impl->levels.empty()) impl->judge = detail::judge_cloud(impl->levels.back());
  else if (!target.empty()) impl->judge = detail::judge_cloud(target, options, /*target=*/true);
  impl_ = std::move(impl);
}

const PointCloud& PreparedTarget::cloud() const { return impl_->cloud; }

namespace {

bool valid_options(const RegistrationOptions& o, std::string& why) {
  if (!(o.voxel_m >= 0) || !(o.max_correspondence_m > 0) || o.max_iterations < 1 || o.fast_levels < 0 ||
      o.sampling_step < 1 || !(o.gicp_growth_factor > 1) || !(o.gicp_start_correspondence_m > 0) ||
      !(o.colour_weight >= 0 && o.colour_weight < 1) || !(o.colour_gradient_floor > 0) ||
      !(o.knn_fine_max_points_per_cell >= 0) || !(o.roughness_ratio > 0) || !(o.min_plane_rmse_ratio >= 0) ||
      !(o.max_plane_rmse_ratio >= o.min_plane_rmse_ratio) || !(o.min_direction_share >= 0) ||
      !(o.degenerate_information > 0) || !(o.max_motion_ratio > 0)) {
    why = "invalid options (need voxel_m >= 0, max_correspondence_m > 0, max_iterations >= 1, fast_levels >= 0, "
          "sampling_step >= 1, gicp_growth_factor > 1, gicp_start_correspondence_m > 0, 0 <= colour_weight < 1, colour_gradient_floor > 0, "
          "knn_fine_max_points_per_cell >= 0, roughness_ratio > 0, 0 <= min_plane_rmse_ratio <= max_plane_rmse_ratio, min_direction_share >= 0, degenerate_information > 0, max_motion_ratio > 0)";
    return false;
  }
  return true;
}

// Chained products of poses drift away from SO(3) in the last bits, and an
// Isometry's inverse (a transpose) then amplifies the drift every time a
// caller chains a result: the rotation is projected back onto SO(3) on the
// way in and out (nearest rotation via the quaternion).
Eigen::Isometry3d orthonormalized(const Eigen::Isometry3d& T) {
  Eigen::Isometry3d out = T;
  out.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  return out;
}

// The method's own failure first (it knows why it stopped), then the
// judgement, then a method that ran out of iterations.
// `j` receives the judgement of the result returned, for the restart.
RegistrationResult finish(RegistrationResult r, const Eigen::Isometry3d& init, const detail::Judge& judge, double search_rad,
                          std::chrono::steady_clock::time_point t0, detail::Judgement& j) {
  if (r.T_target_source.matrix().allFinite()) r.T_target_source = orthonormalized(r.T_target_source);
  j = judge(r.T_target_source, search_rad);
  r.inlier_ratio = j.inlier_ratio;
  r.rmse_m = j.rmse_m;
  r.plane_rmse_m = j.plane_rmse_m;
  r.direction_share = j.direction_share;
  r.degenerate_directions = j.degenerate_directions;
  r.motion_m = j.motion_m;
  r.allowed_motion_m = j.allowed_motion_m;
  if (r.failure.empty()) r.failure = j.failure;
  if (r.failure.empty() && !r.converged) r.failure = "did not converge";
  r.converged = r.failure.empty();
  if (!r.converged) r.T_target_source = init;  // the caller's pose estimate
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// The restart of RegistrationOptions::verify_restart: the result moved
// one inlier distance (RMS over the source) along the inliers' weakest
// direction, about their centroid, then the method again without its extra
// starts. Returns the failure, empty when the method came back.
std::string restart_disagrees(const RegistrationResult& first, const detail::Judgement& j, const detail::Judge& judge,
                              const detail::JudgeCloud& source, const RegistrationOptions& options,
                              const std::function<RegistrationResult(const Eigen::Isometry3d&, const RegistrationOptions&)>& run) {
  const double push_m = judge.inlier_distance_m(), tolerance_m = 0.5 * judge.inlier_distance_m();
  Eigen::Matrix<double, 6, 1> u = Eigen::Matrix<double, 6, 1>::Unit(3);  // x when the inliers gave no direction
  if (j.weakest_direction.norm() > 0) u = j.weakest_direction.normalized();
  u *= push_m;
  const Eigen::Vector3d w = u.head<3>() / j.radius_m;
  Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
  if (w.norm() > 0) P.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  P = Eigen::Translation3d(j.centroid + u.tail<3>()) * P * Eigen::Translation3d(-j.centroid);
  RegistrationOptions again = options;
  again.fast_search_deg = 0.0;
  const RegistrationResult second = run(P * first.T_target_source, again);
  if (!second.T_target_source.matrix().allFinite()) return "consistency: the restart gave a non-finite transform";
  double sq = 0;
  for (const auto& p : source.points)
    sq += (second.T_target_source * p.cast<double>() - first.T_target_source * p.cast<double>()).squaredNorm();
  const double apart_m = std::sqrt(sq / static_cast<double>(std::max<std::size_t>(1, source.points.size())));
  if (apart_m <= tolerance_m) return "";
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "consistency: restarted %.4f m off along its least constrained direction, the method ended %.4f m (RMS) from "
                "its first result, beyond %.4f m (a flat or ambiguous direction, e.g. a corridor along its axis)",
                push_m, apart_m, tolerance_m);
  return buf;
}

RegistrationResult reject(const std::string& why, const Eigen::Isometry3d& init, std::chrono::steady_clock::time_point t0) {
  RegistrationResult r;
  r.failure = why;
  r.T_target_source = init;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace

RegistrationResult register_clouds(const PointCloud& source, const PreparedTarget& target,
                                   const Eigen::Isometry3d& init_in, const RegistrationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Isometry3d init = init_in.matrix().allFinite() ? orthonormalized(init_in) : init_in;
  const auto& prep = target.impl();
  AIMBOT_CHECK(prep.options.voxel_m == options.voxel_m && prep.options.fast_levels == options.fast_levels &&
                   prep.options.covariance_neighbours == options.covariance_neighbours &&
                   prep.options.knn_fine_max_points_per_cell == options.knn_fine_max_points_per_cell &&
                   (prep.options.colour_weight > 0) == (options.colour_weight > 0),
               "PreparedTarget built with other voxel_m/fast_levels/covariance_neighbours/knn_fine_max_points_per_cell/colour use");
  std::string why;
  if (!valid_options(options, why)) return reject(why, init, t0);
  if (!init.matrix().allFinite()) return reject("non-finite initial guess", Eigen::Isometry3d::Identity(), t0);
  if (source.empty()) return reject("empty source cloud", init, t0);
  if (prep.cloud.empty()) return reject("empty target cloud", init, t0);
  if (options.method == RegistrationMethod::Fast)
    AIMBOT_CHECK(!prep.levels.empty(), "PreparedTarget was prepared for another method than fast");
  // Fast's source pyramid once, for the first run and the restart (which
  // changes no option the pyramid depends on); its finest level is the
  // judgement's source cloud too.
  std::vector<detail::GicpLevel> source_levels;
  if (options.method == RegistrationMethod::Fast) source_levels = detail::make_pyramid(source, options, /*knn_fine=*/false, /*build_trees=*/false);
  const detail::JudgeCloud source_judged = options.method == RegistrationMethod::Fast && options.voxel_m > 0
                                               ? detail::judge_source_cloud(source_levels.back())
                                               : detail::judge_cloud(source, options, /*target=*/false);
  const detail::Judge judge(source_judged, prep.judge, init, options);
  double search_rad = 0.0;
  const auto run = [&](const Eigen::Isometry3d& start, const RegistrationOptions& o) {
    switch (o.method) {
      case RegistrationMethod::Fast: return detail::register_fast(source_levels, prep.levels, start, o, judge, search_rad);
      case RegistrationMethod::ColorIcp: return detail::register_color_icp(source, prep.cloud, start, o);
      case RegistrationMethod::PclGicp: break;
    }
    return detail::register_pcl_gicp(source, prep.cloud, start, o, judge);
  };
  RegistrationResult r = run(init, options);
  const double first_search_rad = search_rad;
  detail::Judgement j;
  r = finish(r, init, judge, first_search_rad, t0, j);
  if (r.converged && options.verify_restart) {
    r.failure = restart_disagrees(r, j, judge, source_judged, options, run);
    if (!r.failure.empty()) {
      r.converged = false;
      r.T_target_source = init;
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return r;
}

RegistrationResult register_clouds(const PointCloud& source, const PointCloud& target,
                                   const Eigen::Isometry3d& init, const RegistrationOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string why;
  if (!valid_options(options, why)) return reject(why, init, t0);
  if (target.empty()) return reject("empty target cloud", init, t0);
  if (source.empty()) return reject("empty source cloud", init, t0);
  RegistrationResult r = register_clouds(source, PreparedTarget(target, options), init, options);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace aimbot::stack
