#include "aimbot/stack/correlative_matcher.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "aimbot/stack/pose_graph.hpp"

namespace aimbot::stack {

SubmapField::SubmapField(const ProbabilityGrid& grid, double sigma_m, float occupied_log_odds)
    : resolution_m_(grid.resolution_m()), max_distance_m_(3.0 * sigma_m) {
  const int r = static_cast<int>(std::ceil(max_distance_m_ / resolution_m_));
  x0_ = grid.min_cell().x() - r;
  y0_ = grid.min_cell().y() - r;
  width_ = grid.size().x() + 2 * r;
  height_ = grid.size().y() + 2 * r;
  if (grid.empty()) width_ = height_ = 0;
  distance_.assign(static_cast<std::size_t>(width_) * height_, static_cast<float>(max_distance_m_));
  nearest_.assign(distance_.size(), -1);
  // Surface elements: the mean hit of every occupied cell.
  std::vector<Eigen::Vector2i> surfel_cell;
  for (int iy = grid.min_cell().y(); iy < grid.min_cell().y() + grid.size().y(); ++iy)
    for (int ix = grid.min_cell().x(); ix < grid.min_cell().x() + grid.size().x(); ++ix) {
      if (grid.log_odds(ix, iy) <= occupied_log_odds) continue;
      Eigen::Vector2d m;
      if (!grid.mean_hit(ix, iy, &m)) m = Eigen::Vector2d((ix + 0.5) * resolution_m_, (iy + 0.5) * resolution_m_);
      surfels_.push_back({m.cast<float>(), Eigen::Vector2f::Zero()});
      surfel_cell.emplace_back(ix, iy);
    }
  // Index of surfels by cell for the normal fit.
  std::vector<std::int32_t> by_cell(distance_.size(), -1);
  for (std::size_t k = 0; k < surfels_.size(); ++k)
    by_cell[static_cast<std::size_t>(surfel_cell[k].y() - y0_) * width_ + (surfel_cell[k].x() - x0_)] = static_cast<std::int32_t>(k);
  for (std::size_t k = 0; k < surfels_.size(); ++k) {
    // Normal from the surfels within two cells (PCA); none at corners and clutter.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    int n = 0;
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int x = surfel_cell[k].x() + dx - x0_, y = surfel_cell[k].y() + dy - y0_;
        if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
        const std::int32_t j = by_cell[static_cast<std::size_t>(y) * width_ + x];
        if (j < 0) continue;
        const Eigen::Vector2d q = surfels_[static_cast<std::size_t>(j)].point.cast<double>();
        mean += q;
        cov += q * q.transpose();
        ++n;
      }
    // Too few neighbours (the ragged end of what a scan reached, a lone
    // reading): no surface to match against, or it would fake a feature.
    if (n < 3) {
      surfels_[k].usable = false;
      continue;
    }
    mean /= n;
    cov = cov / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    if (eig.eigenvalues()(0) > 0.1 * eig.eigenvalues()(1)) continue;  // not a line: a corner (point to point)
    surfels_[k].normal = eig.eigenvectors().col(0).cast<float>();
  }
  // Distances from every cell centre to the nearest surfel within the radius.
  for (std::size_t k = 0; k < surfels_.size(); ++k) {
    const Eigen::Vector2i c = surfel_cell[k];
    const Eigen::Vector2f m = surfels_[k].point;
    for (int dy = -r; dy <= r; ++dy) {
      const int y = c.y() + dy - y0_;
      for (int dx = -r; dx <= r; ++dx) {
        const int x = c.x() + dx - x0_;
        const std::size_t f = static_cast<std::size_t>(y) * width_ + x;
        const Eigen::Vector2f centre(static_cast<float>((c.x() + dx + 0.5) * resolution_m_),
                                     static_cast<float>((c.y() + dy + 0.5) * resolution_m_));
        const float d = (centre - m).norm();
        if (d < distance_[f]) {
          distance_[f] = d;
          nearest_[f] = static_cast<std::int32_t>(k);
        }
      }
    }
  }
  cells_.resize(distance_.size());
  const double inv = 1.0 / (2.0 * sigma_m * sigma_m);
  for (std::size_t i = 0; i < cells_.size(); ++i)
    cells_[i] = distance_[i] >= max_distance_m_ ? 0.0f : static_cast<float>(std::exp(-distance_[i] * distance_[i] * inv));
}

