#include "scan_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "aimbot/eval/model_metrics.hpp"
#include "aimbot/eval/plot.hpp"
#include "aimbot/eval/rooms.hpp"
#include "aimbot/eval/trajectory_metrics.hpp"
#include "aimbot/hal/error.hpp"
#include "aimbot/io/scan_folder.hpp"
#include "aimbot/io/tum.hpp"
#include "model_views.hpp"
#include "wall_coverage_map.hpp"
#include "plan_scenario.hpp"
#include "aimbot/stack/rgbd_cloud.hpp"
#include "reconstruct_command.hpp"

namespace aimbot::tools {
namespace {

using eval::ChainDrift;
using eval::chain_drift;

void set_drift(eval::MetricsReport& r, const std::string& prefix, const ChainDrift& d) {
  r.set(prefix + "_drift_pct", d.percent);
  r.set(prefix + "_final_error_m", d.final_error_m);
  r.set(prefix + "_rmse_m", d.rmse_m);
}

std::vector<Eigen::Vector3f> positions_of(const std::vector<sim::SurfacePoint>& s) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : s) out.push_back(p.position_m);
  return out;
}

std::vector<Eigen::Vector3f> normals_of(const std::vector<sim::SurfacePoint>& s) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : s) out.push_back(p.normal);
  return out;
}

}  // namespace

ScanScoring::ScanScoring(const ReconstructionRun& run, const sim::Scene& scene, const sim::CameraConfig& camera, std::string scans_dir,
                         std::string out_dir, std::uint64_t seed)
    : run_(run), scans_dir_(std::move(scans_dir)), out_dir_(std::move(out_dir)), scene_(&scene), truth_camera_(camera),
      surface_(sim::sample_surface(scene, run.surface_spacing_m, seed)),
      visibility_(positions_of(surface_), normals_of(surface_), run.options.model_max_range_m) {}

void ScanScoring::record(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_world_camera_true) {
  truth_.push_back(T_world_camera_true);
  truth_camera_.true_depth(*scene_, T_world_camera_true, true_depth_);
  visibility_.add_frame(frame, true_depth_, T_world_camera_true);
}

void ScanScoring::rendered(const hal::RgbdFrame& frame, const Eigen::Isometry3d& T_world_camera_true) {
  recent_.emplace_back(frame, T_world_camera_true);
  if (recent_.size() > 32) recent_.pop_front();
}

void ScanScoring::saved(const std::vector<hal::Stamp>& saved_stamps) {
  for (; saved_seen_ < saved_stamps.size(); ++saved_seen_) {
    const hal::Stamp stamp = saved_stamps[saved_seen_];
    const auto it = std::find_if(recent_.begin(), recent_.end(), [&](const auto& f) { return f.first.stamp == stamp; });
    AIMBOT_CHECK(it != recent_.end(), "a saved scan's frame is among the frames rendered lately");
    record(it->first, it->second);
  }
}

void ScanScoring::restore(const std::vector<Eigen::Isometry3d>& truth, const std::vector<std::uint8_t>& seen) {
  if (!visibility_.restore_seen(seen))
    throw InputError("checkpoint: " + std::to_string(seen.size()) + " surface samples recorded, this world has " +
                     std::to_string(visibility_.seen().size()) + " (another world or scenario?)");
  truth_ = truth;
}

