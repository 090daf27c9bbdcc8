#include "aimbot/stack/correlative_matcher.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "aimbot/stack/branch_and_bound.hpp"
#include "aimbot/stack/pose_graph.hpp"
#include "cell_floor.hpp"

namespace aimbot::stack {

namespace {

struct Candidate {
  double score = -1.0;  // penalised mean likelihood
  double raw = 0.0;     // mean likelihood
  hal::Pose2 pose;
};

double angular_step(const std::vector<Eigen::Vector2d>& points, double resolution_m) {
  double max_range = 1.0;
  for (const auto& p : points) max_range = std::max(max_range, p.norm());
  // The rotation that moves the farthest point by about one cell (Olson 2009).
  return std::acos(std::max(-1.0, 1.0 - resolution_m * resolution_m / (2.0 * max_range * max_range)));
}

using slam_detail::cell_floor;

// Exhaustive search: for each rotation, integer cell offsets in a square.
// Keeps the `keep` best candidates.
std::vector<Candidate> search(const SubmapField& f, const std::vector<Eigen::Vector2d>& points,
                              const hal::Pose2& centre, double linear_m, double angular_rad, double step_rad,
                              double w_t, double w_r, const hal::Pose2& prior, std::size_t keep) {
  const double res = f.resolution_m();
  const int n = std::max(0, static_cast<int>(std::ceil(linear_m / res)));
  const int side = 2 * n + 1;
  const int steps = std::max(0, static_cast<int>(std::ceil(angular_rad / step_rad)));
  std::vector<Candidate> best;
  std::vector<float> scores(static_cast<std::size_t>(side) * side);
  std::vector<Eigen::Vector3i> cells;  // x, y, points in the cell
  cells.reserve(points.size());
  const double inv_n = 1.0 / static_cast<double>(points.size());
  const double inv_res = 1.0 / res;
  for (int a = -steps; a <= steps; ++a) {
    const double th = centre.yaw_rad + a * step_rad;
    const double c = std::cos(th), s = std::sin(th);
    cells.clear();
    for (const Eigen::Vector2d& p : points) {
      const double x = c * p.x() - s * p.y() + centre.x_m;
      const double y = s * p.x() + c * p.y() + centre.y_m;
      const int cx = cell_floor(x * inv_res), cy = cell_floor(y * inv_res);
      // Points come in bearing order, so points sharing a cell (several per
      // cell on a coarse field) are neighbours: one window sum per cell,
      // weighted, gives the same score for a fraction of the work.
      if (!cells.empty() && cells.back().x() == cx && cells.back().y() == cy) ++cells.back().z();
      else cells.emplace_back(cx, cy, 1);
    }
    std::fill(scores.begin(), scores.end(), 0.0f);
    for (const Eigen::Vector3i& cell : cells)
      for (int ky = -n; ky <= n; ++ky)
        f.accumulate_row(cell.x() - n, cell.y() + ky, side, &scores[static_cast<std::size_t>(ky + n) * side],
                         static_cast<float>(cell.z()));
    // Per rotation, not per cell: the angle terms (wrap_angle is a libm
    // remainder) and, with no preference for the prediction, the penalty.
    const double yaw = wrap_angle(th);
    const double dth = wrap_angle(yaw - prior.yaw_rad);
    const bool penalised = w_t != 0.0 || w_r != 0.0;
    for (int ky = -n; ky <= n; ++ky)
      for (int kx = -n; kx <= n; ++kx) {
        Candidate cand;
        cand.raw = scores[static_cast<std::size_t>(ky + n) * side + (kx + n)] * inv_n;
        if (best.size() >= keep && cand.raw <= best.back().score) continue;  // the penalty only lowers it
        cand.pose = {centre.x_m + kx * res, centre.y_m + ky * res, yaw};
        const double dx = cand.pose.x_m - prior.x_m, dy = cand.pose.y_m - prior.y_m;
        cand.score = penalised ? cand.raw * std::exp(-(w_t * (dx * dx + dy * dy) + w_r * dth * dth)) : cand.raw;
        if (best.size() < keep || cand.score > best.back().score) {
          best.push_back(cand);
          std::sort(best.begin(), best.end(), [](const Candidate& l, const Candidate& r) { return l.score > r.score; });
          if (best.size() > keep) best.pop_back();
        }
      }
  }
  return best;
}

// Gauss-Newton on the chamfer distance, each point with sigma kPointSigmaM,
// plus a prior at `prior` with information `prior_info` (x, y, yaw): in a
// featureless corridor the points say nothing along it and the prior (the
// odometry prediction) keeps the pose there instead of letting it slide.
constexpr double kPointSigmaM = 0.05;
constexpr double kDegenerateRatio = 0.05;
constexpr double kDegeneratePriorInfo = 1e6;  // 1/m^2: 1 mm

MatchResult refine(const SubmapField& f, const std::vector<Eigen::Vector2d>& points, const hal::Pose2& start,
                   const hal::Pose2& prior, const Eigen::Vector3d& prior_info, int iterations) {
  hal::Pose2 x = start;
  Eigen::Matrix3d H_points = Eigen::Matrix3d::Zero();
  const double w = 1.0 / (kPointSigmaM * kPointSigmaM);
  int inliers = 0;
  for (int it = 0; it <= iterations; ++it) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const double c = std::cos(x.yaw_rad), s = std::sin(x.yaw_rad);
    inliers = 0;
    for (const auto& p : points) {
      const Eigen::Vector2d q(c * p.x() - s * p.y() + x.x_m, s * p.x() + c * p.y() + x.y_m);
      const SubmapField::Surfel* sf = f.nearest_surfel(q);
      if (!sf || !sf->usable) continue;  // no surface nearby: no information
      const Eigen::Vector2d e = q - sf->point.cast<double>();
      if (e.norm() >= f.max_distance_m()) continue;
      const Eigen::Vector2d dq_dth(-s * p.x() - c * p.y(), c * p.x() - s * p.y());
      if (sf->normal.squaredNorm() > 0.5f) {
        // Point to line (the surface through the surfel).
        const Eigen::Vector2d n = sf->normal.cast<double>();
        const Eigen::Vector3d J(n.x(), n.y(), n.dot(dq_dth));
        H += w * J * J.transpose();
        g += w * J * n.dot(e);
      } else {
        // Corners and clutter: point to point.
        Eigen::Matrix<double, 2, 3> J;
        J << 1, 0, dq_dth.x(), 0, 1, dq_dth.y();
        H += w * J.transpose() * J;
        g += w * J.transpose() * e;
      }
      ++inliers;
    }
    H_points = H;
    if (it == iterations) break;
    const Eigen::Vector3d r(x.x_m - prior.x_m, x.y_m - prior.y_m, wrap_angle(x.yaw_rad - prior.yaw_rad));
    Eigen::Matrix3d P = prior_info.asDiagonal();
    // Degeneracy (Zhang, Kaess & Singh, ICRA 2016): a translation direction
    // the points barely observe (a corridor's axis) is held at the prior.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(H_points.topLeftCorner<2, 2>());
    const double lmax = std::max(eig.eigenvalues().maxCoeff(), 1e-12);
    for (int k = 0; k < 2; ++k)
      if (eig.eigenvalues()[k] < kDegenerateRatio * lmax) {
        const Eigen::Vector2d v = eig.eigenvectors().col(k);
        P.topLeftCorner<2, 2>() += kDegeneratePriorInfo * v * v.transpose();
      }
    H += P;
    g += P * r;
    const Eigen::Vector3d dx = (H + 1e-9 * Eigen::Matrix3d::Identity()).ldlt().solve(-g);
    if (!dx.allFinite()) break;
    x.x_m += dx.x();
    x.y_m += dx.y();
    x.yaw_rad = wrap_angle(x.yaw_rad + dx.z());
    if (dx.head<2>().norm() < 1e-5 && std::abs(dx.z()) < 1e-5) iterations = it + 1;  // one more pass for H
  }
  MatchResult m;
  m.ok = inliers >= 3;
  m.pose = x;
  // Neighbouring beams see the same surface, so points are not independent:
  // the information of the points is divided by 10 for the pose graph.
  m.information = H_points / 10.0;
  return m;
}

double mean_likelihood(const SubmapField& f, const std::vector<Eigen::Vector2d>& points, const hal::Pose2& x) {
  const double c = std::cos(x.yaw_rad), s = std::sin(x.yaw_rad);
  double sum = 0.0;
  for (const auto& p : points) {
    const double qx = c * p.x() - s * p.y() + x.x_m, qy = s * p.x() + c * p.y() + x.y_m;
    sum += f.at(static_cast<int>(std::floor(qx / f.resolution_m())), static_cast<int>(std::floor(qy / f.resolution_m())));
  }
  return points.empty() ? 0.0 : sum / static_cast<double>(points.size());
}

}  // namespace

