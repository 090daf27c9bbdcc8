#include "aimbot/stack/colour_correction.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <Eigen/Dense>

#include "aimbot/stack/kdtree.hpp"

namespace aimbot::stack {
namespace {

struct PairSamples {
  int i = 0, j = 0;
  std::vector<Eigen::Vector3d> ci, cj;  // matched colours (0..255)
};

bool usable(const hal::Rgb8& c, const ColourCorrectionOptions& o) {
  for (int k = 0; k < 3; ++k)
    if (c[k] < o.dark_level || c[k] > o.bright_level) return false;
  return true;
}

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

Eigen::Vector3d clamp_colour(const Eigen::Vector3d& c) { return c.cwiseMax(0.0).cwiseMin(255.0); }

}  // namespace

void apply_colour_gains(hal::PointCloud& cloud, const Eigen::Vector3d& gains) {
  for (auto& c : cloud.colors)
    c = clamp_colour(c.cast<double>().cwiseProduct(gains)).array().round().cast<std::uint8_t>().matrix();
}

ColourCorrectionResult estimate_colour_gains(const std::vector<hal::PointCloud>& clouds_world,
                                             const std::vector<std::pair<int, int>>& pairs,
                                             const ColourCorrectionOptions& o) {
  const int n = static_cast<int>(clouds_world.size());
  ColourCorrectionResult result;
  result.gains.assign(static_cast<std::size_t>(n), Eigen::Vector3d::Ones());
  // Matched colour samples per usable pair.
  std::vector<PairSamples> samples;
  std::vector<std::unique_ptr<KdTree>> trees(static_cast<std::size_t>(n));  // built once per scan, on demand
  for (const auto& [i, j] : pairs) {
    if (i < 0 || j < 0 || i >= n || j >= n || i == j) continue;
    const auto& a = clouds_world[static_cast<std::size_t>(i)];
    const auto& b = clouds_world[static_cast<std::size_t>(j)];
    if (!a.has_colors() || !b.has_colors() || a.empty() || b.empty()) continue;
    auto& tree = trees[static_cast<std::size_t>(j)];
    if (!tree) tree = std::make_unique<KdTree>(b.points);
    const KdTree& index = *tree;
    PairSamples s{i, j, {}, {}};
    for (std::size_t k = 0; k < a.size(); k += static_cast<std::size_t>(std::max(1, o.sample_step))) {
      if (!usable(a.colors[k], o)) continue;
      const int m = index.nearest(a.points[k], static_cast<float>(o.match_radius_m));
      if (m < 0 || !usable(b.colors[static_cast<std::size_t>(m)], o)) continue;
      s.ci.push_back(a.colors[k].cast<double>());
      s.cj.push_back(b.colors[static_cast<std::size_t>(m)].cast<double>());
    }
    if (static_cast<int>(s.ci.size()) >= o.min_pairs) samples.push_back(std::move(s));
  }
  if (samples.empty()) return result;

  // Least squares over x_i = log g_i per channel: x_i - x_j = median log(c_j / c_i),
  // weighted by sqrt(matched points) (more overlap, more trust, but one huge
  // overlap must not silence the rest), plus the gauge row sum x = 0.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(samples.size()) + 1, n);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(A.rows(), 3);
  for (std::size_t r = 0; r < samples.size(); ++r) {
    const auto& s = samples[r];
    const double w = std::sqrt(static_cast<double>(s.ci.size()));
    A(static_cast<Eigen::Index>(r), s.i) = w;
    A(static_cast<Eigen::Index>(r), s.j) = -w;
    for (int ch = 0; ch < 3; ++ch) {
      std::vector<double> ratios(s.ci.size());
      for (std::size_t k = 0; k < s.ci.size(); ++k) ratios[k] = std::log(s.cj[k][ch] / s.ci[k][ch]);
      B(static_cast<Eigen::Index>(r), ch) = w * median(std::move(ratios));
    }
    result.matched_points += static_cast<long>(s.ci.size());
  }
  // Gauge over the scans in some pair; the others (and any further connected
  // component's common offset) are fixed at mean zero by the tiny ridge.
  for (const auto& s : samples) A(A.rows() - 1, s.i) = A(A.rows() - 1, s.j) = 1.0;
  const Eigen::MatrixXd AtA = A.transpose() * A + 1e-6 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd X = AtA.ldlt().solve(A.transpose() * B);
  for (int i = 0; i < n; ++i) result.gains[static_cast<std::size_t>(i)] = X.row(i).transpose().array().exp().matrix();
  result.scan_pairs_used = static_cast<int>(samples.size());

  double before = 0.0, after = 0.0;
  long count = 0;
  for (const auto& s : samples) {
    const Eigen::Vector3d gi = result.gains[static_cast<std::size_t>(s.i)], gj = result.gains[static_cast<std::size_t>(s.j)];
    for (std::size_t k = 0; k < s.ci.size(); ++k) {
      before += (s.ci[k] - s.cj[k]).cwiseAbs().sum() / 3.0;
      after += (clamp_colour(s.ci[k].cwiseProduct(gi)) - clamp_colour(s.cj[k].cwiseProduct(gj))).cwiseAbs().sum() / 3.0;
      ++count;
    }
  }
  result.mean_abs_diff_before = before / static_cast<double>(count);
  result.mean_abs_diff_after = after / static_cast<double>(count);
  return result;
}

}  // namespace aimbot::stack
