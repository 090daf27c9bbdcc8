#include "reconstruct_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "aimbot/hal/error.hpp"
#include "aimbot/io/atomic_file.hpp"
#include "aimbot/io/cloud_io.hpp"
#include "aimbot/io/tum.hpp"
#include "aimbot/stack/reconstruction_yaml.hpp"

namespace aimbot::tools {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<hal::StampedPose> stamped(const std::vector<double>& stamps, const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<hal::StampedPose> out;
  for (std::size_t i = 0; i < poses.size(); ++i) out.push_back({stamps[i], poses[i]});
  return out;
}

nlohmann::json report_json(const ReconstructOutput& out) {
  const auto& r = out.result;
  nlohmann::json j;
  j["scans"] = r.scans.size();
  j["fallbacks"] = r.fallbacks;
  j["model_points"] = r.model.size();
  j["pair_candidates"] = r.pair_candidates;
  j["pair_edges"] = r.pair_edges;
  j["loop_edges"] = r.loop_edges;
  j["refinement"] = {{"converged", r.refinement.converged}, {"iterations", r.refinement.iterations},
                     {"initial_chi2", r.refinement.initial_chi2}, {"final_chi2", r.refinement.final_chi2}};
  j["colour"] = {{"scan_pairs_used", r.colour.scan_pairs_used}, {"matched_points", r.colour.matched_points},
                 {"mean_abs_diff_before", r.colour.mean_abs_diff_before}, {"mean_abs_diff_after", r.colour.mean_abs_diff_after}};
  j["seconds"] = {{"read", out.seconds_read}, {"filter", r.seconds_filter}, {"register", r.seconds_register},
                  {"refine", r.seconds_refine}, {"merge", r.seconds_merge}, {"total", out.seconds_total}};
  nlohmann::json scans = nlohmann::json::array();
  for (std::size_t i = 0; i < r.scans.size(); ++i) {
    const auto& s = r.scans[i];
    const auto& g = s.registration;
    scans.push_back({{"name", s.name}, {"raw_points", s.raw_points}, {"filtered_points", s.filtered_points},
                     {"converged", g.converged}, {"iterations", g.iterations}, {"inlier_ratio", g.inlier_ratio},
                     {"rmse_m", g.rmse_m}, {"seconds", g.seconds}, {"fell_back", s.fell_back}, {"note", s.note},
                     {"colour_gains", i < r.colour.gains.size() ? std::vector<double>{r.colour.gains[i].x(), r.colour.gains[i].y(), r.colour.gains[i].z()}
                                                                : std::vector<double>{1, 1, 1}}});
  }
  j["per_scan"] = scans;
  return j;
}

}  // namespace

ReconstructOutput reconstruct_scans(std::vector<io::ScanFile> files, const stack::ReconstructionOptions& options,
                                    const std::string& out_dir) {
  const auto t0 = Clock::now();
  std::vector<stack::Scan> scans;
  ReconstructOutput out;
  for (auto& f : files) {
    stack::Scan s;
    s.name = std::filesystem::path(f.path).filename().string();
    s.stamp_s = f.stamp_unix_s;
    s.cloud = std::move(f.cloud);
    s.T_world_camera_estimate = f.T_world_camera;
    s.has_pose = f.has_pose;
    out.stamps_s.push_back(s.stamp_s);
    scans.push_back(std::move(s));
  }
  out.result = stack::reconstruct(scans, options);
  out.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
  io::make_output_dir(out_dir);
  io::write_ply(out_dir + "/model.ply", out.result.model);
  io::write_tum(out_dir + "/poses.tum", stamped(out.stamps_s, out.result.T_world_camera));
  io::write_tum(out_dir + "/poses_sequential.tum", stamped(out.stamps_s, out.result.T_world_camera_sequential));
  io::write_file_atomic(out_dir + "/reconstruction.json", report_json(out).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  return out;
}

int reconstruct_command(const ReconstructCommandOptions& c) {
  io::make_output_dir(c.out_dir);
  stack::ReconstructionOptions options;
  if (!c.config_path.empty()) {
    const io::CheckedYaml y = io::CheckedYaml::load_file(c.config_path);
    stack::read_reconstruction_options(y, options);
    y.reject_unknown_keys();
  }
  if (!c.method.empty()) options.registration.method = stack::parse_registration_method(c.method, "command line: --method");
  if (!c.target.empty()) {
    if (c.target != "model" && c.target != "previous") throw InputError("command line: --target must be 'model' or 'previous'");
    options.target = c.target == "model" ? stack::RegistrationTarget::kModel : stack::RegistrationTarget::kPrevious;
  }
  if (c.no_refine) options.refine = false;
  if (c.no_colour) options.colour_correction = false;
  const auto t0 = Clock::now();
  std::vector<io::ScanFile> files = io::read_scan_folder(c.scans_dir);
  std::size_t dropped = 0, without_pose = 0;
  for (const auto& f : files) {
    dropped += f.dropped_non_finite;
    without_pose += !f.has_pose;
  }
  const double read_s = std::chrono::duration<double>(Clock::now() - t0).count();
  ReconstructOutput out = reconstruct_scans(std::move(files), options, c.out_dir);
  out.seconds_read = read_s;
  const auto& r = out.result;
  std::printf("reconstruct: %zu scans (%zu without a pose estimate, %zu non-finite points dropped), method %s\n",
              r.scans.size(), without_pose, dropped, stack::to_string(options.registration.method));
  std::printf("  fallbacks %d, pair edges %d (loops %d), refinement %s in %d iterations\n", r.fallbacks, r.pair_edges,
              r.loop_edges, r.refinement.converged ? "converged" : "not converged", r.refinement.iterations);
  std::printf("  colour difference at overlaps %.2f -> %.2f (0..255, %d scan pairs)\n", r.colour.mean_abs_diff_before,
              r.colour.mean_abs_diff_after, r.colour.scan_pairs_used);
  for (const auto& s : r.scans)
    if (s.fell_back || !s.note.empty()) std::printf("  %s: %s\n", s.name.c_str(), s.note.c_str());
  std::printf("  model %zu points; %.2f s (%.3f s per scan: read %.2f, filter %.2f, register %.2f, refine %.2f, merge %.2f)\n",
              r.model.size(), out.seconds_total + read_s, (out.seconds_total + read_s) / std::max<std::size_t>(1, r.scans.size()),
              read_s, r.seconds_filter, r.seconds_register, r.seconds_refine, r.seconds_merge);
  std::printf("  wrote %s/model.ply, poses.tum, poses_sequential.tum, reconstruction.json\n", c.out_dir.c_str());
  // The JSON written by reconstruct_scans lacks the read time: rewrite it.
  io::write_file_atomic(c.out_dir + "/reconstruction.json", report_json(out).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  return 0;
}

}  // namespace aimbot::tools
