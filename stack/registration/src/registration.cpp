// register_clouds: input validation, method dispatch, timing, and the
// acceptance checks every method goes through (a failing result falls back to
// the initial guess and says why; see registration.hpp).
#include "aimbot/stack/registration.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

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
  impl_ = std::move(impl);
}

const PointCloud& PreparedTarget::cloud() const { return impl_->cloud; }

namespace {

std::string fmt(const char* f, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

bool valid_options(const RegistrationOptions& o, std::string& why) {
  if (!(o.voxel_m >= 0) || !(o.max_correspondence_m > 0) || o.max_iterations < 1 || o.fast_levels < 0 ||
      o.sampling_step < 1 || !(o.gicp_growth_factor > 1) || !(o.gicp_start_correspondence_m > 0) ||
      !(o.colour_weight >= 0 && o.colour_weight < 1) || !(o.colour_gradient_floor > 0) ||
      !(o.knn_fine_max_points_per_cell >= 0)) {
    why = "invalid options (need voxel_m >= 0, max_correspondence_m > 0, max_iterations >= 1, fast_levels >= 0, "
          "sampling_step >= 1, gicp_growth_factor > 1, gicp_start_correspondence_m > 0, 0 <= colour_weight < 1, colour_gradient_floor > 0, knn_fine_max_points_per_cell >= 0)";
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

RegistrationResult finish(RegistrationResult r, const Eigen::Isometry3d& init, const RegistrationOptions& o,
                          std::chrono::steady_clock::time_point t0) {
  if (r.T_target_source.matrix().allFinite()) r.T_target_source = orthonormalized(r.T_target_source);
  if (r.failure.empty() && !r.T_target_source.matrix().allFinite()) r.failure = "non-finite transform";
  if (r.failure.empty() && r.inlier_ratio < o.min_inlier_ratio)
    r.failure = fmt("inlier ratio %.3f below %.3f", r.inlier_ratio, o.min_inlier_ratio);
  if (r.failure.empty() && r.rmse_m > o.max_rmse_m) r.failure = fmt("rmse %.4f m above %.4f m", r.rmse_m, o.max_rmse_m);
  if (r.failure.empty() && !r.converged) r.failure = "did not converge";
  r.converged = r.failure.empty();
  if (!r.converged) r.T_target_source = init;  // the caller's pose estimate
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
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
  RegistrationResult r;
  switch (options.method) {
    case RegistrationMethod::Fast:
      AIMBOT_CHECK(!prep.levels.empty(), "PreparedTarget was prepared for another method than fast");
      r = detail::register_fast(source, prep.levels, init, options);
      break;
    case RegistrationMethod::ColorIcp: r = detail::register_color_icp(source, prep.cloud, init, options); break;
    case RegistrationMethod::PclGicp: r = detail::register_pcl_gicp(source, prep.cloud, init, options); break;
  }
  return finish(r, init, options, t0);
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
