#include "scan_session.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "aimbot/eval/model_metrics.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/io/scan_folder.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/stack/rgbd_cloud.hpp"
#include "reconstruct_command.hpp"

namespace aimbot::tools {
namespace {

// Drift of a chain of camera poses, the colour-ICP paper's way: both chains
// expressed from their first frame, the last frame's position error over
// the camera's path length.
struct ChainDrift {
  double final_error_m = 0, path_m = 0, percent = 0, rmse_m = 0;
};

ChainDrift chain_drift(const std::vector<Eigen::Isometry3d>& est, const std::vector<Eigen::Isometry3d>& truth) {
  ChainDrift d;
  if (est.size() != truth.size() || est.empty()) return d;
  const Eigen::Isometry3d A = truth.front() * est.front().inverse();
  double sum_sq = 0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const double e = ((A * est[i]).translation() - truth[i].translation()).norm();
    sum_sq += e * e;
    if (i) d.path_m += (truth[i].translation() - truth[i - 1].translation()).norm();
  }
  d.final_error_m = ((A * est.back()).translation() - truth.back().translation()).norm();
  d.percent = d.path_m > 0 ? 100.0 * d.final_error_m / d.path_m : std::nan("");
  d.rmse_m = std::sqrt(sum_sq / static_cast<double>(est.size()));
  return d;
}

void set_drift(eval::MetricsReport& r, const std::string& prefix, const ChainDrift& d) {
  r.set(prefix + "_drift_pct", d.percent);
  r.set(prefix + "_final_error_m", d.final_error_m);
  r.set(prefix + "_rmse_m", d.rmse_m);
}

}  // namespace

ScanSession::ScanSession(const ReconstructionRun& run, const sim::Scene& scene, const sim::CameraConfig& camera,
                         std::string out_dir, std::uint64_t seed)
    : run_(run), out_dir_(std::move(out_dir)), scene_(&scene), truth_camera_(camera) {
  surface_ = sim::sample_surface(scene, run.surface_spacing_m, seed);
  seen_.assign(surface_.size(), 0);
  std::filesystem::remove_all(out_dir_ + "/scans");  // a rerun must not fuse the last run's scans
}

void ScanSession::record(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_world_camera_estimate,
                         const Eigen::Isometry3d& T_world_camera_true) {
  io::write_scan(out_dir_ + "/scans", kScenarioEpochUnixS + frame.stamp, stack::rgbd_to_cloud(frame, 1, run_.depth_smoothing), T_world_camera_estimate);
  truth_.push_back(T_world_camera_true);
  estimate_.push_back(T_world_camera_estimate);
  // Which truth samples this frame saw: in the image, within the range the
  // reconstruction keeps, facing the camera, where the camera measured a
  // depth, and not hidden: at the exact depth of that pixel's ray (a looser
  // test against the measured depth counted the wall behind a poster 2 cm
  // proud of it as seen, and scored sharp models as incomplete there).
  const auto& k = frame.intrinsics;
  truth_camera_.true_depth(*scene_, T_world_camera_true, true_depth_);
  AIMBOT_CHECK(true_depth_.size() == frame.depth_m.size(), "the truth camera renders the frame's size");
  const Eigen::Isometry3f T_camera_world = T_world_camera_true.inverse().cast<float>();
  const Eigen::Vector3f camera_world = T_world_camera_true.translation().cast<float>();
  const float max_range2 = static_cast<float>(run_.options.model_max_range_m * run_.options.model_max_range_m);
  const float pixel_angle_rad = static_cast<float>(1.0 / k.fx_px);
  for (std::size_t i = 0; i < surface_.size(); ++i) {
    if (seen_[i]) continue;
    const Eigen::Vector3f p = T_camera_world * surface_[i].position_m;
    if (p.z() <= 0.05f || p.squaredNorm() > max_range2) continue;
    const int u = static_cast<int>(std::lround(k.fx_px * p.x() / p.z() + k.cx_px));
    const int v = static_cast<int>(std::lround(k.fy_px * p.y() / p.z() + k.cy_px));
    if (u < 0 || v < 0 || u >= k.width_px || v >= k.height_px) continue;
    const Eigen::Vector3f to_camera = camera_world - surface_[i].position_m;
    const float facing = surface_[i].normal.dot(to_camera.normalized());
    if (facing <= 0.0f) continue;
    const std::size_t px = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width_px) + static_cast<std::size_t>(u);
    if (!(frame.depth_m[px] > 0.0f)) continue;
    // The sample is up to ~0.7 px off the pixel's ray: on a surface at
    // incidence theta its depth differs from the ray's by up to
    // 0.7 px * z / f * tan(theta) (tan capped at the camera's 78 deg limit).
    const float tan_incidence = std::min(5.0f, std::sqrt(std::max(0.0f, 1.0f - facing * facing)) / facing);
    const float tolerance = 0.003f + 0.7f * p.z() * pixel_angle_rad * tan_incidence;
    if (std::abs(true_depth_[px] - p.z()) < tolerance) seen_[i] = 1;
  }
}