SubmapField SubmapField::max_pooled(int factor) const {
  SubmapField c;
  c.resolution_m_ = resolution_m_ * factor;
  c.max_distance_m_ = max_distance_m_;
  auto fdiv = [factor](int a) { return a >= 0 ? a / factor : -((-a + factor - 1) / factor); };
  c.x0_ = fdiv(x0_);
  c.y0_ = fdiv(y0_);
  c.width_ = fdiv(x0_ + width_ - 1) - c.x0_ + 1;
  c.height_ = fdiv(y0_ + height_ - 1) - c.y0_ + 1;
  c.cells_.assign(static_cast<std::size_t>(c.width_) * c.height_, 0.0f);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const int cx = fdiv(x + x0_) - c.x0_, cy = fdiv(y + y0_) - c.y0_;
      float& v = c.cells_[static_cast<std::size_t>(cy) * c.width_ + cx];
      v = std::max(v, cells_[static_cast<std::size_t>(y) * width_ + x]);
    }
  return c;
}

const SubmapField::Surfel* SubmapField::nearest_surfel(const Eigen::Vector2d& p) const {
  const int x = static_cast<int>(std::floor(p.x() / resolution_m_)) - x0_;
  const int y = static_cast<int>(std::floor(p.y() / resolution_m_)) - y0_;
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || nearest_.empty()) return nullptr;
  const std::int32_t k = nearest_[static_cast<std::size_t>(y) * width_ + x];
  return k < 0 ? nullptr : &surfels_[static_cast<std::size_t>(k)];
}

double SubmapField::distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  // Cell centres sit at (i + 0.5) * res.
  const double gx = p.x() / resolution_m_ - 0.5, gy = p.y() / resolution_m_ - 0.5;
  const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
  const double fx = gx - ix, fy = gy - iy;
  auto d = [&](int x, int y) {
    x -= x0_;
    y -= y0_;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return max_distance_m_;
    return static_cast<double>(distance_[static_cast<std::size_t>(y) * width_ + x]);
  };
  const double d00 = d(ix, iy), d10 = d(ix + 1, iy), d01 = d(ix, iy + 1), d11 = d(ix + 1, iy + 1);
  if (gradient) {
    gradient->x() = ((d10 - d00) * (1 - fy) + (d11 - d01) * fy) / resolution_m_;
    gradient->y() = ((d01 - d00) * (1 - fx) + (d11 - d10) * fx) / resolution_m_;
  }
  return (d00 * (1 - fx) + d10 * fx) * (1 - fy) + (d01 * (1 - fx) + d11 * fx) * fy;
}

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
  std::vector<Eigen::Vector2i> cells(points.size());
  const double inv_n = 1.0 / static_cast<double>(points.size());
  for (int a = -steps; a <= steps; ++a) {
    const double th = centre.yaw_rad + a * step_rad;
    const double c = std::cos(th), s = std::sin(th);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double x = c * points[i].x() - s * points[i].y() + centre.x_m;
      const double y = s * points[i].x() + c * points[i].y() + centre.y_m;
      cells[i] = Eigen::Vector2i(static_cast<int>(std::floor(x / res)), static_cast<int>(std::floor(y / res)));
    }
    std::fill(scores.begin(), scores.end(), 0.0f);
    for (const Eigen::Vector2i& cell : cells) {
      for (int ky = -n; ky <= n; ++ky) {
        const int iy = cell.y() + ky;
        if (iy < f.y0() || iy >= f.y0() + f.height()) continue;
        const float* row = f.row(iy);
        const int kx0 = std::max(-n, f.x0() - cell.x()), kx1 = std::min(n, f.x0() + f.width() - 1 - cell.x());
        float* out = &scores[static_cast<std::size_t>(ky + n) * side];
        for (int kx = kx0; kx <= kx1; ++kx) out[kx + n] += row[cell.x() + kx - f.x0()];
      }
    }
    for (int ky = -n; ky <= n; ++ky)
      for (int kx = -n; kx <= n; ++kx) {
        Candidate cand;
        cand.raw = scores[static_cast<std::size_t>(ky + n) * side + (kx + n)] * inv_n;
        cand.pose = {centre.x_m + kx * res, centre.y_m + ky * res, wrap_angle(th)};
        const double dx = cand.pose.x_m - prior.x_m, dy = cand.pose.y_m - prior.y_m;
        const double dth = wrap_angle(cand.pose.yaw_rad - prior.yaw_rad);
        cand.score = cand.raw * std::exp(-(w_t * (dx * dx + dy * dy) + w_r * dth * dth));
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

}  // namespace aimbot::stack
