// Tangent-plane intensity gradients (Park, Zhou & Koltun 2017, section 3.2):
// per point, the gradient d minimising sum_j (C(q_j) - C(q) - d . f(q_j) - q)^2
// over neighbours q_j, with f the projection onto the tangent plane and d
// constrained to it. Projecting the offsets and adding a small ridge term
// solves both at once: the normal direction gets no right-hand side, so its
// component of d stays zero, and a neighbourhood that spans only a line in
// the plane gives no gradient across that line instead of a blown-up one.
#include "aimbot/stack/colour_gradient.hpp"

#include <algorithm>

#include <Eigen/Cholesky>

namespace aimbot::stack {

std::vector<float> intensities(const hal::PointCloud& cloud) {
  std::vector<float> out;
  out.reserve(cloud.colors.size());
  for (const auto& c : cloud.colors) out.push_back(intensity_of(c));
  return out;
}

bool has_texture(const std::vector<float>& intensity, float min_spread) {
  if (intensity.empty()) return false;
  const auto [lo, hi] = std::minmax_element(intensity.begin(), intensity.end());
  return *hi - *lo > min_spread;
}

void TangentGradientFit::add(const Eigen::Vector3d& offset_m, double intensity_difference) {
  const Eigen::Vector3d u = P_ * offset_m;
  A_.noalias() += u * u.transpose();
  b_ += u * intensity_difference;
  ++n_;
}

Eigen::Vector3f TangentGradientFit::solve() const {
  if (n_ < 3) return Eigen::Vector3f::Zero();
  const double ridge = 1e-3 * A_.trace() + 1e-12;
  const Eigen::Vector3d d = (A_ + ridge * Eigen::Matrix3d::Identity()).ldlt().solve(b_);
  if (!d.allFinite()) return Eigen::Vector3f::Zero();
  return d.cast<float>();
}

BrightnessModel BrightnessFit::solve() const {
  if (!(w_ > 0)) return {};
  const double ms = s_ / w_, mt = t_ / w_;
  const double var_s = ss_ / w_ - ms * ms, cov = st_ / w_ - ms * mt;
  if (!(var_s > 1e-6)) return {};  // under 0.001 intensity spread: no gain to see
  BrightnessModel m;
  m.gain = std::clamp(cov / var_s, 0.5, 2.0);
  m.bias = mt - m.gain * ms;
  return m;
}

double BrightnessFit::mean_squared_residual(const BrightnessModel& m) const {
  if (!(w_ > 0)) return 0.0;
  // sum w (t - a s - b)^2 expanded in the accumulated moments.
  const double a = m.gain, b = m.bias;
  const double sum = tt_ + a * a * ss_ + b * b * w_ - 2 * a * st_ - 2 * b * t_ + 2 * a * b * s_;
  return std::max(0.0, sum / w_);
}

Eigen::Matrix3d tangent_projector(const Eigen::Matrix3f& C, float eps) {
  return (C.cast<double>() - static_cast<double>(eps) * Eigen::Matrix3d::Identity()) / (1.0 - static_cast<double>(eps));
}

namespace {

template <class Tangent>
std::vector<Eigen::Vector3f> gradients(const std::vector<Eigen::Vector3f>& points, const std::vector<float>& intensity,
                                       const KdTree& tree, int k, float radius_m, Tangent tangent_of) {
  k = std::clamp(k, 3, 64);
  std::vector<int> idx(static_cast<std::size_t>(k));
  std::vector<float> d2(static_cast<std::size_t>(k));
  std::vector<Eigen::Vector3f> out(points.size(), Eigen::Vector3f::Zero());
  if (intensity.size() != points.size()) return out;
  for (const std::int32_t oi : tree.tree_order()) {
    const auto i = static_cast<std::size_t>(oi);
    const int found = tree.knn(points[i], k, radius_m, idx.data(), d2.data());
    TangentGradientFit fit(tangent_of(i));
    for (int j = 0; j < found; ++j) {
      const auto m = static_cast<std::size_t>(idx[static_cast<std::size_t>(j)]);
      if (m == i) continue;
      fit.add((points[m] - points[i]).cast<double>(), static_cast<double>(intensity[m] - intensity[i]));
    }
    out[i] = fit.solve();
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3f> colour_gradients_from_normals(const std::vector<Eigen::Vector3f>& points,
                                                           const std::vector<float>& intensity,
                                                           const std::vector<Eigen::Vector3f>& normals, const KdTree& tree,
                                                           int k, float radius_m) {
  return gradients(points, intensity, tree, k, radius_m, [&](std::size_t i) {
    const Eigen::Vector3d n = normals[i].cast<double>();
    return Eigen::Matrix3d(Eigen::Matrix3d::Identity() - n * n.transpose());
  });
}

std::vector<Eigen::Vector3f> colour_gradients_from_covariances(const std::vector<Eigen::Vector3f>& points,
                                                               const std::vector<float>& intensity,
                                                               const std::vector<Eigen::Matrix3f>& covs, const KdTree& tree,
                                                               int k, float radius_m) {
  return gradients(points, intensity, tree, k, radius_m, [&](std::size_t i) { return tangent_projector(covs[i]); });
}

}  // namespace aimbot::stack