void ScanSession::finish(const Eigen::Isometry3d& T_world_est, const hal::OccupancyGrid& truth_map,
                         const hal::OccupancyGrid* robot_map, double lidar_height_m, eval::MetricsReport& report) const {
  report.set("recon_scans", static_cast<double>(truth_.size()));
  if (truth_.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<io::ScanFile> files = io::read_scan_folder(out_dir_ + "/scans");
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ReconstructOutput out = reconstruct_scans(std::move(files), run_.options, out_dir_ + "/reconstruction");
  const auto& r = out.result;
  report.set("recon_fallbacks", r.fallbacks);
  report.set("recon_pair_edges", r.pair_edges);
  report.set("recon_loop_edges", r.loop_edges);
  report.set("recon_seconds_per_scan", (read_s + out.seconds_total) / static_cast<double>(truth_.size()));
  report.set("recon_model_points", static_cast<double>(r.model.size()));
  report.set("recon_colour_diff_before", r.colour.mean_abs_diff_before);
  report.set("recon_colour_diff_after", r.colour.mean_abs_diff_after);
  report.set("recon_colour_diff_ratio", r.colour.mean_abs_diff_before > 0 ? r.colour.mean_abs_diff_after / r.colour.mean_abs_diff_before
                                                                          : std::nan(""));
  set_drift(report, "recon_estimate", chain_drift(estimate_, truth_));
  set_drift(report, "recon_sequential", chain_drift(r.T_world_camera_sequential, truth_));
  set_drift(report, "recon_refined", chain_drift(r.T_world_camera, truth_));
  for (const stack::RegistrationMethod method : run_.compare_methods) {
    for (const int every : {0, run_.compare_reregister_every}) {
      stack::ReconstructionOptions o = run_.options;
      o.registration.method = method;
      o.refine = false;
      o.colour_correction = false;
      o.reregister_every = every;
      const std::string name = std::string("recon_") + stack::to_string(method) + (every > 0 ? "_remedy" : "");
      const ReconstructOutput c = reconstruct_scans(io::read_scan_folder(out_dir_ + "/scans"), o, out_dir_ + "/" + name);
      set_drift(report, name, chain_drift(c.result.T_world_camera_sequential, truth_));
      report.set(name + "_fallbacks", c.result.fallbacks);
      report.set(name + "_seconds_per_scan", c.result.seconds_register / static_cast<double>(truth_.size()));
      if (run_.compare_reregister_every == 0) break;
    }
  }
  io::write_tum(out_dir_ + "/reconstruction/camera_groundtruth.tum", [&] {
    std::vector<hal::StampedPose> s;
    for (std::size_t i = 0; i < truth_.size(); ++i) s.push_back({out.stamps_s[i], truth_[i]});
    return s;
  }());

  // The model in the world frame, scored against the surfaces the cameras saw.
  std::vector<Eigen::Vector3f> model_world;
  model_world.reserve(r.model.size());
  const Eigen::Isometry3f A = T_world_est.cast<float>();
  for (const auto& p : r.model.points) model_world.push_back(A * p);
  std::vector<Eigen::Vector3f> truth_points, truth_normals;
  for (const auto& s : surface_) {
    truth_points.push_back(s.position_m);
    truth_normals.push_back(s.normal);
  }
  const eval::ModelMetrics m = eval::evaluate_model(model_world, truth_points, truth_normals, &seen_);
  report.set("recon_truth_seen_points", static_cast<double>(m.truth_points));
  report.set("recon_accuracy_mean_m", m.accuracy_mean_m);
  report.set("recon_accuracy_median_m", m.accuracy_median_m);
  report.set("recon_accuracy_rms_m", m.accuracy_rms_m);
  report.set("recon_completeness_2cm", m.completeness_2cm);
  report.set("recon_fscore_1cm", m.fscore[0]);
  report.set("recon_fscore_2cm", m.fscore[1]);
  report.set("recon_fscore_5cm", m.fscore[2]);
  // The original robot's proposed check: the model sliced at the LiDAR's
  // height against the 2D map (the robot's own when it built one).
  const eval::SliceMetrics slice = robot_map ? eval::slice_vs_map(r.model.points, *robot_map, lidar_height_m)
                                             : eval::slice_vs_map(model_world, truth_map, lidar_height_m);
  report.set("recon_slice_mse_m2", slice.mean_sq_m2);
  report.set("recon_slice_points", static_cast<double>(slice.points));
}

}  // namespace aimbot::tools