// Each scan's registration residual (the robot's own figure) beside its
// final camera position error (the judge's): a residual that stays low
// while the error grows is a registration that converged to the wrong place.
void ScanScoring::write_residual_plot(const stack::ReconstructionResult& r, const Eigen::Isometry3d& T_world_est,
                                      const std::string& path) const {
  eval::LinePlot plot;
  plot.title = "registration residual and final pose error per scan";
  plot.x_label = "scan (in the order taken)";
  plot.y_label = "[mm]";
  eval::PlotSeries residual{"registration residual (RMSE of inlier pairs)", {}, {}, {40, 90, 200}};
  eval::PlotSeries fell_back{"kept its pose estimate (registration refused)", {}, {}, {230, 120, 0}};
  eval::PlotSeries error{"final camera position error vs truth", {}, {}, {200, 40, 40}};
  for (std::size_t i = 0; i < r.scans.size() && i < truth_.size(); ++i) {
    const double x = static_cast<double>(i);
    residual.x.push_back(x);
    residual.y.push_back(r.scans[i].fell_back ? std::nan("") : 1000.0 * r.scans[i].registration.rmse_m);
    if (r.scans[i].fell_back) {
      // A dot on the axis: each point followed by a gap.
      fell_back.x.insert(fell_back.x.end(), {x, std::nan("")});
      fell_back.y.insert(fell_back.y.end(), {0.0, std::nan("")});
    }
    if (i < r.T_world_camera.size()) {
      error.x.push_back(x);
      error.y.push_back(1000.0 * ((T_world_est * r.T_world_camera[i]).translation() - truth_[i].translation()).norm());
    }
  }
  plot.series = {residual, fell_back, error};
  eval::write_line_plot_png(plot, path);
}

