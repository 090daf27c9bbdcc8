// Trajectory error metrics (see trajectory_metrics.hpp).
#include "aimbot/eval/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "aimbot/hal/error.hpp"

namespace aimbot::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct Stats {
  double rmse = kNaN, mean = kNaN, median = kNaN, max = kNaN;
};

// Median like numpy: mean of the two middle values for an even count.
Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  double sum = 0.0, sq = 0.0;
  for (double e : v) {
    sum += e;
    sq += e * e;
  }
  const double n = static_cast<double>(v.size());
  s.rmse = std::sqrt(sq / n);
  s.mean = sum / n;
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  s.median = v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
  s.max = v.back();
  return s;
}

std::vector<std::size_t> order_by_stamp(const std::vector<hal::StampedPose>& poses) {
  std::vector<std::size_t> idx(poses.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return poses[a].stamp < poses[b].stamp; });
  return idx;
}

AteResult ate_with(const MatchedTrajectories& m, const Eigen::Isometry3d& T, bool planar) {
  std::vector<double> err;
  err.reserve(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    Eigen::Vector3d d = m.reference[i].T.translation() - T * m.estimate[i].T.translation();
    if (planar) d.z() = 0.0;
    err.push_back(d.norm());
  }
  const Stats s = stats(std::move(err));
  AteResult r;
  r.rmse_m = s.rmse;
  r.mean_m = s.mean;
  r.median_m = s.median;
  r.max_m = s.max;
  r.matched = static_cast<int>(m.size());
  r.T_ref_est = T;
  return r;
}

// Shared by both RPE flavours: pairs (i, j) are chosen by the caller.
RpeResult rpe_over(const MatchedTrajectories& m, const std::vector<std::pair<std::size_t, std::size_t>>& ij) {
  std::vector<double> trans;
  double rot_sq = 0.0;
  for (auto [i, j] : ij) {
    const Eigen::Isometry3d dq = m.reference[i].T.inverse() * m.reference[j].T;
    const Eigen::Isometry3d dp = m.estimate[i].T.inverse() * m.estimate[j].T;
    const Eigen::Isometry3d e = dq.inverse() * dp;
    trans.push_back(e.translation().norm());
    const double a = Eigen::AngleAxisd(e.rotation()).angle() * kRadToDeg;
    rot_sq += a * a;
  }
  const Stats s = stats(std::move(trans));
  RpeResult r;
  r.trans_rmse_m = s.rmse;
  r.trans_mean_m = s.mean;
  r.trans_median_m = s.median;
  r.trans_max_m = s.max;
  r.rot_rmse_deg = ij.empty() ? kNaN : std::sqrt(rot_sq / static_cast<double>(ij.size()));
  r.pairs = static_cast<int>(ij.size());
  return r;
}

}  // namespace

double path_length_m(const std::vector<hal::StampedPose>& poses) {
  double len = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    len += (poses[i].T.translation() - poses[i - 1].T.translation()).norm();
  return len;
}

MatchedTrajectories associate(const std::vector<hal::StampedPose>& reference,
                              const std::vector<hal::StampedPose>& estimate, double max_dt_s, double est_offset_s) {
  AIMBOT_CHECK(max_dt_s >= 0.0, "max_dt_s must be >= 0");
  const std::vector<std::size_t> ref_order = order_by_stamp(reference);
  const std::vector<std::size_t> est_order = order_by_stamp(estimate);

  // Candidates within the window, found by a sweep over both sorted lists so
  // the cost is O(n log n + candidates) rather than associate.py's O(n*m).
  struct Candidate {
    double dt;
    std::size_t est_rank, ref;
  };
  std::vector<Candidate> cand;
  std::size_t lo = 0;
  for (std::size_t k = 0; k < est_order.size(); ++k) {
    const double t = estimate[est_order[k]].stamp + est_offset_s;
    while (lo < ref_order.size() && reference[ref_order[lo]].stamp < t - max_dt_s) ++lo;
    for (std::size_t r = lo; r < ref_order.size() && reference[ref_order[r]].stamp <= t + max_dt_s; ++r)
      cand.push_back({std::abs(reference[ref_order[r]].stamp - t), k, ref_order[r]});
  }
  // Tie-break on indices so the result does not depend on sort stability.
  std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.dt, a.est_rank, a.ref) < std::tie(b.dt, b.est_rank, b.ref);
  });

  std::vector<bool> est_used(estimate.size(), false), ref_used(reference.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (est_rank, ref index)
  for (const Candidate& c : cand) {
    if (est_used[c.est_rank] || ref_used[c.ref]) continue;
    est_used[c.est_rank] = true;
    ref_used[c.ref] = true;
    pairs.emplace_back(c.est_rank, c.ref);
  }
  std::sort(pairs.begin(), pairs.end());

  MatchedTrajectories m;
  m.reference.reserve(pairs.size());
  m.estimate.reserve(pairs.size());
  for (auto [rank, ref] : pairs) {
    m.reference.push_back(reference[ref]);
    m.estimate.push_back(estimate[est_order[rank]]);
  }
  return m;
}

