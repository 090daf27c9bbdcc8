// Kümmerle et al. 2009 relation error (see slam_benchmark.hpp).
#include "aimbot/eval/slam_benchmark.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>
#include <utility>

#include "aimbot/hal/error.hpp"
#include "aimbot/hal/pose2.hpp"
#include "aimbot/io/numeric_fields.hpp"

namespace aimbot::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr std::array<const char*, 8> kColumns = {"t1", "t2", "x", "y", "z", "roll", "pitch", "yaw"};

struct TimedPose2 {
  double stamp;
  hal::Pose2 pose;
};

// Nearest pose within max_dt_s of t in poses sorted by stamp.
std::optional<hal::Pose2> find_pose(const std::vector<TimedPose2>& poses, double t, double max_dt_s) {
  const auto hi =
      std::lower_bound(poses.begin(), poses.end(), t, [](const TimedPose2& p, double v) { return p.stamp < v; });
  const TimedPose2* best = nullptr;
  if (hi != poses.end()) best = &*hi;
  if (hi != poses.begin() && (best == nullptr || t - (hi - 1)->stamp < best->stamp - t)) best = &*(hi - 1);
  if (best == nullptr || !(std::abs(best->stamp - t) <= max_dt_s)) return std::nullopt;
  return best->pose;
}

// Population mean and standard deviation; NaN for an empty set.
std::pair<double, double> mean_std(const std::vector<double>& v) {
  if (v.empty()) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double sq = 0.0;
  for (double x : v) sq += (x - mean) * (x - mean);
  return {mean, std::sqrt(sq / static_cast<double>(v.size()))};
}

nlohmann::ordered_json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::vector<SlamRelation> read_slam_relations(const std::string& path) {
  std::vector<SlamRelation> relations;
  io::for_each_data_line(path, [&](const std::string& line, const std::string& where) {
    const std::array<double, 8> v =
        io::parse_numeric_fields(line, kColumns, path, where, "expected 8 fields (t1 t2 x y z roll pitch yaw)", false);
    relations.push_back(SlamRelation{v[0], v[1], hal::Pose2{v[2], v[3], v[7]}});
  });
  return relations;
}

SlamBenchmarkResult slam_benchmark(const std::vector<hal::StampedPose>& estimate,
                                   const std::vector<SlamRelation>& relations, double max_dt_s) {
  AIMBOT_CHECK(max_dt_s >= 0.0, "max_dt_s must be >= 0");
  std::vector<TimedPose2> poses;
  poses.reserve(estimate.size());
  for (const hal::StampedPose& p : estimate) {
    const Eigen::Matrix3d R = p.T.rotation();
    poses.push_back({p.stamp, hal::Pose2{p.T.translation().x(), p.T.translation().y(), std::atan2(R(1, 0), R(0, 0))}});
  }
  std::stable_sort(poses.begin(), poses.end(),
                   [](const TimedPose2& a, const TimedPose2& b) { return a.stamp < b.stamp; });

  std::vector<double> trans_m, rot_deg, trans_sq_m2, rot_sq_deg2;
  for (const SlamRelation& r : relations) {
    const std::optional<hal::Pose2> p1 = find_pose(poses, r.t1_s, max_dt_s);
    const std::optional<hal::Pose2> p2 = find_pose(poses, r.t2_s, max_dt_s);
    if (!p1 || !p2) continue;
    const hal::Pose2 rel_est = hal::between(*p1, *p2);
    const hal::Pose2 e = hal::between(r.delta, rel_est);  // rel_ref^-1 * rel_est
    const double t = std::hypot(e.x_m, e.y_m);
    const double a = std::abs(e.yaw_rad) * kRadToDeg;
    trans_m.push_back(t);
    rot_deg.push_back(a);
    trans_sq_m2.push_back(t * t);
    rot_sq_deg2.push_back(a * a);
  }
  SlamBenchmarkResult out;
  out.relations = relations.size();
  out.matched = trans_m.size();
  out.unmatched = out.relations - out.matched;
  std::tie(out.trans_mean_m, out.trans_std_m) = mean_std(trans_m);
  std::tie(out.rot_mean_deg, out.rot_std_deg) = mean_std(rot_deg);
  std::tie(out.trans_sq_mean_m2, out.trans_sq_std_m2) = mean_std(trans_sq_m2);
  std::tie(out.rot_sq_mean_deg2, out.rot_sq_std_deg2) = mean_std(rot_sq_deg2);
  out.trans_max_m = trans_m.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::max_element(trans_m.begin(), trans_m.end());
  out.trans_over_1m = static_cast<std::size_t>(std::count_if(trans_m.begin(), trans_m.end(), [](double t) { return t > 1.0; }));
  return out;
}

std::string slam_benchmark_json(const SlamBenchmarkResult& r) {
  nlohmann::ordered_json j;
  j["relations"] = r.relations;
  j["matched"] = r.matched;
  j["unmatched"] = r.unmatched;
  j["trans_mean_m"] = number_or_null(r.trans_mean_m);
  j["trans_std_m"] = number_or_null(r.trans_std_m);
  j["rot_mean_deg"] = number_or_null(r.rot_mean_deg);
  j["rot_std_deg"] = number_or_null(r.rot_std_deg);
  j["trans_sq_mean_m2"] = number_or_null(r.trans_sq_mean_m2);
  j["trans_sq_std_m2"] = number_or_null(r.trans_sq_std_m2);
  j["rot_sq_mean_deg2"] = number_or_null(r.rot_sq_mean_deg2);
  j["rot_sq_std_deg2"] = number_or_null(r.rot_sq_std_deg2);
  j["trans_max_m"] = number_or_null(r.trans_max_m);
  j["trans_over_1m"] = r.trans_over_1m;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace aimbot::eval