void ScanScoring::finish(const Eigen::Isometry3d& T_world_est, const hal::OccupancyGrid& truth_map,
                         const hal::OccupancyGrid* robot_map, double lidar_height_m, eval::MetricsReport& report,
                         std::vector<std::string>* images) const {
  report.set("recon_scans", static_cast<double>(truth_.size()));
  if (truth_.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<io::ScanFile> files = io::read_scan_folder(scans_dir_);
  // The robot's own estimates, as it saved them.
  std::vector<Eigen::Isometry3d> estimate;
  std::size_t optimized = 0;
  for (const io::ScanFile& f : files) {
    estimate.push_back(f.T_world_camera);
    optimized += f.pose_from_poses_file;
  }
  AIMBOT_CHECK(estimate.size() == truth_.size(), "one true pose per saved scan");
  // Scans whose pose came from the robot's optimized trajectory
  // (io::kScanPosesFile) rather than from the live estimate they were
  // written with.
  report.set("recon_scans_on_optimized_poses", static_cast<double>(optimized) / static_cast<double>(files.size()));
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ReconstructOutput out = reconstruct_scans(std::move(files), run_.options, out_dir_ + "/reconstruction");
  const auto& r = out.result;
  report.set("recon_fallbacks", r.fallbacks);
  report.set("recon_pair_edges", r.pair_edges);
  report.set("recon_loop_edges", r.loop_edges);
  report.set("recon_per_scan_wall_s", (read_s + out.seconds_total) / static_cast<double>(truth_.size()));
  report.set("recon_model_points", static_cast<double>(r.model.size()));
  report.set("recon_colour_diff_before", r.colour.mean_abs_diff_before);
  report.set("recon_colour_diff_after", r.colour.mean_abs_diff_after);
  report.set("recon_colour_diff_ratio", r.colour.mean_abs_diff_before > 0 ? r.colour.mean_abs_diff_after / r.colour.mean_abs_diff_before
                                                                          : std::nan(""));
  set_drift(report, "recon_estimate", chain_drift(estimate, truth_));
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
      const ReconstructOutput c = reconstruct_scans(io::read_scan_folder(scans_dir_), o, out_dir_ + "/" + name);
      set_drift(report, name, chain_drift(c.result.T_world_camera_sequential, truth_));
      report.set(name + "_fallbacks", c.result.fallbacks);
      report.set(name + "_per_scan_wall_s", c.result.seconds_register / static_cast<double>(truth_.size()));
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
  ModelViewInputs views;
  const eval::ModelMetrics m =
      eval::evaluate_model(model_world, visibility_.points(), visibility_.normals(), &visibility_.seen(), 0.5, &views.model_errors_m);
  report.set("recon_truth_seen_points", static_cast<double>(m.truth_points));
  report.set("recon_accuracy_mean_m", m.accuracy_mean_m);
  report.set("recon_accuracy_median_m", m.accuracy_median_m);
  report.set("recon_accuracy_rms_m", m.accuracy_rms_m);
  report.set("recon_completeness_2cm", m.completeness_2cm);
  report.set("recon_fscore_1cm", m.fscore[0]);
  report.set("recon_fscore_2cm", m.fscore[1]);
  report.set("recon_fscore_5cm", m.fscore[2]);
  score_walls(model_world, report, images);
  score_aligned(r.model.points, estimate, report);
  // The original robot's proposed check: the model sliced at the LiDAR's
  // height against the 2D map (the robot's own when it built one).
  const eval::SliceMetrics slice = robot_map ? eval::slice_vs_map(r.model.points, *robot_map, lidar_height_m)
                                             : eval::slice_vs_map(model_world, truth_map, lidar_height_m);
  report.set("recon_slice_mse_m2", slice.mean_sq_m2);
  report.set("recon_slice_points", static_cast<double>(slice.points));
  if (images) {
    views.model_world = std::move(model_world);
    views.model_colours = r.model.colors;
    views.truth_points = visibility_.points();
    for (const sim::SurfacePoint& p : surface_) views.truth_rgb.push_back(p.rgb);
    views.truth_seen = visibility_.seen();
    for (std::string& name : write_model_views(views, out_dir_)) images->push_back(std::move(name));
    write_residual_plot(r, T_world_est, out_dir_ + "/residual_per_scan.png");
    images->push_back("residual_per_scan.png");
  }
}

// Completeness against every wall a camera on this robot could have seen,
// not only those its shots saw: a wall the plan missed counts against it.
// The samples are thinned to at most kMaxSamples (every k-th) to bound the
// rays; what is counted is the same.
void ScanScoring::score_walls(const std::vector<Eigen::Vector3f>& model_world, eval::MetricsReport& report,
                              std::vector<std::string>* images) const {
  if (!scannable_) return;
  constexpr std::size_t kMaxSamples = 200000;
  const std::size_t every = std::max<std::size_t>(1, (surface_.size() + kMaxSamples - 1) / kMaxSamples);
  std::vector<eval::SurfaceSample> samples;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < surface_.size(); i += every) {
    samples.push_back({surface_[i].position_m, surface_[i].normal});
    index.push_back(i);
  }
  const sim::Raycaster& rc = scene_->raycaster();
  const std::vector<std::uint8_t> walls = eval::scannable_walls(
      samples, scannable_->truth_grid, scannable_->start_m, scannable_->robot_radius_m, scannable_->camera,
      [&](const Eigen::Vector3f& p, const std::vector<Eigen::Vector3f>& origins) { return any_visible(rc, p, origins); });
  std::vector<std::uint8_t> mask(surface_.size(), 0);
  std::size_t scannable = 0, wall = 0;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    wall += walls[k] != 0;
    if (walls[k] == 2) mask[index[k]] = 1, ++scannable;
  }
  report.set("recon_wall_points", static_cast<double>(wall));
  report.set("recon_scannable_points", static_cast<double>(scannable));
  if (scannable == 0) {
    report.set("recon_wall_completeness", std::nan(""));  // nothing to judge: no pass
    return;
  }
  std::vector<std::uint8_t> covered;
  const eval::ModelMetrics m = eval::evaluate_model(model_world, visibility_.points(), visibility_.normals(), &mask, 0.5, nullptr, &covered);
  report.set("recon_wall_completeness", m.completeness_2cm);
  // Of that surface, what the shots saw: a low figure is the scan plan's
  // miss, a gap between it and the completeness the fusion's.
  std::size_t seen = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) seen += mask[i] && visibility_.seen()[i];
  report.set("recon_scannable_seen", static_cast<double>(seen) / static_cast<double>(scannable));
  score_rooms(model_world, mask, report, images);
  if (!images) return;
  write_wall_coverage_png({&scannable_->truth_grid, &visibility_.points(), mask, visibility_.seen(), std::move(covered)},
                          out_dir_ + "/wall_coverage.png");
  images->push_back("wall_coverage.png");
}