Eigen::Isometry3d align_se3(const MatchedTrajectories& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const std::size_t n = m.size();
  if (n == 0) return T;
  Eigen::Vector3d mu_est = Eigen::Vector3d::Zero(), mu_ref = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mu_est += m.estimate[i].T.translation();
    mu_ref += m.reference[i].T.translation();
  }
  mu_est /= static_cast<double>(n);
  mu_ref /= static_cast<double>(n);
  if (n < 3) {  // rotation is not determined; match centroids only
    T.translation() = mu_ref - mu_est;
    return T;
  }
  // Umeyama (1991) without scale. Written out rather than Eigen::umeyama,
  // whose inlined packet code trips GCC 12's -Wmaybe-uninitialized at -O3.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  // sum (ref - mu_ref)(est - mu_est)^T
  for (std::size_t i = 0; i < n; ++i)
    cov += (m.reference[i].T.translation() - mu_ref) * (m.estimate[i].T.translation() - mu_est).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;  // no reflections
  T.linear() = svd.matrixU() * S * svd.matrixV().transpose();
  T.translation() = mu_ref - T.linear() * mu_est;
  return T;
}

Eigen::Isometry3d align_se2(const MatchedTrajectories& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const std::size_t n = m.size();
  if (n == 0) return T;
  Eigen::Vector2d ps = Eigen::Vector2d::Zero(), qs = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    ps += m.estimate[i].T.translation().head<2>();
    qs += m.reference[i].T.translation().head<2>();
  }
  const Eigen::Vector2d pc = ps / static_cast<double>(n), qc = qs / static_cast<double>(n);
  // 2D Kabsch in closed form: the best angle is the argument of
  // sum(conj(p) * q) with p, q as complex numbers about their centroids.
  double s = 0.0, c = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p = m.estimate[i].T.translation().head<2>() - pc;
    const Eigen::Vector2d q = m.reference[i].T.translation().head<2>() - qc;
    s += p.x() * q.y() - p.y() * q.x();
    c += p.x() * q.x() + p.y() * q.y();
  }
  const double yaw = (s == 0.0 && c == 0.0) ? 0.0 : std::atan2(s, c);
  const Eigen::Rotation2Dd R(yaw);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation().head<2>() = qc - R * pc;
  return T;
}

std::vector<hal::StampedPose> transform(const Eigen::Isometry3d& T, const std::vector<hal::StampedPose>& poses) {
  std::vector<hal::StampedPose> out = poses;
  for (hal::StampedPose& p : out) p.T = T * p.T;
  return out;
}

AteResult ate_se3(const MatchedTrajectories& m) { return ate_with(m, align_se3(m), /*planar=*/false); }
AteResult ate_se2(const MatchedTrajectories& m) { return ate_with(m, align_se2(m), /*planar=*/true); }

RpeResult rpe_frames(const MatchedTrajectories& m, int delta_frames) {
  AIMBOT_CHECK(delta_frames >= 1, "delta_frames must be >= 1");
  std::vector<std::pair<std::size_t, std::size_t>> ij;
  const auto d = static_cast<std::size_t>(delta_frames);
  for (std::size_t i = 0; i + d < m.size(); ++i) ij.emplace_back(i, i + d);
  return rpe_over(m, ij);
}

RpeResult rpe_seconds(const MatchedTrajectories& m, double delta_s) {
  AIMBOT_CHECK(delta_s > 0.0, "delta_s must be > 0");
  std::vector<std::pair<std::size_t, std::size_t>> ij;
  std::size_t j = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    // Pairs are ordered by estimate stamp, so j only moves forward.
    j = std::max(j, i + 1);
    while (j < m.size() && m.estimate[j].stamp < m.estimate[i].stamp + delta_s) ++j;
    if (j >= m.size()) break;
    ij.emplace_back(i, j);
  }
  return rpe_over(m, ij);
}

DriftResult drift_percent(const MatchedTrajectories& m) {
  DriftResult d{kNaN, 0.0, kNaN};
  if (m.size() == 0) return d;
  const Eigen::Isometry3d ref_rel = m.reference.front().T.inverse() * m.reference.back().T;
  const Eigen::Isometry3d est_rel = m.estimate.front().T.inverse() * m.estimate.back().T;
  d.final_error_m = (ref_rel.translation() - est_rel.translation()).norm();
  d.ref_path_length_m = path_length_m(m.reference);
  if (d.ref_path_length_m >= 1e-3) d.percent = 100.0 * d.final_error_m / d.ref_path_length_m;
  return d;
}

PositionErrors position_errors(const MatchedTrajectories& m) {
  PositionErrors e;
  if (m.reference.empty()) {
    e.rmse_m = e.max_m = e.final_m = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < m.reference.size(); ++i) {
    const double d = (m.estimate[i].T.translation() - m.reference[i].T.translation()).head<2>().norm();
    sum += d * d;
    e.max_m = std::max(e.max_m, d);
    e.final_m = d;
  }
  e.rmse_m = std::sqrt(sum / static_cast<double>(m.reference.size()));
  return e;
}

}  // namespace aimbot::eval