MatchResult match_scan(const SubmapField& field, const std::vector<Eigen::Vector2d>& points,
                       const hal::Pose2& prediction, const MatchOptions& o) {
  MatchResult none;
  none.pose = prediction;
  if (static_cast<int>(points.size()) < o.min_points || field.width() == 0) return none;
  const double step = o.window.angular_step_rad > 0 ? o.window.angular_step_rad : angular_step(points, field.resolution_m());
  const auto best = search(field, points, prediction, o.window.linear_m, o.window.angular_rad, step,
                           o.translation_weight, o.rotation_weight, prediction, 1);
  if (best.empty()) return none;
  MatchResult m = refine(field, points, best.front().pose, prediction,
                         Eigen::Vector3d(o.prior_translation_info, o.prior_translation_info, o.prior_rotation_info),
                         o.refine_iterations);
  m.score = mean_likelihood(field, points, m.pose);
  return m;
}

MatchResult match_scan_wide(const SubmapField& fine, const SubmapField& coarse,
                            const std::vector<Eigen::Vector2d>& points, const hal::Pose2& prediction,
                            const SearchWindow& window, int candidates, double w_t, double w_r,
                            const Eigen::Vector3d& prior_info) {
  MatchResult none;
  none.pose = prediction;
  if (points.size() < 10 || fine.width() == 0) return none;
  const double fine_step = angular_step(points, fine.resolution_m());
  const double coarse_step = angular_step(points, coarse.resolution_m());
  const auto coarse_best = search(coarse, points, prediction, window.linear_m, window.angular_rad, coarse_step,
                                  w_t, w_r, prediction, static_cast<std::size_t>(std::max(1, candidates)));
  Candidate best;
  for (const Candidate& c : coarse_best) {
    // The coarse cell and half a coarse angle step around each candidate.
    const auto b = search(fine, points, c.pose, 0.5 * coarse.resolution_m(), 0.5 * coarse_step, fine_step, w_t, w_r,
                          prediction, 1);
    if (!b.empty() && b.front().score > best.score) best = b.front();
  }
  if (best.score < 0) return none;
  MatchResult m = refine(fine, points, best.pose, prediction, prior_info, 10);
  m.score = mean_likelihood(fine, points, m.pose);
  return m;
}

MatchResult match_scan_global(const SubmapField& fine, const PrecomputedField& precomputed,
                              const std::vector<Eigen::Vector2d>& points, const hal::Pose2& prediction,
                              const SearchWindow& window, double min_score) {
  MatchResult none;
  none.pose = prediction;
  if (points.size() < 10 || fine.width() == 0) return none;
  SearchWindow w = window;
  if (!(w.angular_step_rad > 0)) w.angular_step_rad = angular_step(points, fine.resolution_m());
  const BranchAndBoundResult b = branch_and_bound(precomputed, points, prediction, w, min_score);
  if (!b.found) return none;
  MatchResult m = refine(fine, points, b.pose, b.pose, Eigen::Vector3d::Zero(), 10);
  m.score = mean_likelihood(fine, points, m.pose);
  return m;
}

}  // namespace aimbot::stack