// The scannable wall surface by room: each sample belongs to the room of
// the free space 25 cm (else 50 cm) in front of it.
void ScanScoring::score_rooms(const std::vector<Eigen::Vector3f>& model_world, const std::vector<std::uint8_t>& scannable,
                              eval::MetricsReport& report, std::vector<std::string>* images) const {
  const eval::RoomLabels rooms = eval::segment_rooms(scannable_->reachable_area);
  report.set("rooms", rooms.rooms());
  if (rooms.rooms() == 0) return;
  std::vector<std::vector<std::uint8_t>> masks(static_cast<std::size_t>(rooms.rooms()), std::vector<std::uint8_t>(scannable.size(), 0));
  std::vector<std::size_t> counted(masks.size(), 0);
  for (std::size_t i = 0; i < scannable.size(); ++i) {
    if (!scannable[i]) continue;
    const Eigen::Vector2d p = visibility_.points()[i].head<2>().cast<double>();
    const Eigen::Vector2d n = visibility_.normals()[i].head<2>().cast<double>().normalized();
    int room = rooms.at(p + 0.25 * n);
    if (room < 0) room = rooms.at(p + 0.5 * n);
    if (room < 0) continue;
    masks[static_cast<std::size_t>(room)][i] = 1;
    ++counted[static_cast<std::size_t>(room)];
  }
  eval::BarChart chart;
  chart.title = "scan completeness per room (of its scannable wall surface, 2 cm)";
  chart.y_label = "completeness";
  chart.y_limit = 0.95;
  chart.y_limit_label = "goal 95 %";
  chart.below_limit_is_bad = true;
  double worst = 1.0;
  char name[64];
  for (std::size_t k = 0; k < masks.size(); ++k) {
    std::snprintf(name, sizeof name, "(%.1f, %.1f)", rooms.centre_m[k].x(), rooms.centre_m[k].y());
    chart.labels.push_back(name);
    const double c = counted[k] == 0 ? std::nan("")
                                     : eval::evaluate_model(model_world, visibility_.points(), visibility_.normals(), &masks[k], 0.5).completeness_2cm;
    chart.values.push_back(c);
    if (std::isfinite(c)) worst = std::min(worst, c);
  }
  report.set("recon_room_completeness_min", worst);
  if (!images) return;
  eval::write_bar_chart_png(chart, out_dir_ + "/coverage_per_room.png");
  images->push_back("coverage_per_room.png");
}

// The model placed by the rigid SE(2) fit of the robot's own scan poses to
// the true ones (as the ATE aligns a trajectory), not by the start pose: the
// error left is the model's own, not a map frame turned against the world.
// Reported beside the start-pose figures, never instead of them.
void ScanScoring::score_aligned(const std::vector<Eigen::Vector3f>& model_map, const std::vector<Eigen::Isometry3d>& estimate,
                                eval::MetricsReport& report) const {
  eval::MatchedTrajectories m;
  for (std::size_t i = 0; i < estimate.size() && i < truth_.size(); ++i) {
    m.reference.push_back({static_cast<double>(i), truth_[i]});
    m.estimate.push_back({static_cast<double>(i), estimate[i]});
  }
  if (m.size() < 3) return;
  const Eigen::Isometry3f A = eval::align_se2(m).cast<float>();
  std::vector<Eigen::Vector3f> model_world;
  model_world.reserve(model_map.size());
  for (const auto& p : model_map) model_world.push_back(A * p);
  const eval::ModelMetrics mm = eval::evaluate_model(model_world, visibility_.points(), visibility_.normals(), &visibility_.seen(), 0.5);
  report.set("recon_accuracy_rms_aligned_m", mm.accuracy_rms_m);
  report.set("recon_completeness_2cm_aligned", mm.completeness_2cm);
}

}  // namespace aimbot::tools
